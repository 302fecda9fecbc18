// Welch PSDs into fractional-octave bands: a white PSD gives level x bandwidth per band.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "acoustics/psd_bands.h"
#include "core/error.h"
#include "signal_test_util.h"

namespace nvh {
namespace acoustics_psd_bands_test {

TEST(PsdBands, ExactlyWhitePsdGivesLevelTimesBandwidth) {
  // A PSD estimate built by hand, constant: the band integral is a closed form.
  PsdEstimate p;
  p.settings = {48000.0, 4800, 0.5, WindowKind::kHann, "white"};
  p.resolution_hz = 10.0;
  for (int k = 0; k <= 2400; ++k) {
    p.frequency_hz.push_back(10.0 * k);
    p.psd.push_back(3e-4);
  }
  const auto b = BandPowersFromWelch(p, 3, FrequencyRange{100.0, 16000.0});
  ASSERT_EQ(b.bands.size(), 23u);  // 100 .. 16000 Hz nominal, one-third octaves
  for (std::size_t i = 0; i < b.bands.size(); ++i) {
    const double expected = 3e-4 * (b.bands[i].upper_hz - b.bands[i].lower_hz);
    EXPECT_NEAR(b.power[i] / expected, 1.0, 1e-12) << b.bands[i].nominal_hz;
  }
  EXPECT_EQ(b.lines.front(), 3);  // the 100 Hz third, 89.1 to 112.2 Hz: bins 90, 100, 110 Hz
  // Without a range: every band wholly inside [df/2, fs/2 - df/2] = [5, 23995] Hz.
  const auto all = BandPowersFromWelch(p, 3);
  EXPECT_GE(all.bands.front().lower_hz, 5.0);
  EXPECT_LE(all.bands.back().upper_hz, 23995.0);
  EXPECT_EQ(all.bands.back().nominal_hz, 20000.0);
}

TEST(PsdBands, WelchOfWhiteNoiseGivesLevelTimesBandwidthWithinItsSpread) {
  const double sigma = 0.5, fs = 8192.0;
  const std::size_t n = 1024;
  const auto x = test::WhiteNoise(n * 200, sigma, 41);
  const PsdEstimate p = WelchPsd(x, {fs, n, 0.5, WindowKind::kHann, "noise"});
  const double level = sigma * sigma / (fs / 2.0);
  const auto b = BandPowersFromWelch(p, 3, FrequencyRange{100.0, 3150.0});
  const double ratio = 1.0 / p.averages * (1.0 + (1.0 - 1.0 / p.averages) / 18.0);  // Welch
  for (std::size_t i = 0; i < b.bands.size(); ++i) {
    const double expected = level * (b.bands[i].upper_hz - b.bands[i].lower_hz);
    // A band of M lines averages M correlated bins: variance ratio (1 + 2 (4/9 + 1/36)) / M
    // (welch_test.cpp); 5 standard deviations.
    const double sd = std::sqrt(ratio * (1.0 + 2.0 * (4.0 / 9.0 + 1.0 / 36.0)) / b.lines[i]);
    EXPECT_NEAR(b.power[i] / expected, 1.0, 5.0 * sd) << b.bands[i].nominal_hz;
  }
}

TEST(PsdBands, BandsOutsideThePsdAreRejected) {
  const auto x = test::WhiteNoise(4096, 1.0, 42);
  const PsdEstimate p = WelchPsd(x, {1000.0, 512, 0.5, WindowKind::kHann, "acc"});
  try {
    BandPowersFromWelch(p, 3, FrequencyRange{100.0, 500.0});
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "acc");
    EXPECT_NE(std::string(e.what()).find("band 500 Hz"), std::string::npos) << e.what();
  }
}

}  // namespace acoustics_psd_bands_test
}  // namespace nvh
