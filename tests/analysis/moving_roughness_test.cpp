// Tests of the moving-roughness contact forces (seed 000 eq. 22): the limits where one
// receptance dominates, a single wheel (mass on contact spring on a rail spring) solved from
// its equations of motion, the absence of lateral force without vertical-lateral cross terms,
// and the assembly of the rail and contact matrices.
#include "analysis/moving_roughness.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "core/constants.h"
#include "core/error.h"

namespace nvh {
namespace analysis_moving_roughness_test {

using cd = std::complex<double>;

// A plausible wheel receptance matrix for N wheels: per wheel vertical/lateral point terms,
// a vertical-lateral cross term and a wheel-to-wheel term (symmetric, reciprocity).
Eigen::MatrixXcd WheelMatrix(int n, double w, double cross) {
  Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(2 * n, 2 * n);
  const double m = 600.0;  // kg, unsprung mass share
  for (int j = 0; j < n; ++j) {
    a(2 * j, 2 * j) = cd(-1.0 / (m * w * w), -1e-11);
    a(2 * j + 1, 2 * j + 1) = cd(-2.0 / (m * w * w), -3e-11);
    a(2 * j, 2 * j + 1) = a(2 * j + 1, 2 * j) = cross * cd(-0.3 / (m * w * w), 0.0);
  }
  for (int j = 0; j + 1 < n; j += 2)  // wheels 2j, 2j+1 share an axle
    a(2 * j, 2 * j + 2) = a(2 * j + 2, 2 * j) = cd(-0.5 / (m * w * w), 0.0);
  return a;
}

TEST(RollingForces, DominantReceptanceSetsTheForce) {
  // When one receptance alpha dwarfs the others in every row, F = -r / alpha for the excited
  // DOF. Tolerance 1e-6: the neglected receptances are 1e-8 of the dominant one.
  const int n = 4;
  const double w = 2.0 * kPi * 200.0;
  const Eigen::MatrixXcd small = 1e-8 * WheelMatrix(n, w, 1.0);
  const Eigen::MatrixXcd zero = Eigen::MatrixXcd::Zero(2 * n, 2 * n);
  const cd alpha(2e-6, -5e-7);
  const Eigen::MatrixXcd big = alpha * Eigen::MatrixXcd::Identity(2 * n, 2 * n);
  // Rail dominates (very soft rail).
  Eigen::MatrixXcd f = ContactForcesPerUnitRoughness(small, big, zero);
  for (int j = 0; j < n; ++j) EXPECT_NEAR(std::abs(f(2 * j, j) * alpha + 1.0), 0.0, 1e-6) << j;
  // Wheel dominates.
  f = ContactForcesPerUnitRoughness(big, small, zero);
  for (int j = 0; j < n; ++j) EXPECT_NEAR(std::abs(f(2 * j, j) * alpha + 1.0), 0.0, 1e-6) << j;
}

TEST(RollingForces, SingleWheelMatchesEquationsOfMotion) {
  // Wheel mass m on the Hertz spring K_H on a rail spring k_r (1 + i eta), roughness dip r
  // between wheel and spring. Equations (upward displacements u_w, u_r; compression positive):
  //   F = K_H (u_r - u_w - r),  -m w^2 u_w = F,  k_r u_r = -F
  // give u_w = -F/(m w^2), u_r = -F/k_r and F = -K_H r / (1 + K_H/k_r - K_H/(m w^2)).
  // The matrix route uses alpha_W = -1/(m w^2), alpha_R = 1/k_r, alpha_C = 1/K_H.
  // Tolerance 1e-12 relative. Also: the denominator D = 1/K_H + 1/k_r - 1/(m w^2) has a
  // frequency-independent imaginary part (hysteretic k_r), so |F| peaks where Re D = 0:
  // w0^2 = 1 / (m (1/K_H + Re(1/k_r))). Tolerance 0.5 %: the 0.25 Hz scan step.
  const double m = 600.0, kh = 1.2e9, kr_re = 2.0e8, eta = 0.3;
  const cd kr(kr_re, kr_re * eta);
  double best_f = 0.0, best = 0.0;
  for (double f = 20.0; f <= 400.0; f += 0.25) {
    const double w = 2.0 * kPi * f;
    Eigen::MatrixXcd aw = Eigen::MatrixXcd::Zero(2, 2), ar = aw, ac = aw;
    aw(0, 0) = -1.0 / (m * w * w);
    aw(1, 1) = -1.0 / (m * w * w);
    ar(0, 0) = 1.0 / kr;
    ar(1, 1) = 1.0 / kr;
    ac(0, 0) = 1.0 / kh;
    ac(1, 1) = 1.0 / kh;
    const Eigen::MatrixXcd force = ContactForcesPerUnitRoughness(aw, ar, ac);
    const cd expected = -kh / (1.0 + kh / kr - kh / (m * w * w));
    ASSERT_NEAR(std::abs(force(0, 0) / expected - 1.0), 0.0, 1e-12) << f;
    EXPECT_EQ(force(1, 0), cd(0.0));
    if (std::abs(force(0, 0)) > best) best = std::abs(force(0, 0)), best_f = f;
  }
  const double f0 = 1.0 / std::sqrt(m * (1.0 / kh + std::real(1.0 / kr))) / (2.0 * kPi);
  EXPECT_NEAR(best_f / f0, 1.0, 0.005);
  std::printf("  single wheel: |F| peak at %.2f Hz, closed-form resonance %.2f Hz\n", best_f, f0);
}

TEST(RollingForces, NoLateralForceWithoutCrossTerms) {
  // Vertical roughness drives lateral force only through vertical-lateral cross receptances:
  // with them zero the lateral rows vanish exactly; with them present they do not.
  const int n = 4;
  const double w = 2.0 * kPi * 300.0;
  std::vector<cd> cv(n, cd(1.0 / 1.2e9, 0.0)), cl(n, cd(1.0 / 6e8, -2e-9));
  const Eigen::MatrixXcd ac = ContactReceptanceMatrix(cv, cl);
  const std::vector<ContactPoint> pts{{0, 0.0}, {1, 0.0}, {0, 2.5}, {1, 2.5}};
  auto rv = [](double d) { return cd(4e-9, -3e-9) * std::exp(-0.8 * d); };
  auto rl = [](double d) { return cd(8e-9, -6e-9) * std::exp(-0.5 * d); };
  const Eigen::MatrixXcd ar = RailReceptanceMatrix(pts, rv, rl, true);
  Eigen::MatrixXcd f = ContactForcesPerUnitRoughness(WheelMatrix(n, w, 0.0), ar, ac);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) EXPECT_EQ(std::abs(f(2 * i + 1, j)), 0.0) << i << "," << j;
  f = ContactForcesPerUnitRoughness(WheelMatrix(n, w, 1.0), ar, ac);
  EXPECT_GT(std::abs(f(1, 0)), 1e-3 * std::abs(f(0, 0)));
  // The per-unit-roughness columns agree with ContactForces for the same r.
  Eigen::VectorXcd r = Eigen::VectorXcd::Zero(2 * n);
  r(4) = 1.0;
  const Eigen::VectorXcd one = ContactForces(WheelMatrix(n, w, 1.0), ar, ac, r);
  EXPECT_NEAR((one - f.col(2)).norm() / one.norm(), 0.0, 1e-12);
}

TEST(RollingForces, MatrixAssembly) {
  const std::vector<ContactPoint> pts{{0, 0.0}, {1, 0.0}, {0, 2.5}, {1, 2.5}};
  auto rv = [](double d) { return cd(1.0 + d, 0.0); };
  auto rl = [](double d) { return cd(10.0 + d, 0.0); };
  const Eigen::MatrixXcd a = RailReceptanceMatrix(pts, rv, rl, true);
  EXPECT_EQ(a(0, 0), cd(1.0));
  EXPECT_EQ(a(1, 1), cd(10.0));
  EXPECT_EQ(a(0, 4), cd(3.5));   // same rail, 2.5 m apart
  EXPECT_EQ(a(3, 7), cd(12.5));  // lateral, rail 1
  EXPECT_EQ(a(0, 2), cd(0.0));   // rails not coupled
  EXPECT_EQ(a(0, 1), cd(0.0));   // no vertical-lateral rail coupling
  const Eigen::MatrixXcd b = RailReceptanceMatrix(pts, rv, rl, false);
  EXPECT_EQ(b(0, 4), cd(0.0));
  EXPECT_THROW(ContactForcesPerUnitRoughness(Eigen::MatrixXcd::Zero(3, 3), a, a), InputError);
  EXPECT_THROW(ContactForcesPerUnitRoughness(a, a, Eigen::MatrixXcd::Zero(6, 6)), InputError);
  const Eigen::MatrixXcd z = Eigen::MatrixXcd::Zero(8, 8);
  EXPECT_THROW(ContactForcesPerUnitRoughness(z, z, z), SolveError);
}

}  // namespace analysis_moving_roughness_test
}  // namespace nvh
