// Tests of lumped eigensolutions and responses against closed forms (2-DOF chain with
// hysteretic damping, rigid bar on two springs, base-excited SDOF) and modal expansion against
// the direct solve (two independent methods) on seed 002's model.
#include "solve/lumped_modes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "core/constants.h"
#include "core/error.h"

namespace nvh {
namespace solve_lumped_modes_test {

using cd = std::complex<double>;

// ground --k1(1+i eta1)-- m1 --k2(1+i eta2)-- m2
struct Chain {
  double m1 = 2.0, m2 = 1.0, k1 = 1000.0, k2 = 500.0, eta1 = 0.05, eta2 = 0.2;
  LumpedModel Model() const {
    LumpedModel m;
    m.dofs = {{"x1", DofKind::kTranslation, m1}, {"x2", DofKind::kTranslation, m2}};
    m.springs = {{"k1", {"x1", "", 0.0}, {}, k1, eta1},
                 {"k2", {"x1", "", 0.0}, {"x2", "", 0.0}, k2, eta2}};
    return m;
  }
  // Roots of m1 m2 L^2 - (m1 k2 + m2 (k1 + k2)) L + k1 k2 = 0 (det(K - L M) = 0), ascending Re.
  std::pair<cd, cd> Eigenvalues(bool damped) const {
    const cd a1 = k1 * cd(1.0, damped ? eta1 : 0.0), a2 = k2 * cd(1.0, damped ? eta2 : 0.0);
    const cd a = m1 * m2, b = -(m1 * a2 + m2 * (a1 + a2)), c = a1 * a2;
    const cd s = std::sqrt(b * b - 4.0 * a * c);
    cd l1 = (-b - s) / (2.0 * a), l2 = (-b + s) / (2.0 * a);
    if (l1.real() > l2.real()) std::swap(l1, l2);
    return {l1, l2};
  }
};

TEST(LumpedModes, TwoDofRealEigenvaluesMatchClosedForm) {
  const Chain c;
  const AssembledLumped a = AssembleLumped(c.Model());
  const RealModes modes = SolveRealModes(a);
  const auto [l1, l2] = c.Eigenvalues(false);
  // Dense symmetric eigensolver on a 2x2: agreement to rounding (1e-10 relative).
  EXPECT_NEAR(modes.frequency_hz[0], std::sqrt(l1.real()) / (2 * kPi),
              1e-10 * modes.frequency_hz[0]);
  EXPECT_NEAR(modes.frequency_hz[1], std::sqrt(l2.real()) / (2 * kPi),
              1e-10 * modes.frequency_hz[1]);
  // Mass normalisation: phi^T M phi = I.
  const Eigen::Matrix2d mm = Eigen::Vector2d(c.m1, c.m2).asDiagonal();
  EXPECT_LT((modes.shapes.transpose() * mm * modes.shapes - Eigen::Matrix2d::Identity()).norm(),
            1e-12);
}

TEST(LumpedModes, TwoDofComplexEigenvaluesMatchClosedForm) {
  const Chain c;
  const AssembledLumped a = AssembleLumped(c.Model());
  const ComplexModes modes = SolveComplexModes(a);
  const auto [l1, l2] = c.Eigenvalues(true);
  // Closed-form quadratic roots vs the QR eigensolver: rounding only (1e-9 relative).
  EXPECT_NEAR(std::abs(modes.eigenvalue[0] - l1), 0.0, 1e-9 * std::abs(l1));
  EXPECT_NEAR(std::abs(modes.eigenvalue[1] - l2), 0.0, 1e-9 * std::abs(l2));
  EXPECT_NEAR(modes.loss_factor[0], l1.imag() / l1.real(), 1e-9);
  EXPECT_NEAR(modes.loss_factor[1], l2.imag() / l2.real(), 1e-9);
  // Non-proportional damping: the modal loss factors differ from both element values.
  EXPECT_GT(modes.loss_factor[0], c.eta1);
  EXPECT_LT(modes.loss_factor[0], c.eta2);
  // psi^T M psi = I and psi^T (K + iH) psi = diag(lambda) (plain transpose).
  const Eigen::Matrix2cd mm = Eigen::Vector2d(c.m1, c.m2).asDiagonal().toDenseMatrix().cast<cd>();
  const Eigen::Matrix2cd kk = a.stiffness.cast<cd>() + cd(0, 1) * a.loss.cast<cd>();
  EXPECT_LT((modes.shapes.transpose() * mm * modes.shapes - Eigen::Matrix2cd::Identity()).norm(),
            1e-12);
  Eigen::Matrix2cd lam = Eigen::Matrix2cd::Zero();
  lam.diagonal() = modes.eigenvalue;
  EXPECT_LT((modes.shapes.transpose() * kk * modes.shapes - lam).norm(), 1e-9 * std::abs(l2));
}

TEST(LumpedModes, RigidBarBounceAndPitchWithLeverArms) {
  // Bar of mass m and inertia J on springs k at -a and +a: w^2 = 2k/m (bounce), 2k a^2/J (pitch).
  const double m = 10.0, j = 2.0, k = 1e4, arm = 0.3;
  LumpedModel model;
  model.dofs = {{"z", DofKind::kTranslation, m}, {"th", DofKind::kRotation, j}};
  model.springs = {{"l", {"z", "th", -arm}, {}, k, 0.0}, {"r", {"z", "th", arm}, {}, k, 0.0}};
  const RealModes modes = SolveRealModes(AssembleLumped(model));
  const double pitch = std::sqrt(2 * k * arm * arm / j) / (2 * kPi);
  const double bounce = std::sqrt(2 * k / m) / (2 * kPi);
  EXPECT_NEAR(modes.frequency_hz[0], std::min(pitch, bounce), 1e-10);
  EXPECT_NEAR(modes.frequency_hz[1], std::max(pitch, bounce), 1e-10);
}

TEST(LumpedModes, BaseExcitedSdofMatchesClosedForm) {
  // u = k~ u_b / (k~ - w^2 m), k~ = k (1 + i eta): transmissibility of a base-driven mass.
  const double m = 2.0, k = 8e4, eta = 0.1;
  LumpedModel model;
  model.dofs = {{"x", DofKind::kTranslation, m}, {"base", DofKind::kTranslation, 0.0}};
  model.springs = {{"k", {"x", "", 0.0}, {"base", "", 0.0}, k, eta}};
  model.excitations = {{"road", "base", ExcitationKind::kDisplacement}};
  const AssembledLumped a = AssembleLumped(model);
  const ComplexModes modes = SolveComplexModes(a);
  ExcitationAmplitudes ub(1);
  ub[0] = std::polar(1e-3, 0.3);
  for (double f : {10.0, 31.83, 50.0, 300.0}) {
    const double w = 2 * kPi * f;
    const cd kt = k * cd(1.0, eta);
    const cd expected = kt * ub[0] / (kt - w * w * m);
    // Both methods are exact for one DOF: rounding only.
    EXPECT_NEAR(std::abs(LumpedDirectResponse(a, ub, w)[0] - expected), 0.0,
                1e-12 * std::abs(expected))
        << f;
    EXPECT_NEAR(std::abs(ModalExpansion(a, modes, ub, w).total[0] - expected), 0.0,
                1e-10 * std::abs(expected))
        << f;
  }
}

TEST(LumpedModes, ForceOnSdofMatchesClosedForm) {
  const double m = 3.0, k = 2e5, eta = 0.02;
  LumpedModel model;
  model.dofs = {{"x", DofKind::kTranslation, m}};
  model.springs = {{"k", {"x", "", 0.0}, {}, k, eta}};
  model.excitations = {{"f", "x", ExcitationKind::kForce}};
  const AssembledLumped a = AssembleLumped(model);
  ExcitationAmplitudes f0(1);
  f0[0] = 5.0;
  const double w = 2 * kPi * 40.0;
  const cd expected = 5.0 / (k * cd(1.0, eta) - w * w * m);
  EXPECT_NEAR(std::abs(LumpedDirectResponse(a, f0, w)[0] - expected), 0.0,
              1e-12 * std::abs(expected));
}

TEST(LumpedModes, ModalExpansionEqualsDirectSolveOnSeed002) {
  const AssembledLumped a = AssembleLumped(Seed002HalfVehicle());
  const ComplexModes modes = SolveComplexModes(a);
  ExcitationAmplitudes z(2);
  z[0] = 1.0;
  z[1] = std::polar(0.7, 1.1);
  // Includes the near-degenerate pairs (82.2, 515.6/516.2 Hz) and a resonance (160.5 Hz).
  for (double f : {5.0, 30.0, 82.2, 130.0, 160.5, 300.0, 516.0, 600.0}) {
    const double w = 2 * kPi * f;
    const Eigen::VectorXcd direct = LumpedDirectResponse(a, z, w);
    const ModalResponse modal = ModalExpansion(a, modes, z, w);
    // Two independent methods in double precision on a system with condition ~1e5: 1e-8.
    EXPECT_LT((modal.total - direct).norm(), 1e-8 * direct.norm()) << f << " Hz";
    EXPECT_LT((modal.contribution.rowwise().sum() - modal.total).norm(), 1e-14 * direct.norm());
  }
}

}  // namespace solve_lumped_modes_test
}  // namespace nvh

namespace nvh {
namespace solve_lumped_modes_test {

// m on k and c to ground: s = -zeta w_n +- i w_n sqrt(1 - zeta^2), zeta = c / (2 sqrt(k m)).
TEST(LumpedDampedModes, ViscousOscillatorMatchesClosedForm) {
  const double m = 4.0, k = 1.6e5, c = 240.0;  // w_n = 200 rad/s, zeta = 0.15
  LumpedModel model;
  model.dofs = {{"x", DofKind::kTranslation, m}};
  LumpedSpring s{"k", {"x", "", 0.0}, {}, k, 0.0};
  s.damping = c;
  model.springs = {s};
  const AssembledLumped a = AssembleLumped(model);
  const DampedModes d = SolveDampedModes(a);
  ASSERT_EQ(d.root.size(), 1);
  const double wn = 200.0, zeta = 0.15;
  // Dense QR eigensolver of a 2 x 2 companion matrix: rounding only.
  EXPECT_NEAR(d.root[0].real(), -zeta * wn, 1e-9 * wn);
  EXPECT_NEAR(d.root[0].imag(), wn * std::sqrt(1 - zeta * zeta), 1e-9 * wn);
  EXPECT_NEAR(d.damping_ratio[0], zeta, 1e-12);
  EXPECT_NEAR(d.undamped_frequency_hz[0], wn / (2 * kPi), 1e-9);
  // Direct response with the dashpot: 1 / (k - w^2 m + i w c).
  model.excitations = {{"push", "x", ExcitationKind::kForce}};
  const AssembledLumped f = AssembleLumped(model);
  const double w = 180.0;
  const cd u = LumpedDirectResponse(f, Eigen::VectorXcd::Constant(1, 1.0), w)[0];
  EXPECT_LT(std::abs(u - 1.0 / cd(k - w * w * m, w * c)), 1e-12 * std::abs(u));
  // The hysteretic modal expansion does not hold with dashpots: said, not computed wrongly.
  EXPECT_THROW(ModalExpansion(f, SolveComplexModes(f), Eigen::VectorXcd::Constant(1, 1.0), w),
               SolveError);
}

// Rayleigh damping C = alpha M + beta K keeps the real modes: zeta_i = alpha / (2 w_i) + beta w_i
// / 2.
TEST(LumpedDampedModes, ProportionalDampingOfTheChainMatchesTheModalRatios) {
  Chain chain;
  chain.eta1 = chain.eta2 = 0;
  LumpedModel model = chain.Model();
  const double beta = 2e-3;  // stiffness-proportional only: each dashpot c = beta k
  for (LumpedSpring& s : model.springs) s.damping = beta * s.stiffness;
  const AssembledLumped a = AssembleLumped(model);
  const RealModes real = SolveRealModes(a);
  const DampedModes d = SolveDampedModes(a);
  ASSERT_EQ(d.root.size(), 2);
  for (int i = 0; i < 2; ++i) {
    const double wi = 2 * kPi * real.frequency_hz[i];
    EXPECT_NEAR(d.damping_ratio[i], beta * wi / 2, 1e-10) << i;
    EXPECT_NEAR(d.undamped_frequency_hz[i], real.frequency_hz[i], 1e-9 * real.frequency_hz[i]);
  }
}

}  // namespace solve_lumped_modes_test
}  // namespace nvh
