#include "analysis/coach_ride.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "acoustics/ride_comfort.h"
#include "analysis/coach_ride_internal.h"
#include "analysis/frequency_grid.h"
#include "core/constants.h"
#include "core/error.h"
#include "solve/damped_modes.h"
#include "solve/guyan.h"
#include "solve/random_response.h"

namespace nvh {
namespace {

using cd = std::complex<double>;

struct RealModes {
  Eigen::VectorXd hz;
  Eigen::MatrixXd shapes;  // mass-normalised columns
};

RealModes SolveModes(const Eigen::MatrixXd& k, const Eigen::MatrixXd& m, const std::string& what) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(k, m);
  if (es.info() != Eigen::Success) throw SolveError(what + ": the eigensolver failed");
  RealModes r;
  r.hz = es.eigenvalues().cwiseMax(0.0).cwiseSqrt() / (2 * kPi);
  r.shapes = es.eigenvectors();
  return r;
}

Eigen::MatrixXcd DynamicStiffness(const Eigen::MatrixXd& k, const Eigen::MatrixXd& c,
                                  const Eigen::MatrixXd& m, double eta, double w) {
  return k.cast<cd>() * cd(1, eta) + c.cast<cd>() * cd(0, w) - (w * w) * m.cast<cd>();
}

// "body bounce", "bogie 2 pitch", ...: the part and direction with the largest kinetic energy
// share of the mode, and the sign pattern of its translations at the part's two ends.
std::string ModeLabel(const CoachModel& m, const Eigen::VectorXd& phi) {
  const Eigen::VectorXd energy = phi.cwiseProduct(m.mass * phi);
  const char* const parts[4] = {"body", "bogie 1", "bogie 2", "wheelsets"};
  const char* const dirs[3] = {"vertical", "lateral", "roll"};
  double share[4][3] = {};
  for (const CoachNode& n : m.nodes) {
    const int part = n.part == CoachPart::kBody ? 0 : n.part == CoachPart::kWheel ? 3 : 1 + n.bogie;
    const int dir_of[6] = {-1, 1, 0, 2, 0, 1};
    for (int d = 0; d < 6; ++d)
      if (n.dof[d] >= 0) share[part][dir_of[d]] += std::abs(energy(n.dof[d]));
  }
  int bp = 0, bd = 0;
  for (int p = 0; p < 4; ++p)
    for (int d = 0; d < 3; ++d)
      if (share[p][d] > share[bp][bd]) bp = p, bd = d;
  if (bd == 2 || bp == 3) return std::string(parts[bp]) + " " + dirs[bd];
  // The part's translations at its extreme nodes: same sign = bounce / lateral, else pitch / yaw.
  double first = 0, last = 0, lo = 1e300, hi = -1e300;
  for (const CoachNode& n : m.nodes) {
    const int part = n.part == CoachPart::kBody ? 0 : n.part == CoachPart::kWheel ? 3 : 1 + n.bogie;
    if (part != bp) continue;
    const double u = phi(n.dof[bd == 0 ? 2 : 1]);
    if (n.position.x() < lo) lo = n.position.x(), first = u;
    if (n.position.x() > hi) hi = n.position.x(), last = u;
  }
  const bool same = first * last > 0;
  const char* const motion = bd == 0 ? (same ? "bounce" : "pitch") : (same ? "lateral" : "yaw");
  return std::string(parts[bp]) + " " + motion;
}

// The reduced mode whose expansion T psi has the largest mass-weighted MAC with phi (>= 0.5).
void Pair(const Eigen::VectorXd& phi, const Eigen::MatrixXd& mass, const Eigen::MatrixXd& t,
          const RealModes& reduced, double* hz, double* mac) {
  const Eigen::VectorXd m_phi = mass * phi;
  const double phi_phi = phi.dot(m_phi);
  *hz = 0;
  *mac = 0;
  for (Eigen::Index j = 0; j < reduced.hz.size(); ++j) {
    const Eigen::VectorXd u = t * reduced.shapes.col(j);
    const double c = u.dot(m_phi), value = c * c / (phi_phi * u.dot(mass * u));
    if (value > *mac) *mac = value, *hz = reduced.hz(j);
  }
  if (*mac < 0.5) *hz = 0;
}

std::vector<CoachMode> Modes(const CoachRideSettings& s, const CoachModel& m,
                             const GuyanReduction& g, int* reduced_dofs) {
  const RealModes full = SolveModes(m.stiffness, m.mass, s.where + ": full coach model");
  const RealModes guyan = SolveModes(g.stiffness, g.mass, s.where + ": Guyan-reduced model");
  const RealModes shortcut =
      SolveModes(g.stiffness, g.mass_retained, s.where + ": reduced model, retained mass");
  *reduced_dofs = static_cast<int>(g.masters.size());
  const int n = static_cast<int>(full.hz.size());
  const double eta = m.loss_factor;
  // Complex modes in the full real-mode basis (exact: every mode kept).
  const Eigen::VectorXd w = full.hz * (2 * kPi);
  const Eigen::VectorXcd k_modal = (w.array().square().cast<cd>() * cd(1, eta)).matrix();
  const Eigen::MatrixXd c_modal = full.shapes.transpose() * m.damping * full.shapes;
  const DampedModes damped = StateSpaceDampedModes(k_modal.asDiagonal().toDenseMatrix(), c_modal,
                                                   Eigen::VectorXd::Ones(n), s.where);
  std::vector<double> zeta_complex(static_cast<size_t>(n), -1);
  for (Eigen::Index r = 0; r < damped.root.size(); ++r) {
    Eigen::Index d = 0;
    damped.shapes.col(r).cwiseAbs().maxCoeff(&d);
    if (zeta_complex[static_cast<size_t>(d)] < 0)
      zeta_complex[static_cast<size_t>(d)] = damped.damping_ratio(r);
  }
  // The paper's eq. 12-13: cr_n = eta w_n / pi + phi_n^T C phi_n, C13 = Phi diag(cr) Phi^T.
  Eigen::VectorXd cr(n);
  for (int i = 0; i < n; ++i) cr(i) = eta * w(i) / kPi + c_modal(i, i);
  const Eigen::MatrixXd c13 = full.shapes * cr.asDiagonal() * full.shapes.transpose();
  const Eigen::MatrixXd c13_modal = full.shapes.transpose() * c13 * full.shapes;
  std::vector<CoachMode> out;
  for (int i = 0; i < std::min(n, s.modes_listed); ++i) {
    CoachMode mode;
    mode.full_hz = full.hz(i);
    const Eigen::VectorXd phi = full.shapes.col(i);
    Pair(phi, m.mass, g.transform, guyan, &mode.guyan_hz, &mode.guyan_mac);
    Pair(phi, m.mass, g.transform, shortcut, &mode.shortcut_hz, &mode.shortcut_mac);
    mode.label = ModeLabel(m, phi);
    const double wi = std::max(w(i), 1e-12);
    mode.zeta_complex = std::max(zeta_complex[static_cast<size_t>(i)], 0.0);
    mode.zeta_diagonal = eta / 2 + c_modal(i, i) / (2 * wi);
    mode.zeta_paper_eq12 = eta / (2 * kPi) + c_modal(i, i) / (2 * wi);
    mode.zeta_paper_eq13 = c13_modal(i, i) / (2 * wi);
    mode.shape = phi;
    out.push_back(std::move(mode));
  }
  return out;
}

int Dof(const CoachModel& m, const std::string& node, int d, const std::string& where) {
  const int i = m.NodeIndex(node);
  if (i < 0) throw InputError(where, "no coach node named '" + node + "'");
  return m.nodes[static_cast<size_t>(i)].dof[static_cast<size_t>(d)];
}

int PositionIn(const std::vector<int>& list, int dof) {
  return static_cast<int>(std::find(list.begin(), list.end(), dof) - list.begin());
}

struct ResponseSet {
  std::vector<std::vector<double>> vertical, lateral, single, guyan;  // [point][frequency]
};

// Acceleration PSDs at `points` (node names): vertical from the vertical irregularity through
// the contact springs kwe, lateral from the alignment through klwh, the paper's single-wheel
// vertical case, and (with `g`) the vertical response of the Guyan-reduced model.
ResponseSet Respond(const CoachRideSettings& s, const CoachModel& m, const GuyanReduction* g,
                    const std::vector<std::string>& points, const std::vector<double>& f,
                    const std::vector<double>& delays) {
  const size_t np = points.size(), nf = f.size();
  ResponseSet r;
  for (auto* v : {&r.vertical, &r.lateral, &r.single, &r.guyan})
    v->assign(np, std::vector<double>(nf, 0.0));
  std::vector<int> pz, py;
  for (const std::string& p : points) {
    pz.push_back(Dof(m, p, 2, s.where));
    py.push_back(Dof(m, p, 1, s.where));
  }
  const Eigen::Index n = static_cast<Eigen::Index>(m.dof_names.size());
  Eigen::MatrixXcd rhs_v = Eigen::MatrixXcd::Zero(n, 4), rhs_l = Eigen::MatrixXcd::Zero(n, 4);
  for (int j = 0; j < 4; ++j) {
    rhs_v(m.wheel_vertical[static_cast<size_t>(j)], j) = m.contact_vertical[static_cast<size_t>(j)];
    rhs_l(m.wheel_lateral[static_cast<size_t>(j)], j) = m.contact_lateral;
  }
  Eigen::MatrixXd c_r, rhs_r;
  if (g) {
    c_r = ProjectGuyan(*g, m.damping);
    rhs_r = g->transform.transpose() * rhs_v.real();
  }
  for (size_t i = 0; i < nf; ++i) {
    const double w = 2 * kPi * f[i];
    const double gv = TemporalPsd(s.vertical, s.speed, f[i]);
    const double gl = TemporalPsd(s.lateral, s.speed, f[i]);
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(
        DynamicStiffness(m.stiffness, m.damping, m.mass, m.loss_factor, w));
    const Eigen::MatrixXcd uv = lu.solve(rhs_v) * (-w * w), ul = lu.solve(rhs_l) * (-w * w);
    const Eigen::MatrixXcd sv = LaggedInputSpectra(gv, f[i], delays);
    const Eigen::MatrixXcd sl = LaggedInputSpectra(gl, f[i], delays);
    for (size_t p = 0; p < np; ++p) {
      const Eigen::RowVectorXcd av = uv.row(pz[p]), al = ul.row(py[p]);
      r.vertical[p][i] = std::max((av * sv * av.adjoint())(0, 0).real(), 0.0);
      r.lateral[p][i] = std::max((al * sl * al.adjoint())(0, 0).real(), 0.0);
      r.single[p][i] = std::norm(av(0)) * gv;
    }
    if (!g) continue;
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lr(
        DynamicStiffness(g->stiffness, c_r, g->mass, m.loss_factor, w));
    const Eigen::MatrixXcd ur = lr.solve(rhs_r.cast<cd>()) * (-w * w);
    for (size_t p = 0; p < np; ++p) {
      const Eigen::RowVectorXcd av = ur.row(PositionIn(g->masters, pz[p]));
      r.guyan[p][i] = std::max((av * sv * av.adjoint())(0, 0).real(), 0.0);
    }
  }
  return r;
}

double PeakFrequency(const std::vector<double>& f, const std::vector<double>& psd) {
  return f[static_cast<size_t>(std::max_element(psd.begin(), psd.end()) - psd.begin())];
}

CoachPointResponse Point(const CoachModel& m, const ResponseSet& r, size_t p,
                         const std::string& name, const std::vector<double>& f, bool ride) {
  CoachPointResponse out;
  out.point = name;
  out.x = m.nodes[static_cast<size_t>(m.NodeIndex(name))].position.x();
  out.vertical_psd = r.vertical[p];
  out.lateral_psd = r.lateral[p];
  out.vertical_single_wheel_psd = r.single[p];
  out.vertical_guyan_psd = r.guyan[p];
  out.vertical_rms = std::sqrt(MeanSquare(f, out.vertical_psd));
  out.lateral_rms = std::sqrt(MeanSquare(f, out.lateral_psd));
  out.vertical_peak_hz = PeakFrequency(f, out.vertical_psd);
  out.lateral_peak_hz = PeakFrequency(f, out.lateral_psd);
  if (!ride) return out;
  out.sperling_vertical = SperlingIndexFromPsd(SperlingDirection::kVertical, f, out.vertical_psd);
  out.sperling_lateral = SperlingIndexFromPsd(SperlingDirection::kLateral, f, out.lateral_psd);
  out.wb_rms = WeightedRms(RideWeighting::kWb, f, out.vertical_psd);
  out.wd_rms = WeightedRms(RideWeighting::kWd, f, out.lateral_psd);
  out.comfort_index = MeanComfortFromRms(0.0, out.wd_rms, out.wb_rms);
  return out;
}

}  // namespace

std::vector<std::vector<double>> CoachVerticalPsds(const CoachRideSettings& s, const CoachModel& m,
                                                   const std::vector<std::string>& points,
                                                   const std::vector<double>& f) {
  std::vector<double> delays;
  for (double x : m.wheel_x) delays.push_back((x - m.wheel_x[0]) / s.speed);
  return Respond(s, m, nullptr, points, f, delays).vertical;
}

CoachRideResult RunCoachRide(const CoachRideSettings& s) {
  if (!(s.speed > 0)) throw InputError(s.where, "speed must be positive");
  if (!(s.f_lo_hz > 0 && s.f_hi_hz > s.f_lo_hz) || s.frequency_points < 2)
    throw InputError(s.where, "frequency range must be 0 < lo < hi with >= 2 points");
  ValidateIrregularity(s.vertical);
  ValidateIrregularity(s.lateral);
  CoachRideResult out;
  out.model = BuildCoachModel(s.coach);
  const CoachModel& m = out.model;
  out.full_dofs = static_cast<int>(m.dof_names.size());
  out.body_mass = m.BodyMass();
  {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(out.full_dofs);
    for (const CoachNode& n : m.nodes) u(n.dof[2]) = 1;
    out.total_mass = u.dot(m.mass * u);
  }
  const GuyanReduction g = GuyanReduce(m.stiffness, m.mass, m.masters, s.where);
  out.modes = Modes(s, m, g, &out.reduced_dofs);
  for (double x : m.wheel_x) out.wheel_delay_s.push_back((x - m.wheel_x[0]) / s.speed);
  out.frequency_hz = LogSpacedLines(s.f_lo_hz, s.f_hi_hz, s.frequency_points);
  for (double f : out.frequency_hz) {
    out.vertical_input_psd.push_back(TemporalPsd(s.vertical, s.speed, f));
    out.lateral_input_psd.push_back(TemporalPsd(s.lateral, s.speed, f));
    out.contact_force_psd.push_back(m.contact_vertical[0] * m.contact_vertical[0] *
                                    out.vertical_input_psd.back());
  }
  std::vector<std::string> points = s.body_points;
  points.insert(points.end(), s.bogie_points.begin(), s.bogie_points.end());
  const ResponseSet all = Respond(s, m, &g, points, out.frequency_hz, out.wheel_delay_s);
  for (size_t p = 0; p < points.size(); ++p) {
    const bool body = p < s.body_points.size();
    (body ? out.body : out.bogie).push_back(Point(m, all, p, points[p], out.frequency_hz, body));
    if (!body) out.bogie.back().vertical_guyan_psd.clear();
  }
  CoachSensitivities(s, m, &out);
  CoachEquipmentPositions(s, &out);
  return out;
}

}  // namespace nvh
