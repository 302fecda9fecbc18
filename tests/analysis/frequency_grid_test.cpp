// The resonance-refined frequency grid and the peak resolution check, on a hysteretically damped
// single-DOF oscillator whose response, peak and band integral are known in closed form:
//     H(f) = 1 / (1 - r^2 + i eta),  r = f / f_n,   max |H| = 1/eta at r = 1,
//     int |H|^2 df = (f_n / eta) Im[atanh(r / a) / a],  a = sqrt(1 - i eta)
// (partial fractions of 1 / ((1 - r^2)^2 + eta^2) over the conjugate poles r^2 = 1 -+ i eta).
#include "analysis/frequency_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "acoustics/bands.h"
#include "solve/frequency_response.h"

namespace nvh {
namespace analysis_frequency_grid_test {

// Steel's loss factor at a mode between two 1 Hz lines: the 532 Hz case.
constexpr double kFn = 532.5, kEta = 0.001;

double Sdof2(double f, double fn = kFn, double eta = kEta) {
  const double r = f / fn;
  return 1.0 / ((1 - r * r) * (1 - r * r) + eta * eta);
}
double SdofDb(double f) {
  return 10 * std::log10(Sdof2(f));
}

double ClosedFormIntegral(double lo, double hi) {
  const std::complex<double> a = std::sqrt(std::complex<double>(1.0, -kEta));
  const auto F = [&](double f) { return (std::atanh(f / kFn / a) / a).imag(); };
  return kFn * (F(hi) - F(lo)) / kEta;
}

double PeakDb(const std::vector<double>& f) {
  double m = -1e300;
  for (double x : f) m = std::max(m, SdofDb(x));
  return m;
}

std::vector<double> Uniform() {
  return FrequencyGrid(30, 600, 1);
}

TEST(FrequencyGrid, SpacingInEveryHalfPowerBandIsAtMostAQuarterBandwidth) {
  const std::vector<GridResonance> modes{{kFn, kEta}, {254.7, 0.002}, {255.2, 0.0016}, {200, 0.1}};
  const std::vector<double> base = Uniform();
  const std::vector<double> f = RefineAroundResonances(base, 1.0, modes);
  ASSERT_TRUE(std::is_sorted(f.begin(), f.end()));
  for (size_t i = 1; i < f.size(); ++i) EXPECT_GT(f[i] - f[i - 1], 1e-9) << f[i];
  for (double b : base) EXPECT_TRUE(std::binary_search(f.begin(), f.end(), b)) << b;
  EXPECT_GE(f.front(), 30.0);
  EXPECT_LE(f.back(), 600.0);
  for (const GridResonance& m : modes) {
    const double lo = m.frequency_hz * (1 - m.loss_factor / 2);
    const double hi = m.frequency_hz * (1 + m.loss_factor / 2);
    const double h = std::min(1.0, m.frequency_hz * m.loss_factor / 4);
    // Every gap that overlaps the band is at most h (rounding: 1e-9 Hz).
    for (size_t i = 1; i < f.size(); ++i) {
      if (f[i] > lo && f[i - 1] < hi) {
        EXPECT_LE(f[i] - f[i - 1], h + 1e-9) << m.frequency_hz;
      }
    }
    EXPECT_GE(LinesInHalfPowerBand(f, m), m.loss_factor < 0.004 ? 4 : 1) << m.frequency_hz;
  }
  // The broad mode (B/4 = 5 Hz > 1 Hz) adds no line: 180..220 Hz holds the base lines only.
  EXPECT_EQ(std::count_if(f.begin(), f.end(), [](double x) { return x >= 180 && x <= 220; }), 41);
}

// Closed form: the peak is 1/eta (60 dB). 1 Hz lines half a line from it read
// 10 lg(1 + (2 * 0.5 / 0.5325)^2) = 6.6 dB low; the refined lines sample it within B/8 of the
// top, at most 10 lg(1 + 1/16) = 0.26 dB low, whether or not the mode's estimate is exact.
TEST(FrequencyGrid, AdaptiveLinesCaptureTheSdofPeakThatOneHertzLinesMiss) {
  const double peak_db = 20 * std::log10(1 / kEta);
  EXPECT_LT(PeakDb(Uniform()), peak_db - 5.0);
  const std::vector<double> exact = RefineAroundResonances(Uniform(), 1.0, {{kFn, kEta}});
  EXPECT_NEAR(PeakDb(exact), peak_db, 0.5);
  // An estimate off by 0.3 B in frequency and 30 % low in loss factor still resolves it (the
  // modal strain energy loss factor of an FE mode is an estimate).
  const std::vector<double> off =
      RefineAroundResonances(Uniform(), 1.0, {{kFn + 0.3 * kFn * kEta, 0.7 * kEta}});
  EXPECT_NEAR(PeakDb(off), peak_db, 0.5);
  // On the skirts the lines follow the decay: adjacent lines within 20 lg 1.25 = 1.9 dB (+ the
  // curvature in the half-power band), where 1 Hz lines jump by more than 6 dB.
  double worst = 0;
  for (size_t i = 1; i < exact.size(); ++i)
    worst = std::max(worst, std::fabs(SdofDb(exact[i]) - SdofDb(exact[i - 1])));
  EXPECT_LT(worst, 2.5);
  const std::vector<double> u = Uniform();
  double worst_uniform = 0;
  for (size_t i = 1; i < u.size(); ++i)
    worst_uniform = std::max(worst_uniform, std::fabs(SdofDb(u[i]) - SdofDb(u[i - 1])));
  EXPECT_GT(worst_uniform, 6.0);
}

TEST(FrequencyGrid, UnderResolvedPeakFlaggedOnUniformLinesNotOnRefinedOnes) {
  const auto levels = [](const std::vector<double>& f) {
    std::vector<double> l;
    for (double x : f) l.push_back(SdofDb(x));
    return l;
  };
  const std::vector<double> u = Uniform();
  const std::vector<SampledPeak> coarse = UnderResolvedPeaks(levels(u));
  ASSERT_EQ(coarse.size(), 1u);
  EXPECT_NEAR(u[coarse[0].line], kFn, 0.5);
  EXPECT_LT(coarse[0].lines_within_half_power, 3);
  const std::vector<double> fine = RefineAroundResonances(u, 1.0, {{kFn, kEta}});
  EXPECT_TRUE(UnderResolvedPeaks(levels(fine)).empty());
  // A broad peak (eta = 0.1, B = 53 Hz) on 1 Hz lines is resolved: not flagged.
  std::vector<double> broad;
  for (double x : u) broad.push_back(10 * std::log10(Sdof2(x, kFn, 0.1)));
  EXPECT_TRUE(UnderResolvedPeaks(broad).empty());
  // A peak whose half-power run reaches the end of the curve is not judged; a cancelled (NaN)
  // neighbour is not a decision either.
  EXPECT_TRUE(UnderResolvedPeaks({0.0, 10.0, 0.0}).size() == 1u);
  EXPECT_TRUE(UnderResolvedPeaks({9.0, 10.0, 0.0}).empty());
  EXPECT_TRUE(UnderResolvedPeaks({0.0, 10.0, std::nan(""), 0.0}).empty());
}

// The band integral of |H|^2 over the 500 Hz one-third octave (447-562 Hz), which holds the
// resonance. acoustics' BandPowersFromPsd weights each line by its bin (NarrowbandBinEdges), so it
// integrates on the refined grid; tolerance 1 %: the bins hold |H|^2 constant, and on the refined
// grid the peak's bins are B/4 wide. A plain sum over the lines times the base df (a uniform-grid
// assumption) counts the refined lines near the peak many times over.
TEST(FrequencyGrid, BandIntegralOnTheRefinedGridEqualsTheClosedForm) {
  const Band band = MakeBand(3, BandIndexContaining(3, kFn));
  ASSERT_LT(band.lower_hz, kFn);
  ASSERT_GT(band.upper_hz, kFn);
  const double exact = ClosedFormIntegral(band.lower_hz, band.upper_hz);
  const std::vector<double> f = RefineAroundResonances(Uniform(), 1.0, {{kFn, kEta}});
  std::vector<double> h2;
  for (double x : f) h2.push_back(Sdof2(x));
  const std::vector<Band> bands{band};
  EXPECT_NEAR(BandPowersFromPsd(f, h2, bands)[0] / exact, 1.0, 0.01);
  // The weights themselves: bin widths, summing to the grid's extent.
  const std::vector<double> w = NarrowbandBinWidths(f);
  double sum = 0, total = 0;
  for (size_t i = 0; i < f.size(); ++i) {
    total += w[i];
    if (f[i] >= band.lower_hz && f[i] < band.upper_hz) sum += h2[i] * w[i];
  }
  EXPECT_NEAR(total, (600.5 - 29.5), 1e-9);
  EXPECT_NEAR(sum / exact, 1.0, 0.01);
  double plain = 0;
  for (size_t i = 0; i < f.size(); ++i)
    if (f[i] >= band.lower_hz && f[i] < band.upper_hz) plain += h2[i] * 1.0;
  EXPECT_GT(plain / exact, 2.0);
  // On the 1 Hz lines the peak falls between lines and the same integral reads low.
  std::vector<double> hu;
  const std::vector<double> u = Uniform();
  for (double x : u) hu.push_back(Sdof2(x));
  EXPECT_LT(BandPowersFromPsd(u, hu, bands)[0] / exact, 0.9);
}

}  // namespace analysis_frequency_grid_test
}  // namespace nvh
