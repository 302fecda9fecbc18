// Ride comfort weightings and indices (acoustics/ride_comfort.h) against published tables, closed
// forms and a second evaluation written here in real arithmetic (magnitudes of each filter stage)
// rather than the library's complex product. Sources of every table are named at the table.
#include "acoustics/ride_comfort.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/error.h"

namespace nvh {
namespace acoustics_ride_comfort_test {

// ---------------------------------------------------------------------------------------------
// An independent magnitude evaluator. Parameters from ISO 2631-1:1997 Table A.2 (Wc, Wd, Wk) and
// ISO 2631-4 / ISO 8041-1 (Wb), stage magnitudes in closed form:
//   |H_h| = 1/sqrt(1 + (f1/f)^4), |H_l| = 1/sqrt(1 + (f/f2)^4)     (2nd-order Butterworth)
//   |H_t| = sqrt(1 + (f/f3)^2) / sqrt((1 - (f/f4)^2)^2 + (f/(Q4 f4))^2)
//   |H_s| = sqrt((f5^2 - f^2)^2 + (f f5/Q5)^2) / sqrt((f6^2 - f^2)^2 + (f f6/Q6)^2)
struct Stages {
  double f1, f2, f3, f4, q4, f5, q5, f6, q6, k;  // f5 = 0: no upward step
};

Stages StagesOf(RideWeighting w) {
  switch (w) {
    case RideWeighting::kWb:
      return {0.4, 100, 16, 16, 0.55, 2.5, 0.9, 4.0, 0.95, 1.024};
    case RideWeighting::kWc:
      return {0.4, 100, 8, 8, 0.63, 0, 0, 0, 0, 1.0};
    case RideWeighting::kWd:
      return {0.4, 100, 2, 2, 0.63, 0, 0, 0, 0, 1.0};
    case RideWeighting::kWk:
      return {0.4, 100, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91, 1.0};
  }
  return {};
}

double IndependentMagnitude(RideWeighting w, double f) {
  const Stages p = StagesOf(w);
  const double hh = 1.0 / std::sqrt(1.0 + std::pow(p.f1 / f, 4));
  const double hl = 1.0 / std::sqrt(1.0 + std::pow(f / p.f2, 4));
  const double r4 = f / p.f4;
  const double ht = std::sqrt(1.0 + (f / p.f3) * (f / p.f3)) /
                    std::sqrt((1 - r4 * r4) * (1 - r4 * r4) + (r4 / p.q4) * (r4 / p.q4));
  double hs = 1.0;
  if (p.f5 > 0) {
    const double a = p.f5 * p.f5 - f * f, b = f * p.f5 / p.q5;
    const double c = p.f6 * p.f6 - f * f, d = f * p.f6 / p.q6;
    hs = std::sqrt(a * a + b * b) / std::sqrt(c * c + d * d);
  }
  return p.k * hh * hl * ht * hs;
}

const RideWeighting kAll[] = {RideWeighting::kWb, RideWeighting::kWc, RideWeighting::kWd,
                              RideWeighting::kWk};

// ---------------------------------------------------------------------------------------------
// ISO 8041-1:2017 Annex B, Tables B.1 (Wb), B.2 (Wc), B.3 (Wd) and B.8 (Wk): the design-goal
// factor at the exact one-third-octave centres 10^(n/10) Hz, n = -10..26, 4 significant figures.
// Transcribed from the reference data of the open-source phonometry project
// (github.com/jmrplens/phonometry, tests/reference_data/vibration.py), which states they were
// checked row by row against the tables' dB column.
constexpr double kAnnexBWb[] = {
    0.02494, 0.03941, 0.06198, 0.09645, 0.1464, 0.2113,   0.2800,  0.3347, 0.3666, 0.3808,
    0.3853,  0.3864,  0.3916,  0.4168,  0.4960, 0.6653,   0.8850,  1.026,  1.054,  1.026,
    0.9745,  0.9042,  0.8144,  0.7088,  0.5973, 0.4906,   0.3950,  0.3118, 0.2389, 0.1734,
    0.1154,  0.06929, 0.03818, 0.01999, 0.0102, 0.005154, 0.002591};
constexpr double kAnnexBWc[] = {
    0.06238, 0.09858, 0.1551,  0.2415,   0.3669,   0.5302,   0.7042,  0.8442, 0.9292, 0.9716,
    0.9910,  1.000,   1.006,   1.012,    1.017,    1.023,    1.024,   1.013,  0.9739, 0.8941,
    0.7762,  0.6425,  0.5166,  0.4098,   0.3236,   0.2549,   0.2002,  0.1557, 0.1182, 0.08538,
    0.05665, 0.03394, 0.01868, 0.009772, 0.004987, 0.002518, 0.001266};
constexpr double kAnnexBWd[] = {
    0.06242, 0.09867,  0.1553,   0.2420,   0.3682,   0.5330,    0.7097,   0.8540,  0.9443,  0.9914,
    1.011,   1.007,    0.9707,   0.8913,   0.7733,   0.6398,    0.5143,   0.4081,  0.3226,  0.2550,
    0.2017,  0.1597,   0.1266,   0.1004,   0.07958,  0.06299,   0.04965,  0.03872, 0.02946, 0.02130,
    0.01414, 0.008478, 0.004668, 0.002442, 0.001246, 0.0006293, 0.0003164};
constexpr double kAnnexBWk[] = {
    0.03121, 0.04931, 0.07756, 0.1207,  0.1832,   0.2644,   0.3504,  0.4188, 0.4588, 0.4767,
    0.4825,  0.4846,  0.4935,  0.5308,  0.6335,   0.8071,   0.9648,  1.039,  1.054,  1.037,
    0.9884,  0.8989,  0.7743,  0.6373,  0.5103,   0.4031,   0.3160,  0.2451, 0.1857, 0.1339,
    0.08873, 0.05311, 0.02922, 0.01528, 0.007795, 0.003935, 0.001978};

// Half a unit in the 4th significant figure of v.
double HalfUnitOf4thFigure(double v) {
  return 0.5 * std::pow(10.0, std::floor(std::log10(v)) - 3);
}

void ExpectAnnexB(RideWeighting w, const double (&table)[37]) {
  // The table rounds to 4 significant figures, so the exact curve lies within half a unit of the
  // 4th figure of every entry. A few entries sit right at that bound (Wd at 5.01 Hz is 0.998 of
  // it, Wb at 6.31 Hz 0.988), so the tolerance carries 1% more for the last bits of arithmetic.
  for (int i = 0; i < 37; ++i) {
    const double f = std::pow(10.0, (i - 10) / 10.0);
    EXPECT_NEAR(RideWeightingMagnitude(w, f), table[i], 1.01 * HalfUnitOf4thFigure(table[i]))
        << RideWeightingName(w) << " at " << f << " Hz";
  }
}

TEST(RideComfort, WeightingsMatchIso8041AnnexB) {
  ExpectAnnexB(RideWeighting::kWb, kAnnexBWb);
  ExpectAnnexB(RideWeighting::kWc, kAnnexBWc);
  ExpectAnnexB(RideWeighting::kWd, kAnnexBWd);
  ExpectAnnexB(RideWeighting::kWk, kAnnexBWk);
}

// ---------------------------------------------------------------------------------------------
// ISO 2631-1:1997 Table 3: factors x 1000 at the NOMINAL one-third-octave frequencies 0.1-400 Hz
// (Wk, Wd), as printed (3 significant figures, 4 above 1000). Transcribed from two public
// programs found through a code search that agree with each other digit for digit (a Python
// overall_aw_value script and a C# whole-body-vibration class, the latter for 0.5-80 Hz with
// Wc as well). The table is the formula at the nominal band frequency: at the exact centres
// 10^(n/10) the Wk entries at 2.5, 3.15 and 16 Hz would miss by 2.5 to 6 units.
const double kNominalHz[] = {0.1, 0.125, 0.16, 0.2, 0.25, 0.315, 0.4, 0.5, 0.63, 0.8,
                             1,   1.25,  1.6,  2,   2.5,  3.15,  4,   5,   6.3,  8,
                             10,  12.5,  16,   20,  25,   31.5,  40,  50,  63,   80,
                             100, 125,   160,  200, 250,  315,   400};
// Strings, so that the printed precision sets the tolerance.
const char* const kTable3Wk[] = {"31.2", "48.6", "79.0", "121",  "182", "263", "352",  "418",
                                 "459",  "477",  "482",  "484",  "494", "531", "631",  "804",
                                 "967",  "1039", "1054", "1036", "988", "902", "768",  "636",
                                 "513",  "405",  "314",  "246",  "186", "132", "88.7", "54.0",
                                 "28.5", "15.2", "7.90", "3.98", "1.95"};
const char* const kTable3Wd[] = {"62.4", "97.3", "158",  "243",  "365",  "530",  "713",  "853",
                                 "944",  "992",  "1011", "1008", "968",  "890",  "776",  "642",
                                 "512",  "409",  "323",  "253",  "212",  "161",  "125",  "100",
                                 "80.0", "63.2", "49.4", "38.8", "29.5", "21.1", "14.1", "8.63",
                                 "4.55", "2.43", "1.26", "0.64", "0.31"};
const char* const kTable3Wc[] = {  // 0.5-80 Hz
    "843", "929", "972", "991", "1000", "1007", "1012", "1017", "1022", "1024", "1013", "974",
    "891", "776", "647", "512", "409",  "325",  "256",  "199",  "156",  "118",  "84.4"};

// One unit in the last printed digit of s.
double LastDigitUnit(const std::string& s) {
  const auto dot = s.find('.');
  return dot == std::string::npos ? 1.0 : std::pow(10.0, -double(s.size() - dot - 1));
}

void ExpectTable3(RideWeighting w, const char* const* table, int first, int count, int skip) {
  // Tolerance one unit of the last printed digit: half a unit for the rounding, and as much
  // again because the standard's own evaluation differs slightly from the Annex A formula at the
  // nominal frequency (Wk at 1.25 Hz gives 484.55 against 484, at 16 Hz 768.70 against 768).
  for (int i = 0; i < count; ++i) {
    if (first + i == skip) continue;
    const std::string printed = table[i];
    const double f = kNominalHz[first + i];
    EXPECT_NEAR(1000.0 * RideWeightingMagnitude(w, f), std::stod(printed), LastDigitUnit(printed))
        << RideWeightingName(w) << " at nominal " << f << " Hz";
  }
}

TEST(RideComfort, WeightingsMatchIso2631Table3AtNominalFrequencies) {
  ExpectTable3(RideWeighting::kWk, kTable3Wk, 0, 37, -1);
  // Wd at 10 Hz is printed 212 in both transcriptions; the formula and ISO 8041-1 Table B.3
  // (0.2017 at 10 Hz, an exact centre) give 202, so it is taken for a misprint and skipped.
  ExpectTable3(RideWeighting::kWd, kTable3Wd, 0, 37, 20);
  EXPECT_NEAR(1000.0 * RideWeightingMagnitude(RideWeighting::kWd, 10.0), 1000 * 0.2017, 0.05);
  ExpectTable3(RideWeighting::kWc, kTable3Wc, 7, 23, -1);
}

// ---------------------------------------------------------------------------------------------
TEST(RideComfort, LibraryAgreesWithIndependentMagnitudes) {
  // Two evaluations of one formula (complex product vs stage magnitudes): rounding only.
  for (RideWeighting w : kAll) {
    for (double f = 0.01; f < 2000.0; f *= 1.07) {
      EXPECT_NEAR(RideWeightingMagnitude(w, f) / IndependentMagnitude(w, f), 1.0, 1e-12)
          << RideWeightingName(w) << " at " << f;
    }
  }
}

TEST(RideComfort, AsymptotesBelowF1AndAboveF2) {
  // Well below f1 = 0.4 Hz: |W| -> K (f/f1)^2 (f5/f6)^2 (the step's low-frequency gain), i.e.
  // +40 dB/decade. Well above f2 = 100 Hz: |W| -> K f2^2 f4^2 / (f3 f^3), -60 dB/decade (the
  // low-pass's -40 and the transition's -20). The neglected terms are of order (f/f1)^2 and
  // f/f5 squared at 1 mHz, (f2/f)^2 and (f3/f)^2 at 100 kHz: below 1e-5 relative.
  for (RideWeighting w : kAll) {
    const Stages p = StagesOf(w);
    const double step = p.f5 > 0 ? (p.f5 / p.f6) * (p.f5 / p.f6) : 1.0;
    const double lo = 1e-3, hi = 1e5;
    const double expected_lo = p.k * (lo / p.f1) * (lo / p.f1) * step;
    const double expected_hi = p.k * p.f2 * p.f2 * p.f4 * p.f4 / (p.f3 * hi * hi * hi);
    EXPECT_NEAR(RideWeightingMagnitude(w, lo) / expected_lo, 1.0, 1e-5) << RideWeightingName(w);
    EXPECT_NEAR(RideWeightingMagnitude(w, hi) / expected_hi, 1.0, 1e-5) << RideWeightingName(w);
    // Slopes as ratios over one decade.
    EXPECT_NEAR(RideWeightingMagnitude(w, lo) / RideWeightingMagnitude(w, lo / 10), 100.0, 1e-2);
    EXPECT_NEAR(RideWeightingMagnitude(w, hi * 10) / RideWeightingMagnitude(w, hi), 1e-3, 1e-7);
  }
  EXPECT_EQ(RideWeightingMagnitude(RideWeighting::kWb, 0.0), 0.0);
}

TEST(RideComfort, MidBandGainAtTheTransitionFrequency) {
  // At f = f3 = f4 the transition is |1 + j| / |j / Q4| = sqrt(2) Q4 exactly; Butterworth stages
  // in closed form. Wd at 2 Hz and Wc at 8 Hz have no step.
  const double q4 = 0.63;
  const auto butterworth = [](double f) {
    return 1.0 / std::sqrt(1.0 + std::pow(0.4 / f, 4)) / std::sqrt(1.0 + std::pow(f / 100.0, 4));
  };
  EXPECT_NEAR(RideWeightingMagnitude(RideWeighting::kWd, 2.0),
              std::sqrt(2.0) * q4 * butterworth(2.0), 1e-12);
  EXPECT_NEAR(RideWeightingMagnitude(RideWeighting::kWc, 8.0),
              std::sqrt(2.0) * q4 * butterworth(8.0), 1e-12);
  // Wk and Wb peak near 6.3 Hz at 1.054 (ISO 8041-1 Tables B.8 and B.1): within 1% of it.
  EXPECT_NEAR(RideWeightingMagnitude(RideWeighting::kWk, 6.3), 1.054, 0.01);
  EXPECT_NEAR(RideWeightingMagnitude(RideWeighting::kWb, 6.3), 1.054, 0.01);
}

TEST(RideComfort, ResponseRejectsBadFrequencies) {
  EXPECT_THROW(RideWeightingResponse(RideWeighting::kWd, -1.0), InputError);
  EXPECT_THROW(RideWeightingResponse(RideWeighting::kWd, std::nan("")), InputError);
  EXPECT_THROW(RideWeightingResponse(RideWeighting::kWd, INFINITY), InputError);
  EXPECT_EQ(RideWeightingName(RideWeighting::kWb), "Wb");
}

// ---------------------------------------------------------------------------------------------
// Composite Simpson of g over [a, b] with n (even) intervals.
template <typename G>
double Simpson(G g, double a, double b, int n) {
  const double h = (b - a) / n;
  double sum = g(a) + g(b);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * g(a + i * h);
  return sum * h / 3.0;
}

TEST(RideComfort, WeightedRmsOfFlatPsdMatchesSimpsonOfWeighting) {
  // G = 0.01 (m/s^2)^2/Hz from 0 to 400 Hz: a_w^2 = G integral |W|^2 df. The library's trapezoid
  // on a 0.01 Hz grid against Simpson of the independent magnitudes on a 0.05 Hz grid; the
  // trapezoid's error (h^2/12) integral |g''| is of order 1e-6 relative here, so 1e-5.
  const double g0 = 0.01;
  std::vector<double> f, psd;
  for (int i = 0; i <= 40000; ++i) {
    f.push_back(0.01 * i);
    psd.push_back(g0);
  }
  for (RideWeighting w : kAll) {
    const auto w2 = [w](double x) {
      return x == 0.0 ? 0.0 : IndependentMagnitude(w, x) * IndependentMagnitude(w, x);
    };
    const double expected = std::sqrt(g0 * Simpson(w2, 0.0, 400.0, 8000));
    EXPECT_NEAR(WeightedRms(w, f, psd) / expected, 1.0, 1e-5) << RideWeightingName(w);
  }
}

TEST(RideComfort, WeightedRmsOnALogarithmicGrid) {
  // Unevenly spaced points: 0.01 Hz to 1 kHz, 4001 points evenly in ln f. Reference: Simpson in
  // u = ln f of G |W|^2 f du, 4000 intervals. Trapezoid error ~(du^2/12) integral |d2/du2|:
  // du = 0.0029, 1e-5 relative on the rms is ample.
  const double lo = std::log(0.01), hi = std::log(1000.0);
  const int n = 4000;
  std::vector<double> f, psd;
  for (int i = 0; i <= n; ++i) {
    f.push_back(std::exp(lo + (hi - lo) * i / n));
    psd.push_back(2.5e-3);
  }
  for (RideWeighting w : kAll) {
    const auto integrand = [w](double u) {
      const double x = std::exp(u), m = IndependentMagnitude(w, x);
      return 2.5e-3 * m * m * x;
    };
    const double expected = std::sqrt(Simpson(integrand, lo, hi, n));
    EXPECT_NEAR(WeightedRms(w, f, psd) / expected, 1.0, 1e-5) << RideWeightingName(w);
  }
}

TEST(RideComfort, WeightedRmsOfANarrowBand) {
  // One non-zero point of density P/df on a grid of spacing df: the trapezoid integrates the
  // hat of width 2 df to exactly P, so a_w^2 = |W(f0)|^2 P to rounding.
  const double df = 0.01, power = 0.04;  // (m/s^2)^2, i.e. 0.2 m/s^2 rms
  for (double f0 : {0.8, 5.0, 6.3, 12.5, 40.0}) {
    std::vector<double> f, psd;
    const int k0 = int(std::lround(f0 / df));
    for (int k = k0 - 50; k <= k0 + 50; ++k) {
      f.push_back(k * df);
      psd.push_back(k == k0 ? power / df : 0.0);
    }
    for (RideWeighting w : kAll) {
      EXPECT_NEAR(WeightedRms(w, f, psd), IndependentMagnitude(w, f0) * std::sqrt(power), 1e-12)
          << RideWeightingName(w) << " at " << f0;
    }
  }
  // A flat band 1% wide around 6.3 Hz: |W|^2 varies by under 0.1% across it.
  std::vector<double> f, psd;
  for (int k = 0; k <= 630; ++k) {
    f.push_back(6.3 * (0.995 + 0.01 * k / 630.0));
    psd.push_back(power / (0.01 * 6.3));
  }
  const double expected = IndependentMagnitude(RideWeighting::kWb, 6.3) * std::sqrt(power);
  EXPECT_NEAR(WeightedRms(RideWeighting::kWb, f, psd) / expected, 1.0, 1e-3);
}

TEST(RideComfort, WeightedRmsRejectsBadSpectra) {
  const std::vector<double> f = {1.0, 2.0, 3.0}, psd = {1.0, 1.0, 1.0};
  const std::vector<double> short_psd = {1.0, 1.0};
  EXPECT_THROW(WeightedRms(RideWeighting::kWd, f, short_psd), InputError);
  const std::vector<double> descending = {1.0, 3.0, 2.0}, repeated = {1.0, 2.0, 2.0};
  EXPECT_THROW(WeightedRms(RideWeighting::kWd, descending, psd), InputError);
  EXPECT_THROW(WeightedRms(RideWeighting::kWd, repeated, psd), InputError);
  const std::vector<double> negative_f = {-1.0, 2.0, 3.0}, negative_psd = {1.0, -1.0, 1.0};
  EXPECT_THROW(WeightedRms(RideWeighting::kWd, negative_f, psd), InputError);
  EXPECT_THROW(WeightedRms(RideWeighting::kWd, f, negative_psd), InputError);
  const std::vector<double> one = {1.0};
  EXPECT_THROW(WeightedRms(RideWeighting::kWd, one, one), InputError);
  try {
    WeightedRms(RideWeighting::kWd, descending, psd);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ascending"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------------------------------------
// Sperling's weighting written out here, as published (comfpy filters.py, "DB" form).
double SperlingB(bool lateral, double f) {
  const double num = 1.911 * f * f + std::pow(0.25 * f * f, 2);
  const double den = std::pow(1.0 - 0.277 * f * f, 2) + std::pow(1.563 * f - 0.0368 * f * f * f, 2);
  return (lateral ? 1.25 : 1.0) * 0.588 * std::sqrt(num / den);
}

TEST(RideComfort, SperlingWeightingFormula) {
  for (double f = 0.1; f < 50.0; f *= 1.1) {
    EXPECT_NEAR(SperlingWeighting(SperlingDirection::kVertical, f), SperlingB(false, f), 1e-12);
    EXPECT_NEAR(SperlingWeighting(SperlingDirection::kLateral, f), SperlingB(true, f), 1e-12);
  }
  EXPECT_EQ(SperlingWeighting(SperlingDirection::kVertical, 0.0), 0.0);
}

TEST(RideComfort, SperlingWeightingFollowsSperlingsCorrectionFactor) {
  // Sperling's own single-frequency form Wz = 0.896 (a^3 F(f) / f)^(1/10) with the vertical
  // correction factor F = 0.325 f^2 (0.5-5.9 Hz), 400 / f^2 (5.9-20 Hz), 1 (above 20 Hz), as
  // tabulated in the railway literature (Garg & Dukkipati; the same breakpoints and coefficients
  // appear in public code). B(f) is a smooth fit of it, (a B)^0.3 against 0.896 (a^3 F/f)^0.1:
  // the two differ by up to 5.2% in Wz between 0.5 and 20 Hz (most at the band ends and at the
  // 5.9 Hz corner of the piecewise F), so 6%. The same amplitude a enters both forms.
  const double a = 0.3;  // m/s^2 peak
  for (double f : {0.5, 0.7, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 5.9, 7.0, 8.0, 10.0, 12.0, 15.0, 20.0}) {
    const double factor = f < 5.9 ? 0.325 * f * f : (f < 20.0 ? 400.0 / (f * f) : 1.0);
    const double a_cm = 100.0 * a;
    const double original = 0.896 * std::pow(a_cm * a_cm * a_cm * factor / f, 0.1);
    EXPECT_NEAR(SperlingIndexSine(SperlingDirection::kVertical, f, a) / original, 1.0, 0.06)
        << f << " Hz";
  }
}

TEST(RideComfort, SperlingPsdFormEqualsSineFormForANarrowBand) {
  // A sinusoid of peak a has mean square a^2 / 2. A one-point hat of power a^2/2 in the PSD form
  // must give the sine form's (100 a B(f0))^0.3 (computed here from SperlingB).
  const double df = 0.01;
  for (double f0 : {1.0, 4.0, 8.0, 15.0}) {
    for (bool lateral : {false, true}) {
      const double peak = 0.5;  // m/s^2
      std::vector<double> f, psd;
      const int k0 = int(std::lround(f0 / df));
      for (int k = k0 - 3; k <= k0 + 3; ++k) {
        f.push_back(k * df);
        psd.push_back(k == k0 ? 0.5 * peak * peak / df : 0.0);
      }
      const auto dir = lateral ? SperlingDirection::kLateral : SperlingDirection::kVertical;
      const double expected = std::pow(100.0 * peak * SperlingB(lateral, f0), 0.3);
      EXPECT_NEAR(SperlingIndexFromPsd(dir, f, psd), expected, 1e-12 * expected) << f0;
      EXPECT_NEAR(SperlingIndexSine(dir, f0, peak), expected, 1e-12 * expected) << f0;
    }
  }
  // The constant of the PSD form is (2 x 10^4)^0.15: peak^2 = 2 x mean square, m -> cm.
  EXPECT_NEAR(kSperlingPsdConstant, std::exp(0.15 * std::log(2.0e4)), 1e-12);
}

TEST(RideComfort, SperlingLinesCombineAsTenthPowerSum) {
  // Two lines: Wz = (Wz1^10 + Wz2^10)^(1/10), i.e. the amplitudes' cubes add.
  const std::vector<double> lines_f = {2.0, 9.0}, peaks = {0.4, 0.2};
  const double w1 = std::pow(100.0 * 0.4 * SperlingB(false, 2.0), 0.3);
  const double w2 = std::pow(100.0 * 0.2 * SperlingB(false, 9.0), 0.3);
  const double expected = std::pow(std::pow(w1, 10) + std::pow(w2, 10), 0.1);
  EXPECT_NEAR(SperlingIndexFromLines(SperlingDirection::kVertical, lines_f, peaks), expected,
              1e-12 * expected);
  // The PSD form adds mean squares instead, Wz = (Wz1^(20/3) + Wz2^(20/3))^(3/20): the two
  // forms agree for one line only, and for several the PSD form reads higher (a p-norm with the
  // smaller p). Same two lines as hats of power peak^2/2.
  std::vector<double> f, psd;
  for (int k = 150; k <= 950; ++k) {
    f.push_back(0.01 * k);
    psd.push_back(k == 200 ? 0.5 * 0.16 / 0.01 : (k == 900 ? 0.5 * 0.04 / 0.01 : 0.0));
  }
  const double expected_psd = std::pow(std::pow(w1, 20.0 / 3) + std::pow(w2, 20.0 / 3), 0.15);
  const double from_psd = SperlingIndexFromPsd(SperlingDirection::kVertical, f, psd);
  EXPECT_NEAR(from_psd, expected_psd, 1e-12 * expected_psd);
  EXPECT_GT(from_psd, expected);
  const std::vector<double> one = {1.0};
  EXPECT_THROW(SperlingIndexFromLines(SperlingDirection::kVertical, lines_f, one), InputError);
  EXPECT_THROW(SperlingIndexSine(SperlingDirection::kVertical, 2.0, -0.1), InputError);
}

TEST(RideComfort, SperlingRatingScale) {
  // Sperling's ride quality scale: 1 very good, 2 good, 3 satisfactory, 4 acceptable for running,
  // 4.5 not acceptable for running, 5 dangerous; each anchor read as an upper bound.
  EXPECT_EQ(SperlingRating(0.8), "very good");
  EXPECT_EQ(SperlingRating(1.0), "very good");
  EXPECT_EQ(SperlingRating(1.5), "good");
  EXPECT_EQ(SperlingRating(2.5), "satisfactory");
  EXPECT_EQ(SperlingRating(3.5), "acceptable for running");
  EXPECT_EQ(SperlingRating(4.5), "not acceptable for running");
  EXPECT_EQ(SperlingRating(5.0), "dangerous");
  EXPECT_THROW(SperlingRating(-1.0), InputError);
}

TEST(RideComfort, SperlingComfortScale) {
  // The ride comfort (vibration sensitivity) scale as tabulated in Table 4 of
  // doi:10.1007/s40864-015-0007-8 (Urban Rail Transit, 2015): 1 just noticeable, 2 clearly
  // noticeable, 2.5 more pronounced but not unpleasant, 3 strong, irregular, still tolerable,
  // 3.25 very irregular, 3.5 extremely irregular, unpleasant, 4 extremely unpleasant, prolonged
  // exposure harmful.
  EXPECT_EQ(SperlingComfortRating(1.0), "just noticeable");
  EXPECT_EQ(SperlingComfortRating(1.7), "clearly noticeable");
  EXPECT_EQ(SperlingComfortRating(2.4), "more pronounced but not unpleasant");
  EXPECT_EQ(SperlingComfortRating(2.9), "strong, irregular but still tolerable");
  EXPECT_EQ(SperlingComfortRating(3.2), "very irregular");
  EXPECT_EQ(SperlingComfortRating(3.5), "extremely irregular, unpleasant");
  EXPECT_EQ(SperlingComfortRating(4.0), "extremely unpleasant, harmful if prolonged");
  EXPECT_THROW(SperlingComfortRating(std::nan("")), InputError);
}

// ---------------------------------------------------------------------------------------------
TEST(RideComfort, MeanComfortIndexAndScale) {
  // N_MV = 6 sqrt(ax^2 + ay^2 + az^2): 0.1, 0.2, 0.2 m/s^2 give 6 x 0.3 = 1.8.
  EXPECT_NEAR(MeanComfortFromRms(0.1, 0.2, 0.2), 1.8, 1e-12);
  EXPECT_EQ(MeanComfortFromRms(0.0, 0.0, 0.0), 0.0);
  EXPECT_THROW(MeanComfortFromRms(-0.1, 0.0, 0.0), InputError);
  EXPECT_THROW(MeanComfortFromRms(0.0, std::nan(""), 0.0), InputError);
  // EN 12299 scale; a boundary value goes to the worse class.
  EXPECT_EQ(ComfortRating(0.5), "very comfortable");
  EXPECT_EQ(ComfortRating(1.0), "comfortable");
  EXPECT_EQ(ComfortRating(1.8), "comfortable");
  EXPECT_EQ(ComfortRating(2.0), "medium");
  EXPECT_EQ(ComfortRating(3.9), "medium");
  EXPECT_EQ(ComfortRating(4.0), "uncomfortable");
  EXPECT_EQ(ComfortRating(5.0), "very uncomfortable");
}

TEST(RideComfort, MeanComfortFromWeightedPsds) {
  // The chain: three flat PSDs weighted by Wd, Wd, Wb, then N_MV, against Simpson of the
  // independent magnitudes (as in WeightedRmsOfFlatPsdMatchesSimpsonOfWeighting): 1e-5.
  std::vector<double> f, gx, gy, gz;
  for (int i = 0; i <= 8000; ++i) {
    f.push_back(0.01 * i);  // 0-80 Hz
    gx.push_back(1e-4);
    gy.push_back(4e-4);
    gz.push_back(9e-4);
  }
  const auto w2 = [](RideWeighting w) {
    return [w](double x) {
      return x == 0.0 ? 0.0 : IndependentMagnitude(w, x) * IndependentMagnitude(w, x);
    };
  };
  const double id = Simpson(w2(RideWeighting::kWd), 0.0, 80.0, 4000);
  const double ib = Simpson(w2(RideWeighting::kWb), 0.0, 80.0, 4000);
  const double expected = 6.0 * std::sqrt(1e-4 * id + 4e-4 * id + 9e-4 * ib);
  const double n = MeanComfortFromRms(WeightedRms(RideWeighting::kWd, f, gx),
                                      WeightedRms(RideWeighting::kWd, f, gy),
                                      WeightedRms(RideWeighting::kWb, f, gz));
  EXPECT_NEAR(n / expected, 1.0, 1e-5);
}

}  // namespace acoustics_ride_comfort_test
}  // namespace nvh
