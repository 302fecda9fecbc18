// Track irregularity PSDs (analysis/track_irregularity.h): [coach-ride]'s Indian Railways laws in
// SI, and the mean square conserved from the spatial to the temporal PSD in both spatial units
// (closed-form integral of the power law).
#include "analysis/track_irregularity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.h"

namespace nvh {
namespace analysis_track_irregularity_test {

// The integral of C x^-N from a to b.
double PowerIntegral(double c, double n, double a, double b) {
  return c * (std::pow(b, 1 - n) - std::pow(a, 1 - n)) / (1 - n);
}

// Trapezoid on a fine log grid of G(f) over [f0, f1].
double TemporalMeanSquare(const IrregularityPsd& p, double v, double f0, double f1) {
  const int n = 200000;
  double sum = 0, prev_f = f0, prev_g = TemporalPsd(p, v, f0);
  for (int i = 1; i <= n; ++i) {
    const double f = f0 * std::pow(f1 / f0, static_cast<double>(i) / n);
    const double g = TemporalPsd(p, v, f);
    sum += 0.5 * (f - prev_f) * (g + prev_g);
    prev_f = f;
    prev_g = g;
  }
  return sum;
}

TEST(TrackIrregularity, IndianLawsInSquareMetres) {
  // [coach-ride] eq. 1-2 in mm^2/(cycle/m): at Omega = 1 cycle/m, 0.0958 and 0.0554 mm^2 per
  // cycle/m, i.e. 1e-6 of that in m^2.
  EXPECT_DOUBLE_EQ(SpatialPsd(IndianVerticalIrregularity(), 1.0), 0.0958e-6);
  EXPECT_DOUBLE_EQ(SpatialPsd(IndianLateralIrregularity(), 1.0), 0.0554e-6);
  const IrregularityPsd v = IndianVerticalIrregularity();
  EXPECT_NEAR(SpatialPsd(v, 0.1) / SpatialPsd(v, 1.0), std::pow(10.0, 2.1382), 1e-9);
  // Outside 0.5-250 m (Omega 0.004-2 cycles/m): nothing.
  EXPECT_EQ(SpatialPsd(v, 0.003), 0.0);
  EXPECT_EQ(SpatialPsd(v, 2.5), 0.0);
}

TEST(TrackIrregularity, MeanSquareIsConservedAtSpeedInBothUnits) {
  // Passed at v, the wavelengths 0.5-250 m excite f = v / lambda; the mean square over that
  // band equals the spatial integral. Trapezoid on 2e5 log steps: 1e-6 relative.
  const double v = 25.0;
  IrregularityPsd p = IndianVerticalIrregularity();
  const double spatial =
      PowerIntegral(p.coefficient, p.exponent, 1 / p.wavelength_max, 1 / p.wavelength_min);
  EXPECT_NEAR(TemporalMeanSquare(p, v, v / p.wavelength_max, v / p.wavelength_min), spatial,
              1e-6 * spatial);
  // The same road in rad/m: S_r(Omega_r) = S(Omega_r / 2 pi) / 2 pi has C_r = C (2 pi)^(N - 1).
  IrregularityPsd r = p;
  r.unit = SpatialFrequencyUnit::kRadiansPerMetre;
  r.coefficient = p.coefficient * std::pow(2 * std::numbers::pi, p.exponent - 1);
  for (double f : {0.2, 1.0, 7.0, 40.0})
    EXPECT_NEAR(TemporalPsd(r, v, f), TemporalPsd(p, v, f), 1e-12 * TemporalPsd(p, v, f)) << f;
  EXPECT_EQ(TemporalPsd(p, v, 0.05), 0.0);  // 500 m: longer than the law's 250 m
}

TEST(TrackIrregularity, BadLawsNameTheInput) {
  IrregularityPsd p = IndianVerticalIrregularity();
  p.where = "ride.toml:9:analysis[0].ride";
  p.coefficient = 0;
  EXPECT_THROW(ValidateIrregularity(p), InputError);
  p = IndianVerticalIrregularity();
  p.wavelength_min = 300;
  try {
    ValidateIrregularity(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lambda_min < lambda_max"), std::string::npos);
  }
}

}  // namespace analysis_track_irregularity_test
}  // namespace nvh
