// STFT: a linear chirp's peak follows its instantaneous frequency; scalings and the strings the
// result carries for figures and results.json.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "acoustics/levels.h"
#include "acoustics/stft.h"
#include "core/error.h"
#include "signal_test_util.h"

namespace nvh {
namespace acoustics_stft_test {

TEST(Stft, ChirpPeakSitsOnTheInstantaneousFrequency) {
  // x = sin(2 pi (f0 t + beta t^2 / 2)): instantaneous frequency f0 + beta t.
  const double fs = 8000.0, f0 = 200.0, beta = 1000.0, duration = 3.0;
  std::vector<double> x(static_cast<std::size_t>(duration * fs));
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = static_cast<double>(i) / fs;
    x[i] = std::sin(2.0 * std::numbers::pi * (f0 * t + 0.5 * beta * t * t));
  }
  StftSettings s;
  s.segments = {fs, 256, 0.5, WindowKind::kHann, "chirp"};
  const StftResult r = Stft(x, s);
  const double df = fs / 256.0;
  ASSERT_EQ(r.times_s.size(), (x.size() - 256) / 128 + 1);
  ASSERT_EQ(r.values.size(), r.times_s.size());
  double worst = 0.0;
  for (std::size_t m = 0; m < r.times_s.size(); ++m) {
    EXPECT_DOUBLE_EQ(r.times_s[m], (static_cast<double>(m) * 128.0 + 128.0) / fs);
    const auto& row = r.values[m];
    const std::size_t peak =
        static_cast<std::size_t>(std::max_element(row.begin(), row.end()) - row.begin());
    const double error = std::abs(r.frequency_hz[peak] - (f0 + beta * r.times_s[m]));
    worst = std::max(worst, error);
    // The linear chirp's windowed spectrum is symmetric about the centre's frequency, so the
    // peak is the nearest bin (half a bin off at most); 0.6 bin leaves room for a near-tie tilted
    // by the negative-frequency image.
    EXPECT_LE(error, 0.6 * df) << r.times_s[m];
  }
  std::printf("chirp: worst peak offset from the instantaneous frequency %.2f Hz (bin %.2f Hz)\n",
              worst, df);
}

TEST(Stft, ScalingsAndTheTextForFiguresAndResults) {
  const double fs = 1024.0, amplitude = 0.02;  // Pa
  std::vector<double> x(4096);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = amplitude * std::sin(2.0 * std::numbers::pi * 128.0 * static_cast<double>(i) / fs);
  }
  StftSettings s;
  s.segments = {fs, 1024, 0.75, WindowKind::kFlatTop, "mic"};
  s.scaling = StftScaling::kAmplitude;
  const StftResult a = Stft(x, s);
  EXPECT_EQ(a.window, "flattop");
  EXPECT_EQ(a.scaling, "amplitude");
  EXPECT_EQ(a.hop, 256u);
  EXPECT_EQ(a.caption,
            "Flat-top (HFT95) window, 1024 samples (1 s, df = 1 Hz), 75 % overlap; amplitude "
            "spectrum (peak)");
  // A tone on bin 128 reads its amplitude, 20 lg(0.02 / 20e-6) = 60 dB re 20 uPa, every frame.
  const auto levels = StftLevelsDb(a, kSplRef);
  for (const auto& row : levels) EXPECT_NEAR(row[128], 60.0, 1e-9);

  // PSD scaling: the same tone's density integrates (over the frame) to its mean square a^2/2.
  s.scaling = StftScaling::kPsd;
  s.segments.window = WindowKind::kHann;
  const StftResult p = Stft(x, s);
  EXPECT_EQ(p.scaling, "psd");
  EXPECT_EQ(p.caption, "Hann window, 1024 samples (1 s, df = 1 Hz), 75 % overlap; PSD (unit^2/Hz)");
  for (const auto& row : p.values) {
    double power = 0.0;
    for (double v : row) power += v * (fs / 1024.0);
    // Parseval for a whole number of periods in the frame: rounding only.
    EXPECT_NEAR(power / (0.5 * amplitude * amplitude), 1.0, 1e-10);
  }
}

TEST(Stft, BadInputThrowsInputError) {
  StftSettings s;
  s.segments = {1000.0, 512, 0.5, WindowKind::kHann, "mic"};
  EXPECT_THROW(Stft(std::vector<double>(100, 0.0), s), InputError);
  s.segments.overlap = 1.0;
  EXPECT_THROW(Stft(std::vector<double>(1000, 0.0), s), InputError);
  s.segments.overlap = 0.5;
  std::vector<double> x(1000, 0.0);
  x[999] = -INFINITY;
  EXPECT_THROW(Stft(x, s), InputError);
}

}  // namespace acoustics_stft_test
}  // namespace nvh
