// A, C and Z weightings against IEC 61672-1: its Table 3 (values rounded to 0.1 dB) and an
// independent evaluation of the Annex E filters, whose pole frequencies are derived here from
// the Annex's defining constants instead of being copied from the library.
#include "acoustics/weighting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "acoustics/levels.h"

namespace nvh {
namespace acoustics_weighting_test {

// IEC 61672-1 Annex E: f1 and f4 from fr = 1 kHz, fL = 10^1.5 Hz, fH = 10^3.9 Hz, D^2 = 1/2
// (E.1-E.4); f2 and f3 from fA = 10^2.45 Hz (E.5-E.6).
struct Poles {
  double f1, f2, f3, f4;
};
Poles AnnexEPoles() {
  const double fr = 1000.0, fl = std::pow(10.0, 1.5), fh = std::pow(10.0, 3.9);
  const double d = std::sqrt(0.5);
  const double b = (fr * fr + fl * fl * fh * fh / (fr * fr) - d * (fl * fl + fh * fh)) / (1.0 - d);
  const double c = fl * fl * fh * fh;
  const double fa = std::pow(10.0, 2.45);
  return {std::sqrt((-b - std::sqrt(b * b - 4.0 * c)) / 2.0), (3.0 - std::sqrt(5.0)) / 2.0 * fa,
          (3.0 + std::sqrt(5.0)) / 2.0 * fa, std::sqrt((-b + std::sqrt(b * b - 4.0 * c)) / 2.0)};
}

// |H(j 2 pi f)| of the analogue filters in s-domain form, in dB, before normalisation.
double AnalogueDb(bool a_weighting, double f) {
  const Poles p = AnnexEPoles();
  const double two_pi = 2.0 * std::numbers::pi;
  const std::complex<double> s(0.0, two_pi * f);
  const double w1 = two_pi * p.f1, w2 = two_pi * p.f2, w3 = two_pi * p.f3, w4 = two_pi * p.f4;
  std::complex<double> h = w4 * w4 * s * s / ((s + w1) * (s + w1) * (s + w4) * (s + w4));
  if (a_weighting) h *= s * s / ((s + w2) * (s + w3));
  return 20.0 * std::log10(std::abs(h));
}

double IndependentDb(Weighting w, double f) {
  if (w == Weighting::kZ) return 0.0;
  const bool a = w == Weighting::kA;
  return AnalogueDb(a, f) - AnalogueDb(a, 1000.0);
}

double ThirdMidband(int x) {
  return 1000.0 * std::pow(10.0, x / 10.0);
}

TEST(Weighting, NormalisedToZeroAtOneKilohertz) {
  // The issue asks for 0.01 dB; the normalisation makes it exact up to rounding.
  EXPECT_NEAR(WeightingDb(Weighting::kA, 1000.0), 0.0, 1e-12);
  EXPECT_NEAR(WeightingDb(Weighting::kC, 1000.0), 0.0, 1e-12);
  EXPECT_EQ(WeightingDb(Weighting::kZ, 1000.0), 0.0);
  // The independent evaluator reproduces the standard's normalisation constants (Annex E:
  // A1000 = -2.000 dB, C1000 = -0.062 dB, both rounded to 3 decimals).
  EXPECT_NEAR(AnalogueDb(true, 1000.0), -2.000, 5e-4);
  EXPECT_NEAR(AnalogueDb(false, 1000.0), -0.062, 5e-4);
}

TEST(Weighting, MatchesIndependentAnnexEEvaluationAtExactMidbands) {
  // The library's pole constants are the Annex's values rounded to 8 significant figures, which
  // moves the curves by under 1e-5 dB at 10 Hz-20 kHz: 1e-4 dB is well inside the 0.05.
  for (int x = -20; x <= 13; ++x) {
    const double f = ThirdMidband(x);
    for (Weighting w : {Weighting::kA, Weighting::kC, Weighting::kZ}) {
      EXPECT_NEAR(WeightingDb(w, f), IndependentDb(w, f), 1e-4) << WeightingName(w) << " " << f;
    }
  }
}

TEST(Weighting, MatchesIecTable3) {
  // IEC 61672-1 Table 3, nominal 10 Hz-20 kHz; the standard computes these at the exact base-10
  // midbands and rounds to 0.1 dB, so the exact curve lies within 0.05 dB of every entry (the
  // worst here are 0.049 dB, e.g. C at 12.5 Hz: -11.249 vs -11.2).
  const double a[] = {-70.4, -63.4, -56.7, -50.5, -44.7, -39.4, -34.6, -30.2, -26.2,
                      -22.5, -19.1, -16.1, -13.4, -10.9, -8.6,  -6.6,  -4.8,  -3.2,
                      -1.9,  -0.8,  0.0,   0.6,   1.0,   1.2,   1.3,   1.2,   1.0,
                      0.5,   -0.1,  -1.1,  -2.5,  -4.3,  -6.6,  -9.3};
  const double c[] = {-14.3, -11.2, -8.5, -6.2, -4.4, -3.0, -2.0, -1.3, -0.8, -0.5, -0.3, -0.2,
                      -0.1,  0.0,   0.0,  0.0,  0.0,  0.0,  0.0,  0.0,  0.0,  0.0,  -0.1, -0.2,
                      -0.3,  -0.5,  -0.8, -1.3, -2.0, -3.0, -4.4, -6.2, -8.5, -11.2};
  const double kHalfStep = 0.05;  // half the table's 0.1 dB rounding step
  for (int x = -20; x <= 13; ++x) {
    const double f = ThirdMidband(x);
    EXPECT_NEAR(WeightingDb(Weighting::kA, f), a[x + 20], kHalfStep) << "A at " << f;
    EXPECT_NEAR(WeightingDb(Weighting::kC, f), c[x + 20], kHalfStep) << "C at " << f;
  }
}

TEST(Weighting, ZeroHertzGivesZeroFactorAndTheFloor) {
  EXPECT_EQ(WeightingPowerFactor(Weighting::kA, 0.0), 0.0);
  EXPECT_EQ(WeightingDb(Weighting::kA, 0.0), kLevelFloorDb);
  EXPECT_EQ(WeightingDb(Weighting::kC, 0.0), kLevelFloorDb);
  EXPECT_EQ(WeightingDb(Weighting::kZ, 0.0), 0.0);
  EXPECT_TRUE(std::isfinite(WeightingDb(Weighting::kA, 1e9)));
}

TEST(Weighting, AppliedToNarrowbandAndBandPower) {
  // A 100 Hz component loses 19.14 dB under A (Annex E, independent evaluation above).
  const std::vector<double> f = {100.0, 1000.0};
  std::vector<double> p = {1.0, 1.0};
  ApplyWeighting(Weighting::kA, f, p);
  EXPECT_NEAR(10.0 * std::log10(p[0]), IndependentDb(Weighting::kA, 100.0), 1e-4);
  EXPECT_NEAR(p[1], 1.0, 1e-12);

  const std::vector<Band> bands = {MakeBand(3, -10), MakeBand(3, 10)};  // 100 Hz, 10 kHz
  std::vector<double> bp = {2.0, 2.0};
  ApplyWeighting(Weighting::kC, bands, bp);
  EXPECT_NEAR(10.0 * std::log10(bp[0] / 2.0), IndependentDb(Weighting::kC, 100.0), 1e-4);
  EXPECT_NEAR(10.0 * std::log10(bp[1] / 2.0), IndependentDb(Weighting::kC, 10000.0), 1e-4);
}

}  // namespace acoustics_weighting_test
}  // namespace nvh
