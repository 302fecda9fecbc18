#include "analysis/traction_rod.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "core/constants.h"
#include "core/error.h"

namespace nvh {
namespace {

using cd = std::complex<double>;
const char* const kDirection[6] = {"x", "y", "z", "rx", "ry", "rz"};

// The direction whose DOFs carry the largest share of the mode's kinetic energy (rotations
// included: a pin turning about its own axis is an rz mode).
int DominantDirection(const RodModel& m, const Eigen::VectorXd& phi) {
  const Eigen::VectorXd e = phi.cwiseProduct(m.mass * phi).cwiseAbs();
  double share[6] = {0, 0, 0, 0, 0, 0};
  for (Eigen::Index i = 0; i < e.size(); ++i) share[i % 6] += e(i);
  return static_cast<int>(std::max_element(share, share + 6) - share);
}

RodCaseResult SolveCase(const TractionRodSettings& s, const RodLoadCase& load,
                        const std::vector<double>& f) {
  RodCaseResult out;
  out.load = load;
  out.joint_deflection[0] = load.longitudinal_force == 0
                                ? 0.0
                                : s.rod.joint.DeflectionUnder(0, load.longitudinal_force,
                                                              s.where + ": case " + load.name);
  for (int d = 0; d < 6; ++d)
    out.joint_tangent[d] = s.rod.joint.Tangent(d, out.joint_deflection[d]);
  const RodModel m = BuildRodModel(s.rod, out.joint_deflection);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(m.stiffness, m.mass);
  if (es.info() != Eigen::Success) throw SolveError(s.where + ": the rod's eigensolver failed");
  const double rigid = 1e-6 * es.eigenvalues().cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
    const double lambda = es.eigenvalues()(i);
    if (lambda < rigid) continue;  // the six rigid-body modes of the free rod
    const double hz = std::sqrt(lambda) / (2 * kPi);
    if (hz > s.modes_up_to_hz) break;
    RodMode mode;
    mode.frequency_hz = hz;
    mode.shape = es.eigenvectors().col(i);
    mode.joint_energy_share = mode.shape.dot(m.joint_stiffness * mode.shape) / lambda;
    mode.kind = mode.joint_energy_share > 0.5 ? "pin" : "body";
    mode.direction = kDirection[DominantDirection(m, mode.shape)];
    mode.label = mode.kind == "pin" ? "pin, " + mode.direction : "body elastic, " + mode.direction;
    out.modes.push_back(std::move(mode));
  }
  const Eigen::MatrixXcd k = m.stiffness.cast<cd>() + m.loss.cast<cd>() * cd(0, 1);
  Eigen::VectorXcd force = Eigen::VectorXcd::Zero(m.stiffness.rows());
  force(m.pin_dof[0]) = 1;  // pin 1, x
  double best = 0;
  for (double fi : f) {
    const double w = 2 * kPi * fi;
    const Eigen::VectorXcd u = (k - (w * w) * m.mass.cast<cd>()).partialPivLu().solve(force);
    const cd a = -w * w * u(m.pin_dof[1]);
    out.accelerance.push_back(a);
    if (fi < 300 && std::abs(a) > best) best = std::abs(a), out.accelerance_peak_hz = fi;
  }
  return out;
}

}  // namespace

TractionRodResult RunTractionRod(const TractionRodSettings& s) {
  ValidateTractionRod(s.rod);
  if (!(s.f_lo_hz > 0 && s.f_hi_hz > s.f_lo_hz) || s.frequency_points < 2)
    throw InputError(s.where, "frequency range must be 0 < lo < hi with >= 2 points");
  TractionRodResult out;
  out.model = BuildRodModel(s.rod, {0, 0, 0, 0, 0, 0});
  {
    const RodModel body = BuildRodModel(s.rod, {0, 0, 0, 0, 0, 0}, false);
    Eigen::VectorXd u = Eigen::VectorXd::Zero(body.mass.rows());
    for (int i = 0; i < body.rod_nodes; ++i) u(6 * i) = 1;
    out.rod_mass = u.dot(body.mass * u);
  }
  for (int i = 0; i < s.frequency_points; ++i)
    out.frequency_hz.push_back(
        s.f_lo_hz * std::pow(s.f_hi_hz / s.f_lo_hz, double(i) / (s.frequency_points - 1)));
  for (const RodLoadCase& c : s.cases) out.cases.push_back(SolveCase(s, c, out.frequency_hz));
  // The laws of Fig. 4: +-8 mm.
  for (int i = 0; i <= 80; ++i) {
    const double x = -8e-3 + 16e-3 * i / 80;
    out.law_deflection.push_back(x);
    for (int d = 0; d < 3; ++d) out.law_force[d].push_back(s.rod.joint.Force(d, x));
  }
  if (s.time) {
    RodTimeSettings t = *s.time;
    t.rod = s.rod;
    out.time = RunTractionRodTime(t);
  }
  return out;
}

}  // namespace nvh
