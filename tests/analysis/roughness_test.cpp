// Tests of the roughness spectra: the ISO 3095:2013 limit table, validation, the incoherent
// sum, and band mean squares at a speed against closed forms of the interpolation model
// (flat spectrum: exact band values; constant slope: the sinh(x)/x factor).
#include "analysis/roughness.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "acoustics/levels.h"
#include "core/error.h"

namespace nvh {
namespace analysis_roughness_test {

double Lg(double x) {
  return std::log10(x);
}

// A base-10 one-third-octave wavelength grid from 2 mm to 0.5 m with levels level(i).
template <class F>
RoughnessSpectrum ThirdOctaves(F level) {
  std::vector<double> lam, lev;
  for (int x = -27; x <= -3; ++x) {  // lambda = 10^(x/10) m
    lam.push_back(std::pow(10.0, x / 10.0));
    lev.push_back(level(x));
  }
  return RoughnessSpectrum(lam, lev, "test");
}

TEST(Roughness, Iso3095LimitTable) {
  // Expected: the ISO 3095:2013 limit as tabulated in FACTS.md (dB re 1 um).
  const RoughnessSpectrum iso = Iso3095Limit();
  ASSERT_EQ(iso.size(), 22);
  EXPECT_DOUBLE_EQ(iso.wavelength_m().front(), 0.00315);
  EXPECT_DOUBLE_EQ(iso.wavelength_m().back(), 0.4);
  EXPECT_DOUBLE_EQ(iso.level_db().front(), -11.0);
  EXPECT_DOUBLE_EQ(iso.level_db().back(), 17.1);
  for (int i = 0; i < iso.size(); ++i) {
    if (iso.wavelength_m()[i] == 0.1) {
      EXPECT_DOUBLE_EQ(iso.level_db()[i], 4.9);
    }
  }
}

TEST(Roughness, ValidationNamesTheRow) {
  try {
    RoughnessSpectrum({0.01, 0.02, 0.015}, {0.0, 1.0, 2.0}, "rail.csv");
    FAIL() << "descending wavelength accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "rail.csv:row 3");
  }
  try {
    RoughnessSpectrum({0.01, 0.02}, {0.0, std::nan("")}, "wheel.csv");
    FAIL() << "NaN level accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "wheel.csv:row 2");
  }
  EXPECT_THROW(RoughnessSpectrum({0.01}, {0.0, 1.0}), InputError);
  EXPECT_THROW(RoughnessSpectrum({}, {}), InputError);
  EXPECT_THROW(RoughnessSpectrum({-0.01, 0.02}, {0.0, 1.0}), InputError);
}

TEST(Roughness, IncoherentSumOfEqualSpectraAddsThreeDb) {
  // Energy sum of two equal levels: L + 10 lg 2 (exact); tolerance is rounding only.
  const auto a = ThirdOctaves([](int x) { return 0.5 * x; });
  const auto sum = CombineIncoherent(a, a);
  for (int i = 0; i < a.size(); ++i)
    EXPECT_NEAR(sum.level_db()[i], a.level_db()[i] + 10.0 * Lg(2.0), 1e-12);
  const RoughnessSpectrum other({0.01, 0.0125}, {0.0, 0.0});
  EXPECT_THROW(CombineIncoherent(a, other), InputError);
}

TEST(Roughness, FlatSpectrumBandMeanSquareIsTheBandValue) {
  // A flat 10 dB spectrum: S is constant, so the mean square over the frequency band that
  // maps onto one wavelength band (f = V / lambda, same base-10 third) is that band's r^2
  // exactly. Tolerance 1e-10 relative: Gauss quadrature of a constant.
  const auto flat = ThirdOctaves([](int) { return 10.0; });
  const double v = 50.0 / 3.6;
  const double r2 = DbToPower(10.0, kDisplacementRef);
  for (double lambda : {0.004, 0.01, 0.05}) {
    const double fc = v / lambda, g = std::pow(10.0, 0.05);
    const double ms = RoughnessMeanSquareInBand(flat, v, fc / g, fc * g);
    EXPECT_NEAR(ms / r2, 1.0, 1e-10) << lambda;
  }
  // Two adjacent bands give twice the power.
  const double fc = v / 0.01, g = std::pow(10.0, 0.05);
  EXPECT_NEAR(RoughnessMeanSquareInBand(flat, v, fc / g, fc * g * g * g) / r2, 2.0, 1e-10);
}

TEST(Roughness, SlopedSpectrumFollowsSinhFactor) {
  // Levels rising 6 dB per band: ln S is linear in u = ln(lambda) with slope beta, and the
  // integral over one band of width w centred on band i is r_i^2 sinh(y)/y, y = beta w / 2
  // = 6 ln(10) / 20. Tolerance 1e-9 relative: 8-point Gauss on an exponential.
  const auto sloped = ThirdOctaves([](int x) { return 6.0 * (x + 20); });
  const double v = 20.0, y = 6.0 * std::numbers::ln10 / 20.0;
  const double factor = std::sinh(y) / y;
  for (int x : {-24, -20, -10}) {
    const double lambda = std::pow(10.0, x / 10.0), g = std::pow(10.0, 0.05);
    const double ms = RoughnessMeanSquareInBand(sloped, v, v / lambda / g, v / lambda * g);
    const double r2 = DbToPower(6.0 * (x + 20), kDisplacementRef);
    EXPECT_NEAR(ms / (r2 * factor), 1.0, 1e-9) << x;
  }
  std::printf("  6 dB/band slope: band mean square / band value = %.6f (sinh(y)/y)\n", factor);
}

TEST(Roughness, SpeedScalingAndPsdConsistency) {
  const RoughnessSpectrum iso = Iso3095Limit();
  // Doubling V and the band edges maps the same wavelengths: identical mean square (exact
  // up to rounding).
  const double a = RoughnessMeanSquareInBand(iso, 10.0, 200.0, 400.0);
  const double b = RoughnessMeanSquareInBand(iso, 20.0, 400.0, 800.0);
  EXPECT_NEAR(a / b, 1.0, 1e-12);
  // The PSD integrated over frequency (trapezoid, 0.05 Hz lines) equals the band value: a
  // second route through S(ln(V/f))/f. Tolerance 1e-4: trapezoid error on a smooth density.
  double trap = 0.0;
  const double df = 0.05;
  for (double f = 200.0; f < 400.0 - 1e-9; f += df)
    trap += 0.5 * df * (RoughnessPsd(iso, 10.0, f) + RoughnessPsd(iso, 10.0, f + df));
  EXPECT_NEAR(trap / a, 1.0, 1e-4);
  // A constant filter |H|^2 = 0.25 scales the result.
  const double filtered =
      RoughnessMeanSquareInBand(iso, 10.0, 200.0, 400.0, [](double) { return 0.25; });
  EXPECT_NEAR(filtered / a, 0.25, 1e-12);
}

TEST(Roughness, ExtrapolationBeyondTheTable) {
  const RoughnessSpectrum iso = Iso3095Limit();
  // Wavelengths beyond the outer band edge: none by default, the end level when held.
  EXPECT_EQ(RoughnessLogDensity(iso, 1.0), 0.0);
  EXPECT_EQ(RoughnessLogDensity(iso, 0.001), 0.0);
  const double end = DbToPower(17.1, kDisplacementRef) / ThirdOctaveLogWidth();
  EXPECT_NEAR(RoughnessLogDensity(iso, 1.0, RoughnessExtrapolation::kHoldEndLevel) / end, 1.0,
              1e-12);
  // Inside the outermost half band the end density holds.
  EXPECT_NEAR(RoughnessLogDensity(iso, 0.42) / end, 1.0, 1e-12);
}

}  // namespace analysis_roughness_test
}  // namespace nvh
