// Damped complex modes of FE systems by projection on the real modes (solve/damped_modes.h):
// against the dense state-space solve of the full matrices (exact with a complete basis), the
// SDOF closed forms for hysteretic and viscous damping, first-order perturbation theory for light
// dashpots, and a truncated basis against the complete one.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "core/constants.h"
#include "core/error.h"
#include "model/stiffness_law.h"
#include "solve/damped_modes.h"
#include "solve/modes.h"
#include "solve/test_systems.h"

namespace nvh {
namespace solve_damped_modes_test {

using cd = std::complex<double>;

void AddDashpot(StructuralSystem& s, int a, int b, double c) {
  std::vector<Eigen::Triplet<double>> t = {{a, a, c}};
  if (b >= 0) t.insert(t.end(), {{b, b, c}, {a, b, -c}, {b, a, -c}});
  SparseMatrixR d(s.dof_count, s.dof_count);
  d.setFromTriplets(t.begin(), t.end());
  s.viscous_damping = s.viscous_damping.size() == 0 ? d : SparseMatrixR(s.viscous_damping + d);
}

ModalResult AllModes(const StructuralSystem& s) {
  ModalOptions o;
  o.max_frequency_hz = 1e7;
  return ComputeModes(s, o);
}

// A grounded 4-mass chain: springs 2e5-4e5 N/m with loss factors, masses 1-3 kg, a dashpot
// between masses 1 and 3 (non-proportional: it couples the modes).
StructuralSystem Chain4() {
  test::SystemBuilder b(4);
  const double m[4] = {1.0, 2.0, 1.5, 3.0};
  for (int i = 0; i < 4; ++i) b.Mass(i, m[i]);
  b.Spring(0, -1, 4e5, 0.02);
  b.Spring(0, 1, 3e5, 0.05);
  b.Spring(1, 2, 2e5, 0.01);
  b.Spring(2, 3, 2.5e5, 0.03);
  StructuralSystem s = b.Build({});
  AddDashpot(s, 1, 3, 150.0);
  return s;
}

TEST(ProjectedDampedModes, CompleteBasisEqualsTheFullStateSpaceSolve) {
  const StructuralSystem s = Chain4();
  const ModalResult modes = AllModes(s);
  ASSERT_EQ(modes.eigenvalues.size(), 4u);
  const ProjectedDampedModes p = SolveProjectedDampedModes(s, modes);
  // Second method: the same quadratic problem on the physical matrices (M not the identity).
  const Eigen::MatrixXcd k = Eigen::MatrixXd(s.stiffness).cast<cd>() +
                             cd(0, 1) * Eigen::MatrixXd(s.damping_stiffness).cast<cd>();
  const DampedModes full = StateSpaceDampedModes(k, Eigen::MatrixXd(s.viscous_damping),
                                                 Eigen::MatrixXd(s.mass).diagonal(), "test");
  ASSERT_EQ(p.modes.root.size(), 4);
  ASSERT_EQ(full.root.size(), 4);
  for (int j = 0; j < 4; ++j) {
    // A change of basis of the same 8 x 8 eigenproblem: round-off.
    EXPECT_LT(std::abs(p.modes.root[j] - full.root[j]), 1e-9 * std::abs(full.root[j])) << j;
    EXPECT_GT(p.dominant_share[j], 0.5) << j;
  }
  // Physical shapes agree up to a complex factor: Phi q against the full eigenvector.
  Eigen::MatrixXd phi(4, 4);
  for (int j = 0; j < 4; ++j) phi.col(j) = modes.shapes.col(p.basis[j]);
  for (int j = 0; j < 4; ++j) {
    const Eigen::VectorXcd u = phi.cast<cd>() * p.modes.shapes.col(j);
    const Eigen::VectorXcd v = full.shapes.col(j);
    const cd a = v.dot(u) / v.squaredNorm();  // u = a v
    EXPECT_LT((u - a * v).norm(), 1e-8 * u.norm()) << j;
  }
}

TEST(ProjectedDampedModes, SdofClosedFormsForHystereticAndViscousDamping) {
  // Hysteretic alone: s^2 m + k (1 + i eta) = 0 -> s = i w_n sqrt(1 + i eta): zeta =
  // sin(atan(eta) / 2), |s| = w_n (1 + eta^2)^(1/4).
  const double m = 2.0, k = 8e5, eta = 0.1, c = 300.0;
  test::SystemBuilder b(1);
  b.Mass(0, m);
  b.Spring(0, -1, k, eta);
  StructuralSystem s = b.Build({});
  const double wn = std::sqrt(k / m);
  ProjectedDampedModes p = SolveProjectedDampedModes(s, AllModes(s));
  ASSERT_EQ(p.modes.root.size(), 1);
  EXPECT_NEAR(p.modes.damping_ratio[0], std::sin(std::atan(eta) / 2), 1e-12);
  EXPECT_NEAR(kTwoPi * p.modes.undamped_frequency_hz[0], wn * std::pow(1 + eta * eta, 0.25),
              1e-9 * wn);
  // Viscous alone: zeta = c / (2 sqrt(k m)), w_d = w_n sqrt(1 - zeta^2).
  s.damping_stiffness = SparseMatrixR(1, 1);
  AddDashpot(s, 0, -1, c);
  p = SolveProjectedDampedModes(s, AllModes(s));
  const double zeta = c / (2 * std::sqrt(k * m));
  EXPECT_NEAR(p.modes.damping_ratio[0], zeta, 1e-12);
  EXPECT_NEAR(kTwoPi * p.modes.damped_frequency_hz[0], wn * std::sqrt(1 - zeta * zeta), 1e-9 * wn);
}

TEST(ProjectedDampedModes, LightDashpotsFollowFirstOrderPerturbation) {
  // zeta_n = phi_n^T C phi_n / (2 w_n) + O(c^2) with mass-normalised phi_n: with c small enough
  // that zeta ~ 1e-4, the second-order terms are ~1e-8, far below the 1e-6 tolerance.
  StructuralSystem s = Chain4();
  s.damping_stiffness = SparseMatrixR(4, 4);
  s.viscous_damping = SparseMatrixR();
  AddDashpot(s, 1, 3, 0.5);
  const ModalResult modes = AllModes(s);
  const ProjectedDampedModes p = SolveProjectedDampedModes(s, modes);
  const Eigen::MatrixXd c(s.viscous_damping);
  for (int j = 0; j < 4; ++j) {
    const Eigen::VectorXd phi = modes.shapes.col(j);
    const double wn = std::sqrt(modes.eigenvalues[j]);
    EXPECT_NEAR(p.modes.damping_ratio[j], phi.dot(c * phi) / (2 * wn), 1e-6) << j;
    EXPECT_EQ(p.dominant[j], j);
  }
}

TEST(ProjectedDampedModes, TruncatedBasisKeepsTheLowModes) {
  // A 60-element clamped steel rod (2 m, 1 cm^2) with a dashpot at its tip, from its first 20
  // modes against all 60. c = 200 N s/m gives zeta_1 = c phi_1(tip)^2 / (2 w_1) ~ 3 % (phi(tip)^2
  // = 2 / (rho A L) mass-normalised, w_1 = 4,060 rad/s), about 5 % of the rod's impedance
  // sqrt(E A rho A): light damping. The first three damped roots within 0.5 %: truncation enters
  // through the coupling C_m of the kept modes to the dropped ones (7x or more higher in
  // frequency), and for light damping it moves a root in second order of that coupling. (With a
  // dashpot above the impedance the tip is nearly held still and no truncated basis of the free
  // rod's modes represents that; such a case needs the dashpot DOF's static attachment mode.)
  StructuralSystem rod = test::Rod(60, 2.0, 2.1e11, 1e-4, 7850);
  AddDashpot(rod, 6 * 60, -1, 200.0);
  ModalOptions all;
  all.max_frequency_hz = 1e7;
  const ModalResult full_modes = ComputeModes(rod, all);
  const ModalResult cut = ModesUpTo(full_modes, full_modes.frequencies_hz[19] * 1.0001);
  ASSERT_EQ(cut.frequencies_hz.size(), 20u);
  const ProjectedDampedModes full = SolveProjectedDampedModes(rod, full_modes);
  const ProjectedDampedModes part = SolveProjectedDampedModes(rod, cut);
  for (int j = 0; j < 3; ++j) {
    EXPECT_LT(std::abs(part.modes.root[j] - full.modes.root[j]),
              0.005 * std::abs(full.modes.root[j]))
        << j;
    EXPECT_GT(full.modes.damping_ratio[j], 0.003) << j;  // the dashpot matters
  }
}

TEST(ProjectedDampedModes, FrequencyDependentSpringLossEntersAtTheReferenceFrequency) {
  // The same grounded spring k (1 + i eta) as a hysteretic matrix entry and as a constant
  // frequency-dependent law: the same roots (to round-off).
  const double m = 1.5, k = 6e5, eta = 0.08;
  test::SystemBuilder b(1);
  b.Mass(0, m);
  b.Spring(0, -1, k, eta);
  const StructuralSystem matrix = b.Build({});
  test::SystemBuilder b2(1);
  b2.Mass(0, m);
  StructuralSystem law = b2.Build({});
  law.fd_springs.push_back({"mount", 0, -1, std::make_shared<ConstantStiffness>(k, eta)});
  const ProjectedDampedModes a = SolveProjectedDampedModes(matrix, AllModes(matrix));
  const ProjectedDampedModes c = SolveProjectedDampedModes(law, AllModes(law));
  EXPECT_LT(std::abs(a.modes.root[0] - c.modes.root[0]), 1e-10 * std::abs(a.modes.root[0]));
}

TEST(ProjectedDampedModes, NoElasticModesIsASolveError) {
  const StructuralSystem chain = test::Chain(2, 1e5, 1.0);
  ModalOptions o;
  o.max_frequency_hz = 1e-3;  // only the rigid-body mode
  EXPECT_THROW(SolveProjectedDampedModes(chain, ComputeModes(chain, o)), SolveError);
}

}  // namespace solve_damped_modes_test
}  // namespace nvh
