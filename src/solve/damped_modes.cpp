#include "solve/damped_modes.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "core/constants.h"
#include "core/error.h"

namespace nvh {
namespace {

using cd = std::complex<double>;

// Roots kept: Im s > 0, or real and negative (overdamped); sorted by |s|.
std::vector<Eigen::Index> PhysicalRoots(const Eigen::VectorXcd& s) {
  std::vector<Eigen::Index> keep;
  for (Eigen::Index j = 0; j < s.size(); ++j) {
    const double scale = std::abs(s[j]);
    const bool real_root = std::abs(s[j].imag()) <= 1e-9 * scale;
    if (s[j].imag() > 1e-9 * scale || (real_root && s[j].real() < 0)) keep.push_back(j);
  }
  std::stable_sort(keep.begin(), keep.end(),
                   [&](Eigen::Index x, Eigen::Index y) { return std::abs(s[x]) < std::abs(s[y]); });
  return keep;
}

// Phi^T A Phi for a full-size sparse A over the basis columns.
Eigen::MatrixXd Project(const SparseMatrixR& a, const Eigen::MatrixXd& phi) {
  if (a.rows() == 0 || a.nonZeros() == 0) return Eigen::MatrixXd::Zero(phi.cols(), phi.cols());
  const Eigen::MatrixXd ap = a * phi;
  return phi.transpose() * ap;
}

// The frequency-dependent springs at f, projected (complex: storage and loss).
Eigen::MatrixXcd ProjectSprings(const StructuralSystem& system, const Eigen::MatrixXd& phi,
                                double frequency_hz) {
  Eigen::MatrixXcd k = Eigen::MatrixXcd::Zero(phi.cols(), phi.cols());
  for (const FrequencyDependentSpring& s : system.fd_springs) {
    const TwoPortStiffness t = s.law->At(frequency_hz);
    const Eigen::RowVectorXd p1 = phi.row(s.dof1);
    k += t.k11 * (p1.transpose() * p1).cast<cd>();
    if (s.dof2 < 0) continue;
    const Eigen::RowVectorXd p2 = phi.row(s.dof2);
    k += t.k22 * (p2.transpose() * p2).cast<cd>();
    k -= t.k12 * (p1.transpose() * p2 + p2.transpose() * p1).cast<cd>();
  }
  return k;
}

}  // namespace

DampedModes StateSpaceDampedModes(const Eigen::MatrixXcd& stiffness, const Eigen::MatrixXd& damping,
                                  const Eigen::VectorXd& mass, const std::string& what) {
  const Eigen::Index n = stiffness.rows();
  // Time scaled by w0 (the rms of diag(K) / m, as rad/s) so that the roots are O(1): state
  // [u, u' / w0], A' = [[0, I], [-K / (m w0^2), -C / (m w0)]], roots s = w0 sigma. Unscaled, the
  // eigenvectors [v, s v] span the ratio |s| and the roots lose that factor in accuracy.
  double w0_squared = 0;
  for (Eigen::Index i = 0; i < n; ++i) w0_squared += std::abs(stiffness(i, i)) / mass[i] / n;
  const double w0 = w0_squared > 0 ? std::sqrt(w0_squared) : 1.0;
  Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(2 * n, 2 * n);
  a.topRightCorner(n, n).setIdentity();
  for (Eigen::Index i = 0; i < n; ++i) {
    a.block(n + i, 0, 1, n) = -stiffness.row(i) / (mass[i] * w0 * w0);
    if (damping.size() != 0) a.block(n + i, n, 1, n) = -damping.row(i).cast<cd>() / (mass[i] * w0);
  }
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> solver(a);
  if (solver.info() != Eigen::Success)
    throw SolveError(what + ": the state-space eigensolution did not converge");
  const Eigen::VectorXcd s = solver.eigenvalues() * w0;
  const std::vector<Eigen::Index> keep = PhysicalRoots(s);
  DampedModes out;
  const Eigen::Index m = static_cast<Eigen::Index>(keep.size());
  out.root.resize(m);
  out.damped_frequency_hz.resize(m);
  out.undamped_frequency_hz.resize(m);
  out.damping_ratio.resize(m);
  out.shapes.resize(n, m);
  for (Eigen::Index j = 0; j < m; ++j) {
    const cd r = s[keep[static_cast<size_t>(j)]];
    const bool real_root = std::abs(r.imag()) <= 1e-9 * std::abs(r);
    out.root[j] = r;
    out.damped_frequency_hz[j] = real_root ? 0.0 : r.imag() / kTwoPi;
    out.undamped_frequency_hz[j] = std::abs(r) / kTwoPi;
    out.damping_ratio[j] = std::abs(r) > 0 ? -r.real() / std::abs(r) : 0.0;
    Eigen::VectorXcd v = solver.eigenvectors().col(keep[static_cast<size_t>(j)]).head(n);
    Eigen::Index big = 0;
    v.cwiseAbs().maxCoeff(&big);
    out.shapes.col(j) = v / v[big];  // largest component 1: the phase is fixed, results repeat
  }
  return out;
}

ProjectedDampedModes SolveProjectedDampedModes(const StructuralSystem& system,
                                               const ModalResult& modes) {
  ProjectedDampedModes out;
  for (int j = modes.rigid_body_count; j < static_cast<int>(modes.eigenvalues.size()); ++j)
    out.basis.push_back(j);
  if (out.basis.empty())
    throw SolveError(
        "damped modes: no elastic real modes to project on (raise the frequency limit)");
  const Eigen::Index n = static_cast<Eigen::Index>(out.basis.size());
  Eigen::MatrixXd phi(modes.shapes.rows(), n);
  for (Eigen::Index j = 0; j < n; ++j) phi.col(j) = modes.shapes.col(out.basis[j]);
  // K projected rather than taken as diag(lambda): the Rayleigh quotients of the shapes are
  // more accurate than the eigenvalues a shifted solve returns (~1e-8 relative), and the
  // projection is then one consistent change of basis of K, H and C.
  Eigen::MatrixXcd k = Project(system.stiffness, phi).cast<cd>() +
                       cd(0, 1) * Project(system.damping_stiffness, phi).cast<cd>() +
                       ProjectSprings(system, phi, modes.reference_frequency_hz);
  const Eigen::MatrixXd c = Project(system.viscous_damping, phi);
  out.modes = StateSpaceDampedModes(k, c, Eigen::VectorXd::Ones(n), "damped modes (projected)");
  for (Eigen::Index j = 0; j < out.modes.shapes.cols(); ++j) {
    const Eigen::VectorXd share = out.modes.shapes.col(j).cwiseAbs2();
    Eigen::Index big = 0;
    share.maxCoeff(&big);
    out.dominant.push_back(out.basis[big]);
    out.dominant_share.push_back(share[big] / share.sum());
  }
  return out;
}

}  // namespace nvh
