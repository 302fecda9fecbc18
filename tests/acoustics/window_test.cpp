// Windows and their corrections against closed forms and published values, and the amplitude
// a windowed spectrum reads for a sine between bins.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "acoustics/levels.h"
#include "acoustics/stft.h"
#include "acoustics/window.h"

namespace nvh {
namespace acoustics_window_test {

struct Published {
  WindowKind kind;
  std::vector<double> a;  // cosine-sum coefficients as published, before scaling to peak 1
  double enbw_bins;       // published normalised equivalent noise bandwidth
};

// Harris 1978 Table 1 (rectangle 1.00, Hann 1.50); Heinzel et al. 2002 D.1 (HFT95 3.8112).
const Published kPublished[] = {
    {WindowKind::kRectangular, {1.0}, 1.0},
    {WindowKind::kHann, {0.5, 0.5}, 1.5},
    {WindowKind::kFlatTop, {1.0, 1.9383379, 1.3045202, 0.4028270, 0.0350665}, 3.8112},
};

TEST(Window, CorrectionsMatchTheCosineSumClosedForms) {
  // For a periodic cosine sum of length N > 2 (number of terms), sum_n cos(2 pi k n / N) = 0
  // for 0 < k < N and the cross terms of w^2 vanish too, so with peak p = sum a_k:
  //   S1 = N a0 / p,  S2 = N (a0^2 + sum_{k>=1} a_k^2 / 2) / p^2.
  for (const Published& w : kPublished) {
    for (std::size_t n : {64u, 1000u, 4096u}) {
      double peak = 0.0, sq = w.a[0] * w.a[0];
      for (double ak : w.a) peak += ak;
      for (std::size_t k = 1; k < w.a.size(); ++k) sq += 0.5 * w.a[k] * w.a[k];
      const auto samples = MakeWindow(w.kind, n);
      const WindowCorrections c = ComputeCorrections(samples);
      // Sums of N cosines: rounding of order N eps, well under 1e-12 relative.
      EXPECT_NEAR(c.coherent_gain / (w.a[0] / peak), 1.0, 1e-12) << WindowName(w.kind);
      EXPECT_NEAR(c.sum_of_squares / (n * sq / (peak * peak)), 1.0, 1e-12) << WindowName(w.kind);
      EXPECT_NEAR(c.amplitude_correction * c.coherent_gain, 1.0, 1e-15);
      EXPECT_NEAR(c.energy_correction, std::sqrt(n / c.sum_of_squares), 1e-12);
      // The published ENBW is rounded to the digits given (HFT95: 4 decimals).
      EXPECT_NEAR(c.noise_bandwidth_bins, w.enbw_bins, 5e-5) << WindowName(w.kind);
      // Peak 1 at n = N/2.
      EXPECT_NEAR(samples[n / 2], 1.0, 1e-15);
      EXPECT_NEAR(*std::max_element(samples.begin(), samples.end()), 1.0, 1e-15);
    }
  }
}

// Amplitude read from a one-segment amplitude spectrum (segments.h scaling) of a sine of
// amplitude 1.7 at `offset` bins past bin 500, with an arbitrary phase.
double ReadAmplitude(WindowKind window, double offset) {
  const std::size_t n = 4096;
  const double fs = 4096.0;  // 1 Hz bins
  const double f = 500.0 + offset, amplitude = 1.7;
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = amplitude * std::cos(2.0 * std::numbers::pi * f * static_cast<double>(i) / fs + 0.7);
  }
  StftSettings s;
  s.segments = {fs, n, 0.0, window, "sine"};
  s.scaling = StftScaling::kAmplitude;
  const StftResult r = Stft(x, s);
  EXPECT_EQ(r.values.size(), 1u);
  const auto& row = r.values.front();
  return *std::max_element(row.begin(), row.end()) / amplitude;
}

TEST(Window, FlatTopReadsASineBetweenBinsWithinATenthOfADecibel) {
  double worst_db = 0.0;
  for (double offset : {0.0, 0.1, 0.25, 0.4, 0.5, 0.75}) {
    const double error_db = 20.0 * std::log10(ReadAmplitude(WindowKind::kFlatTop, offset));
    worst_db = std::max(worst_db, std::abs(error_db));
    // The 0.1 dB; HFT95's published flatness is 0.0044 dB, and its -95 dB sidelobes
    // keep the negative-frequency image out of bin 500.
    EXPECT_LT(std::abs(error_db), 0.1) << offset;
  }
  std::printf("flat-top worst amplitude error between bins: %.4f dB\n", worst_db);
  EXPECT_LT(worst_db, 0.0044 + 0.001);  // the published figure, with rounding margin
}

TEST(Window, HannAndRectangularScallopByTheirClosedFormLossHalfwayBetweenBins) {
  // Half a bin off, the large-N window transforms give |W(1/2)| / |W(0)| = sinc(1/2) = 2/pi for
  // the rectangle and sinc(1/2) / (1 - 1/4) = 8 / (3 pi) for Hann: 3.9224 and 1.4236 dB (Harris
  // 1978 Table 1 rounds them to 3.92 and 1.42).
  const double rect_expected = -20.0 * std::log10(2.0 / std::numbers::pi);
  const double hann_expected = -20.0 * std::log10(8.0 / (3.0 * std::numbers::pi));
  const double hann_db = -20.0 * std::log10(ReadAmplitude(WindowKind::kHann, 0.5));
  const double rect_db = -20.0 * std::log10(ReadAmplitude(WindowKind::kRectangular, 0.5));
  std::printf(
      "scalloping loss at half a bin: Hann %.4f dB (closed form %.4f), rectangular %.4f "
      "dB (%.4f)\n",
      hann_db, hann_expected, rect_db, rect_expected);
  // 0.01 dB: the negative-frequency image 1001 bins away leaks ~1/(pi 1001) of the amplitude
  // through the rectangle's sidelobes (0.005 dB at most); Hann's fall off much faster.
  EXPECT_NEAR(hann_db, hann_expected, 0.01);
  EXPECT_NEAR(rect_db, rect_expected, 0.01);
  // On a bin every window reads the amplitude exactly (to rounding).
  for (WindowKind w : {WindowKind::kRectangular, WindowKind::kHann, WindowKind::kFlatTop}) {
    EXPECT_NEAR(ReadAmplitude(w, 0.0), 1.0, 1e-12) << WindowName(w);
  }
}

}  // namespace acoustics_window_test
}  // namespace nvh
