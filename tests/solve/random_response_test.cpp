// Random response (solve/random_response.h): an SDOF under white-noise force against the closed
// form mean square, lagged inputs against the closed form of two equal paths, and the spectral
// matrix's algebra.
#include "solve/random_response.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "core/constants.h"
#include "core/error.h"
#include "model/lumped_model.h"
#include "solve/lumped_modes.h"

namespace nvh {
namespace solve_random_response_test {

TEST(RandomResponse, SdofUnderWhiteNoiseHasTheClosedFormMeanSquare) {
  // x'' m + c x' + k x = F, F white with one-sided PSD G (N^2/Hz): the mean square of x is
  // G / (4 k c) (the integral of |H|^2 over f in [0, inf)). The lumped solver gives H; the grid
  // runs 1e-3 to 1e3 x f_n, log-spaced: the tails outside hold < 1e-5 of the integral, the
  // trapezoid's error on 2e5 steps is below that: 1e-4 relative.
  const double m = 4.0, k = 1.6e5, c = 80.0, g = 2.5;
  LumpedModel model;
  model.where = "sdof";
  model.dofs = {{"x", DofKind::kTranslation, m}};
  LumpedSpring s;
  s.name = "k";
  s.a.dof = "x";
  s.stiffness = k;
  s.damping = c;
  model.springs = {s};
  model.excitations = {{"force", "x", ExcitationKind::kForce}};
  const AssembledLumped a = AssembleLumped(model);
  const double fn = std::sqrt(k / m) / kTwoPi;
  std::vector<double> f, psd;
  const int n = 200000;
  for (int i = 0; i <= n; ++i) {
    f.push_back(1e-3 * fn * std::pow(1e6, static_cast<double>(i) / n));
    const Eigen::VectorXcd h =
        LumpedDirectResponse(a, Eigen::VectorXcd::Ones(1), kTwoPi * f.back());
    const Eigen::MatrixXcd sy = ResponseSpectra(Eigen::MatrixXcd::Constant(1, 1, h(0)),
                                                Eigen::MatrixXcd::Constant(1, 1, g));
    psd.push_back(sy(0, 0).real());
  }
  const double exact = g / (4 * k * c);
  EXPECT_NEAR(MeanSquare(f, psd), exact, 1e-4 * exact);
}

TEST(RandomResponse, TwoEqualPathsWithALagGiveTheInterferencePattern) {
  // y = h (x_1 + x_2), x_2 = x_1 delayed by tau: S_y = |h|^2 G |1 + e^{-i w tau}|^2
  // = 2 |h|^2 G (1 + cos w tau): round-off.
  const std::complex<double> h(0.3, -1.2);
  const double g = 1.7, tau = 0.0125;
  for (double f : {0.0, 13.0, 40.0, 80.0, 111.0}) {
    const Eigen::MatrixXcd sx = LaggedInputSpectra(g, f, {0.0, tau});
    Eigen::MatrixXcd hm(1, 2);
    hm << h, h;
    const double sy = ResponseSpectra(hm, sx)(0, 0).real();
    EXPECT_NEAR(sy, 2 * std::norm(h) * g * (1 + std::cos(kTwoPi * f * tau)), 1e-12) << f;
  }
  // At 40 Hz w tau = pi: the two inputs cancel.
  Eigen::MatrixXcd hm(1, 2);
  hm << h, h;
  EXPECT_NEAR(ResponseSpectra(hm, LaggedInputSpectra(g, 40.0, {0.0, tau}))(0, 0).real(), 0.0,
              1e-12);
}

TEST(RandomResponse, LaggedSpectraAreHermitianRankOne) {
  // Fully coherent inputs: S_x = G v v^H with v_i = e^{-i w tau_i}, Hermitian with one nonzero
  // eigenvalue n G.
  const Eigen::MatrixXcd s = LaggedInputSpectra(3.0, 7.5, {0.0, 0.05, 0.31, 0.36});
  EXPECT_LT((s - s.adjoint()).norm(), 1e-14);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> eig(s);
  EXPECT_NEAR(eig.eigenvalues()(3), 12.0, 1e-12);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(eig.eigenvalues()(i), 0.0, 1e-12);
}

TEST(RandomResponse, BadSizesAndGridsAreInputErrors) {
  EXPECT_THROW(ResponseSpectra(Eigen::MatrixXcd::Ones(2, 3), Eigen::MatrixXcd::Ones(2, 2)),
               InputError);
  EXPECT_THROW(MeanSquare({1, 1, 2}, {1, 1, 1}), InputError);
  EXPECT_THROW(MeanSquare({1, 2}, {1}), InputError);
}

}  // namespace solve_random_response_test
}  // namespace nvh
