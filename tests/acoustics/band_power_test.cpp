// Band powers from narrowband PSDs and line spectra. Expected values come from closed forms:
// the integral of a piecewise-constant PSD over an interval, and the power of a sine.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "acoustics/bands.h"
#include "acoustics/levels.h"

namespace nvh {
namespace acoustics_band_power_test {

// Sums of a few thousand products in double: 1e-12 relative covers the rounding.
constexpr double kRelTol = 1e-12;

TEST(BandPower, WhitePsdGivesPsdTimesBandwidth) {
  const double s0 = 2.5e-3;  // units^2/Hz
  std::vector<double> f, psd;
  for (int i = 0; i <= 30000; ++i) {  // 0..15 kHz in 0.5 Hz bins
    f.push_back(0.5 * i);
    psd.push_back(s0);
  }
  const auto bands = BandsInRange(3, 25.0, 10000.0);
  const auto powers = BandPowersFromPsd(f, psd, bands);
  for (size_t k = 0; k < bands.size(); ++k) {
    const double expected = s0 * (bands[k].upper_hz - bands[k].lower_hz);
    EXPECT_NEAR(powers[k] / expected, 1.0, kRelTol) << bands[k].nominal_hz;
  }
}

TEST(BandPower, SumOfBandsEqualsTotalPowerOverTheCoveredRange) {
  // Unequal bins with a PSD that varies from bin to bin, so nearly every band edge splits a bin.
  std::vector<double> f, psd;
  double freq = 3.0;
  for (int i = 0; i < 4000; ++i) {
    f.push_back(freq);
    psd.push_back(1.0 + 0.5 * std::sin(0.37 * i) + 0.01 * (i % 7));
    freq += 0.7 + 0.6 * ((i * 7919) % 13) / 13.0;  // spacing 0.7..1.3 Hz
  }
  // Bin edges built here from the definition: midpoints, end bins symmetric.
  std::vector<double> e(f.size() + 1);
  for (size_t i = 1; i < f.size(); ++i) e[i] = 0.5 * (f[i - 1] + f[i]);
  e[0] = f[0] - (e[1] - f[0]);
  e.back() = f.back() + (f.back() - e[f.size() - 1]);
  // Integral of the piecewise-constant PSD over [a, b].
  auto integral = [&](double a, double b) {
    double sum = 0.0;
    for (size_t i = 0; i < f.size(); ++i) {
      const double lo = std::max(a, e[i]), hi = std::min(b, e[i + 1]);
      if (hi > lo) sum += psd[i] * (hi - lo);
    }
    return sum;
  };

  // Bands well inside the data: the covered range is [lower edge of first, upper of last].
  const auto bands = BandsInRange(3, 10.0, 2500.0);
  const auto powers = BandPowersFromPsd(f, psd, bands);
  const double sum = std::accumulate(powers.begin(), powers.end(), 0.0);
  EXPECT_NEAR(sum / integral(bands.front().lower_hz, bands.back().upper_hz), 1.0, kRelTol);
  for (size_t k = 0; k < bands.size(); ++k) {
    EXPECT_NEAR(powers[k] / integral(bands[k].lower_hz, bands[k].upper_hz), 1.0, kRelTol);
  }

  // Bands wider than the data: every bin's power PSD x width is counted exactly once.
  const auto all = BandsInRange(1, 2.0, 8000.0);
  const auto all_powers = BandPowersFromPsd(f, psd, all);
  double total = 0.0;
  for (size_t i = 0; i < f.size(); ++i) total += psd[i] * (e[i + 1] - e[i]);
  EXPECT_NEAR(std::accumulate(all_powers.begin(), all_powers.end(), 0.0) / total, 1.0, kRelTol);
}

TEST(BandPower, BinStraddlingAnEdgeIsSplitByOverlap) {
  // Bins of 10 Hz centred on 1110, 1120, 1130: the middle bin [1115, 1125] holds the
  // 1/3-octave edge 1122.018 Hz between bands 0 and 1.
  const std::vector<double> f = {1110.0, 1120.0, 1130.0};
  const std::vector<double> psd = {0.0, 4.0, 0.0};
  const double edge = 1000.0 * std::pow(10.0, 1.0 / 20.0);
  const std::vector<Band> bands = {MakeBand(3, 0), MakeBand(3, 1)};
  const auto powers = BandPowersFromPsd(f, psd, bands);
  EXPECT_NEAR(powers[0], 4.0 * (edge - 1115.0), 1e-9);
  EXPECT_NEAR(powers[1], 4.0 * (1125.0 - edge), 1e-9);
}

TEST(BandPower, PureToneLineAndPsdGiveTheSameBandLevel) {
  // A 1 Pa peak sine at 1 kHz: mean square 0.5 Pa^2, 20 lg(0.7071/20e-6) = 90.969 dB re 20 uPa.
  const double expected_db = 20.0 * std::log10(std::sqrt(0.5) / 20e-6);
  const std::vector<Band> bands = {MakeBand(3, -1), MakeBand(3, 0), MakeBand(3, 1)};
  const std::vector<double> lines_f = {1000.0};
  const std::vector<double> lines_p = {PeakToPower(1.0)};
  const auto from_lines = BandPowersFromLines(lines_f, lines_p, bands);
  EXPECT_NEAR(PowerToDb(from_lines[1], kSplRef), expected_db, 1e-9);
  EXPECT_EQ(from_lines[0], 0.0);
  EXPECT_EQ(PowerToDb(from_lines[2], kSplRef), kLevelFloorDb);

  // The same tone in a 1 Hz-resolution PSD: one bin of 0.5 Pa^2 / 1 Hz.
  std::vector<double> f, psd;
  for (int i = 500; i <= 1500; ++i) {
    f.push_back(i);
    psd.push_back(i == 1000 ? 0.5 : 0.0);
  }
  const auto from_psd = BandPowersFromPsd(f, psd, bands);
  EXPECT_NEAR(PowerToDb(from_psd[1], kSplRef), expected_db, 1e-9);
  EXPECT_EQ(from_psd[0], 0.0);
  EXPECT_EQ(from_psd[2], 0.0);
}

TEST(BandPower, LineOnAnEdgeGoesToTheUpperBand) {
  const std::vector<Band> bands = {MakeBand(12, -1), MakeBand(12, 0)};
  const std::vector<double> f = {LowerEdgeHz(12, 0)};  // 1000 Hz
  const std::vector<double> p = {RmsToPower(2.0)};
  const auto powers = BandPowersFromLines(f, p, bands);
  EXPECT_EQ(powers[0], 0.0);
  EXPECT_EQ(powers[1], 4.0);
}

TEST(BandPower, FirstBinIsClippedAtZeroHertz) {
  // Centres 0, 1, 2 Hz: the first bin is [0, 0.5], not [-0.5, 0.5].
  const std::vector<double> f = {0.0, 1.0, 2.0};
  const auto edges = NarrowbandBinEdges(f);
  EXPECT_EQ(edges[0], 0.0);
  EXPECT_EQ(edges[1], 0.5);
  EXPECT_EQ(edges[3], 2.5);
}

TEST(BandPower, OverallLevelOverABandRange) {
  // Thirds 100, 125, 160 Hz at 60, 63, 60 dB: 10 lg(10^6 + 10^6.3 + 10^6) over 100..160 Hz;
  // 200 Hz is outside the range and must not count.
  const std::vector<Band> bands = {MakeBand(3, -10), MakeBand(3, -9), MakeBand(3, -8),
                                   MakeBand(3, -7)};
  const std::vector<double> levels = {60.0, 63.0, 60.0, 90.0};
  EXPECT_NEAR(OverallLevelInRangeDb(bands, levels, {100.0, 160.0}),
              10.0 * std::log10(2e6 + std::pow(10.0, 6.3)), 1e-9);
  EXPECT_EQ(OverallLevelInRangeDb(bands, levels, {1000.0, 2000.0}), kLevelFloorDb);
}

}  // namespace acoustics_band_power_test
}  // namespace nvh
