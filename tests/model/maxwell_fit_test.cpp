// Fitting Maxwell series to stiffness laws. Targets with known answers: a Maxwell series whose
// relaxation times lie on the fit's grid (recovered exactly), the causal constant-loss power law
// K = k (i f / f_r)^alpha (loss factor tan(alpha pi / 2) at every frequency, closed form), the
// constant hysteretic law, a tabulated law and a synthetic two-port. Each fit's reported error is
// checked against an independent evaluation of the target on another grid.
#include "model/maxwell_fit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "core/constants.h"
#include "core/error.h"
#include "model/tabulated_stiffness.h"

namespace nvh {
namespace model_maxwell_fit_test {

using Complex = std::complex<double>;

MaxwellFitSettings Band(double lo, double hi, double per_decade = 2.0) {
  MaxwellFitSettings s;
  s.where = "mount.toml:law";
  s.lowest_hz = lo;
  s.highest_hz = hi;
  s.branches_per_decade = per_decade;
  return s;
}

// Causal law of constant loss factor eta: (i f / f_r)^alpha has phase alpha pi / 2.
ComplexStiffnessFn PowerLaw(double k, double eta, double f_r) {
  const double alpha = 2.0 / kPi * std::atan(eta);
  return [=](double f) { return k * std::pow(Complex(0.0, f / f_r), alpha); };
}

// Independent check: the largest relative error on a linear grid of 20001 points over the band
// (the fit measures on a log grid). Returns it.
double IndependentMaxError(const MaxwellSeries& s, const ComplexStiffnessFn& k, double lo,
                           double hi) {
  double worst = 0.0;
  for (int i = 0; i <= 20000; ++i) {
    const double f = lo + (hi - lo) * i / 20000.0;
    worst = std::max(worst, std::abs(s.At(f) - k(f)) / std::abs(k(f)));
  }
  return worst;
}

// The reported max error is what the series does: no test frequency exceeds it by more than
// `over`, by default the curvature of a smooth error between the log grid's points (ratio
// 1.0046: < 0.5 % of the error), and the linear grid, dense at the top of the band, finds the
// worst point to within 5 % (it is coarse at the bottom: 0.1 Hz steps at 20 Hz, ratio 1.005).
void ExpectErrorAsReported(const MaxwellFit& fit, const ComplexStiffnessFn& k, double lo, double hi,
                           double over = 0.005) {
  const double independent = IndependentMaxError(fit.series, k, lo, hi);
  EXPECT_LE(independent, fit.error.max_relative * (1.0 + over) + 1e-12);
  EXPECT_GE(independent, fit.error.max_relative * 0.95);
  EXPECT_LE(fit.error.rms_relative, fit.error.max_relative);
}

void ExpectPassive(const MaxwellSeries& s) {
  EXPECT_GE(s.static_stiffness, 0.0);
  for (const MaxwellBranch& b : s.branches) EXPECT_GE(b.stiffness, 0.0);
  for (double f = 1e-3; f <= 1e6; f *= 1.1) EXPECT_GE(s.At(f).imag(), 0.0) << f;
}

void Print(const char* what, const MaxwellFit& fit) {
  const FitError& e = fit.error;
  std::printf(
      "[ fit ] %s: %zu branches; relative max %.2e rms %.2e; |K| max %.3f rms %.3f dB; "
      "phase max %.2f deg; loss factor max %.4f rms %.4f\n",
      what, fit.series.branches.size(), e.max_relative, e.rms_relative, e.max_magnitude_db,
      e.rms_magnitude_db, e.max_phase_deg, e.max_loss_factor, e.rms_loss_factor);
}

TEST(MaxwellFit, RecoversASeriesWhoseRelaxationTimesAreOnItsGrid) {
  // Band 10-1000 Hz, 2 per decade, 1 decade margin: relaxation frequencies 10^(j/2) Hz, j = 0..8.
  // A target built from two of them is in the model class: recovered to rounding (1e-9).
  const MaxwellSeries truth{
      1.0e6, {{3.0e5, 1.0 / (2.0 * kPi * 10.0)}, {5.0e5, 1.0 / (2.0 * kPi * std::pow(10.0, 2.5))}}};
  const ComplexStiffnessFn target = [&](double f) { return truth.At(f); };
  const MaxwellFit fit = FitMaxwellSeries(target, Band(10.0, 1000.0));
  EXPECT_LT(fit.error.max_relative, 1e-9);
  EXPECT_NEAR(fit.series.static_stiffness, 1.0e6, 1e-3);
  double recovered = 0.0;
  for (const MaxwellBranch& b : fit.series.branches) recovered += b.stiffness;
  EXPECT_NEAR(recovered, 8.0e5, 1e-3);
}

TEST(MaxwellFit, RippleOnAConstantLossLawFallsWithBranchesPerDecade) {
  // The causal constant-loss law (eta = 0.12, 20-2000 Hz) is matched up to the ripple of discrete
  // relaxation times. Measured: about 1e-2 at 1, 1e-4 at 2, 1e-6 at 3 branches per decade;
  // asserted: at least 10x smaller per added branch per decade, and 1e-3 at the default 2.
  const ComplexStiffnessFn law = PowerLaw(1.0e6, 0.12, 200.0);
  double previous = 1.0;
  for (double n : {1.0, 2.0, 3.0}) {
    const MaxwellFit fit = FitMaxwellSeries(law, Band(20.0, 2000.0, n));
    Print(("constant-loss power law, " + std::to_string(static_cast<int>(n)) + "/decade").c_str(),
          fit);
    ExpectErrorAsReported(fit, law, 20.0, 2000.0);
    ExpectPassive(fit.series);
    EXPECT_LT(fit.error.max_relative, 0.1 * previous) << n;
    previous = fit.error.max_relative;
  }
  EXPECT_LT(FitMaxwellSeries(law, Band(20.0, 2000.0)).error.max_relative, 1e-3);
}

TEST(MaxwellFit, ConstantHystereticLawIsMatchedOnlyApproximately) {
  // k (1 + i eta) is not causal: a constant loss needs a storage part rising by (2/pi) eta ln 10
  // per decade (Kramers-Kronig), 18 % per decade at eta = 0.12. The fit splits the difference;
  // its error hardly depends on the branches (the ripple above is far smaller) and grows with
  // the band. Stated in docs/time_domain_laws.md for eta = 0.12 (measured 4.4 % for one decade,
  // 8.9 % for two): asserted below 5 % and 10 %, and reported truthfully.
  const ComplexStiffnessFn law = [](double) { return Complex(1.0e6, 1.2e5); };
  const MaxwellFit one = FitMaxwellSeries(law, Band(100.0, 1000.0));
  const MaxwellFit two = FitMaxwellSeries(law, Band(20.0, 2000.0));
  const MaxwellFit two_dense = FitMaxwellSeries(law, Band(20.0, 2000.0, 4.0));
  Print("hysteretic eta 0.12, 100-1000 Hz", one);
  Print("hysteretic eta 0.12, 20-2000 Hz", two);
  Print("hysteretic eta 0.12, 20-2000 Hz, 4/decade", two_dense);
  ExpectErrorAsReported(one, law, 100.0, 1000.0);
  ExpectErrorAsReported(two, law, 20.0, 2000.0);
  EXPECT_LT(one.error.max_relative, 0.05);
  EXPECT_LT(two.error.max_relative, 0.10);
  EXPECT_GT(two_dense.error.max_relative, 0.8 * two.error.max_relative);  // not a ripple
  ExpectPassive(two.series);
}

TEST(MaxwellFit, TabulatedLawWithinTheReportedError) {
  // A measured-style table: one-third-octave rows 20-2000 Hz of a law of loss factor 0.2 whose
  // magnitude rises as f^0.126 (the constant-loss law), interpolated linearly between rows.
  const ComplexStiffnessFn smooth = PowerLaw(2.0e6, 0.2, 100.0);
  std::vector<double> f;
  std::vector<TwoPortStiffness> rows;
  for (int x = 13; x <= 33; ++x) {  // band numbers: 10^(x/10) Hz, 19.95-1995 Hz
    f.push_back(std::pow(10.0, x / 10.0));
    const Complex k = smooth(f.back());
    rows.push_back({k, k, k});
  }
  const TabulatedStiffness table("k_table.csv", f, rows);
  const ComplexStiffnessFn law = [&](double hz) { return table.At(hz).k12; };
  const MaxwellFit fit = FitMaxwellSeries(law, Band(20.0, 1995.0));
  Print("tabulated, eta 0.2, 20-1995 Hz", fit);
  // Linear interpolation puts corners in the error at the rows, which the log error grid can miss
  // by half a spacing (0.23 % in frequency); near a corner the error changes by a few times
  // that fraction of itself: 3 % allowance over the reported maximum.
  ExpectErrorAsReported(fit, law, 20.0, 1995.0, 0.03);
  ExpectPassive(fit.series);
  // The table is the smooth law to interpolation error (< 0.2 % between third-octave rows for
  // an f^0.126 law), which a passive fit can follow: the fit error stays below 0.5 %.
  EXPECT_LT(fit.error.max_relative, 5e-3);
}

TEST(MaxwellFit, StaysPassiveForAnActiveTarget) {
  // K = k (1 - 0.1 i) has Im K < 0: no passive series reaches it. Im K_fit >= 0 gives the lower
  // bound |K_fit - K| >= 0.1 k, i.e. relative error >= 0.1 / |1 - 0.1 i| = 0.0995.
  const ComplexStiffnessFn law = [](double) { return Complex(1.0e6, -1.0e5); };
  const MaxwellFit fit = FitMaxwellSeries(law, Band(20.0, 2000.0));
  ExpectPassive(fit.series);
  EXPECT_GE(fit.error.max_relative, 0.1 / std::sqrt(1.01) - 1e-12);
}

// A two-port whose transfer part is the constant-loss law and whose end 1 carries a grounded
// Maxwell spring on the fit's relaxation grid (2 10^(j/2) Hz for 20-2000 Hz at 2 per decade
// with a decade's margin); end 2 has none.
class SyntheticTwoPort final : public StiffnessLaw {
 public:
  TwoPortStiffness At(double f) const override {
    const Complex k12 = PowerLaw(1.0e6, 0.12, 100.0)(f);
    return {k12 + grounded.At(f), k12, k12};
  }
  MaxwellSeries grounded{2.0e5, {{1.0e5, 1.0 / (2.0 * kPi * 200.0)}}};  // 200 Hz: on the grid
};

TEST(MaxwellFit, TwoPortFitsTransferAndGroundedPartsSeparately) {
  const SyntheticTwoPort law;
  const TwoPortMaxwellFit fit = FitTwoPort(law, Band(20.0, 2000.0));
  ExpectErrorAsReported(
      fit.transfer, [&](double f) { return law.At(f).k12; }, 20.0, 2000.0);
  EXPECT_LT(fit.transfer.error.max_relative, 1e-3);  // as the constant-loss test above
  EXPECT_FALSE(fit.grounded_1.absent);
  EXPECT_LT(fit.grounded_1.error.max_relative, 1e-9);  // on the grid: recovered exactly
  EXPECT_NEAR(fit.grounded_1.series.static_stiffness, 2.0e5, 1e-3);
  EXPECT_TRUE(fit.grounded_2.absent);
  EXPECT_TRUE(fit.grounded_2.series.branches.empty());
}

TEST(MaxwellFit, TwoPortElementsGiveThePointAndBlockedTransferForces) {
  // End 1 driven, X sin(w t), end 2 blocked: the force on end 1 is transfer + grounded_1, i.e.
  // K11 = k12 + (k11 - k12); the blocked force at end 2 is the transfer element's, K12. Compared
  // with the fitted series' K(w) by projection over whole periods, to the step rule's bound
  // (w h)^2 / 4 sum k_j / |K| (tests/model/maxwell_series_test.cpp): < 1e-3 at 200 steps.
  const SyntheticTwoPort law;
  const TwoPortMaxwellFit fit = FitTwoPort(law, Band(20.0, 2000.0));
  TwoPortElements e = MakeTwoPortElements(fit, "mount");
  ASSERT_TRUE(e.transfer && e.grounded_1);
  EXPECT_EQ(e.grounded_2, nullptr);
  const double f = 150.0, w = 2.0 * kPi * f, h = 1.0 / (200.0 * f), x_amp = 1e-4;
  const int settle = 200 * 300;  // 2 s: 25 times the slowest relaxation time, 1/(2 pi 2 Hz)
  Complex f1 = 0.0, f2 = 0.0;
  for (int n = 1; n <= settle + 200; ++n) {
    const double t = n * h, u1 = x_amp * std::sin(w * t), v1 = x_amp * w * std::cos(w * t);
    const double ft = e.transfer->Evaluate(u1, v1, h).force;
    const double fg = e.grounded_1->Evaluate(u1, v1, h).force;
    e.transfer->Commit(u1, v1, h);
    e.grounded_1->Commit(u1, v1, h);
    if (n > settle) {
      const Complex phasor(std::sin(w * t), std::cos(w * t));
      f1 += (ft + fg) * phasor / 100.0;  // 2 / N with N = 200 steps per period
      f2 += ft * phasor / 100.0;
    }
  }
  const Complex k11 = fit.transfer.series.At(f) + fit.grounded_1.series.At(f);
  const Complex k12 = fit.transfer.series.At(f);
  std::printf(
      "[ two-port ] 150 Hz, time vs frequency domain: K11 %.2e, K12 %.2e; fit vs law "
      "K11 %.2e\n",
      std::abs(f1 / x_amp - k11) / std::abs(k11), std::abs(f2 / x_amp - k12) / std::abs(k12),
      std::abs(k11 - law.At(f).k11) / std::abs(law.At(f).k11));
  EXPECT_LT(std::abs(f1 / x_amp - k11) / std::abs(k11), 1e-3);
  EXPECT_LT(std::abs(f2 / x_amp - k12) / std::abs(k12), 1e-3);
  // And the fitted two-port is the law's, within the fits' errors.
  EXPECT_LT(std::abs(k11 - law.At(f).k11) / std::abs(law.At(f).k11), 2e-3);
}

void ExpectFitInputError(
    MaxwellFitSettings s, const std::string& words,
    ComplexStiffnessFn law = [](double) { return Complex(1e6, 1e5); }) {
  try {
    FitMaxwellSeries(law, s);
    FAIL() << "no InputError, expected one mentioning " << words;
  } catch (const InputError& err) {
    EXPECT_EQ(err.where(), "mount.toml:law");
    EXPECT_NE(std::string(err.what()).find(words), std::string::npos) << err.what();
  }
}

TEST(MaxwellFit, RejectsBadBandsAndTargets) {
  ExpectFitInputError(Band(100.0, 100.0), "needs f_lo < f_hi");
  ExpectFitInputError(Band(200.0, 100.0), "needs f_lo < f_hi");
  ExpectFitInputError(Band(0.0, 100.0), "lowest frequency must be finite and > 0");
  ExpectFitInputError(Band(-5.0, 100.0), "lowest frequency must be finite and > 0");
  ExpectFitInputError(Band(10.0, 100.0, 0.0), "branches per decade");
  MaxwellFitSettings few = Band(10.0, 100.0, 4.0);
  few.samples_per_decade = 10.0;
  ExpectFitInputError(few, "samples per decade");
  ExpectFitInputError(Band(10.0, 100.0), "non-finite or zero at",
                      [](double f) { return f > 50.0 ? Complex(0.0, 0.0) : Complex(1e6, 0.0); });
}

}  // namespace model_maxwell_fit_test
}  // namespace nvh
