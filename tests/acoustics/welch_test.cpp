// Welch PSD: Parseval, the level and spread of white noise, and bad input.
//
// Statistics used (Gaussian white noise of variance s^2 sampled at fs):
//  - the one-sided density is s^2 / (fs / 2) at every bin but DC and Nyquist, which read half;
//  - a bin's estimate over K averages is chi^2 with 2 K_eff degrees of freedom over 2 K_eff,
//    K_eff = K / (1 + 2 sum_j (1 - j/K) rho_j^2), rho_j = sum_n w[n] w[n + j hop] / S2 the
//    correlation of segments j hops apart (Welch 1967 eq. 11). Hann at 50 %: rho_1 = 1/6 (Harris
//    1978 Table 1: 16.7 %), rho_j = 0 beyond, so var = (1 + (1 - 1/K) / 18) / K.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "acoustics/welch.h"
#include "core/error.h"
#include "signal_test_util.h"

namespace nvh {
namespace acoustics_welch_test {

// Normalised variance of a Welch bin, Var(P) / E[P]^2 = 1 / K_eff, from the window itself.
double WelchVarianceRatio(const SegmentSettings& s, std::size_t k, std::size_t hop) {
  const auto w = MakeWindow(s.window, s.segment_length);
  double s2 = 0.0;
  for (double v : w) s2 += v * v;
  double sum = 1.0;
  for (std::size_t j = 1; j < k && j * hop < w.size(); ++j) {
    double overlap = 0.0;
    for (std::size_t n = 0; n + j * hop < w.size(); ++n) overlap += w[n] * w[n + j * hop];
    const double rho = overlap / s2;
    sum += 2.0 * (1.0 - static_cast<double>(j) / static_cast<double>(k)) * rho * rho;
  }
  return sum / static_cast<double>(k);
}

// Wilson-Hilferty approximation of the chi^2 quantile with nu degrees of freedom at the
// standard-normal quantile z, divided by nu (the bounds of P / E[P]).
double ChiSquaredOverNu(double nu, double z) {
  const double c = 2.0 / (9.0 * nu);
  return std::pow(1.0 - c + z * std::sqrt(c), 3.0);
}

TEST(Welch, ParsevalRectangularWithoutOverlapIntegratesToTheMeanSquare) {
  const std::size_t n = 250, k = 40;
  const auto x = test::WhiteNoise(n * k, 1.3, 21);
  const SegmentSettings s{500.0, n, 0.0, WindowKind::kRectangular, "x"};
  const PsdEstimate p = WelchPsd(x, s);
  ASSERT_EQ(p.averages, k);
  double integral = 0.0, mean_square = 0.0;
  for (double v : p.psd) integral += v * p.resolution_hz;
  for (double v : x) mean_square += v * v / static_cast<double>(x.size());
  // Parseval, segment by segment: rounding only.
  EXPECT_NEAR(integral / mean_square, 1.0, 1e-12);
}

TEST(Welch, ParsevalHannIntegratesToTheWindowedMeanSquareAndTheVariance) {
  const double sigma = 0.8, fs = 1000.0;
  const std::size_t n = 512;
  const auto x = test::WhiteNoise(100000, sigma, 22);
  const SegmentSettings s{fs, n, 0.5, WindowKind::kHann, "x"};
  const PsdEstimate p = WelchPsd(x, s);
  double integral = 0.0;
  for (double v : p.psd) integral += v * p.resolution_hz;
  // Exactly (to rounding) the average over segments of sum w^2 x^2 / S2 ...
  const auto w = MakeWindow(s.window, n);
  double s2 = 0.0;
  for (double v : w) s2 += v * v;
  std::vector<double> weight(x.size(), 0.0);  // c_n: each sample's weight in that average
  for (std::size_t m = 0; m < p.averages; ++m) {
    for (std::size_t i = 0; i < n; ++i) {
      weight[m * p.hop + i] += w[i] * w[i] / (s2 * static_cast<double>(p.averages));
    }
  }
  double windowed = 0.0, weight_sq = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    windowed += weight[i] * x[i] * x[i];
    weight_sq += weight[i] * weight[i];
  }
  EXPECT_NEAR(integral / windowed, 1.0, 1e-12);
  // ... which estimates s^2 with standard deviation s^2 sqrt(2 sum c_n^2) (Gaussian x): 4 sigma.
  const double sd = sigma * sigma * std::sqrt(2.0 * weight_sq);
  std::printf("Hann PSD integral %.6f vs variance %.6f (sd of the estimate %.6f)\n", integral,
              sigma * sigma, sd);
  EXPECT_NEAR(integral, sigma * sigma, 4.0 * sd);
}

TEST(Welch, WhiteNoiseLevelIsVarianceOverHalfTheSampleRate) {
  const double sigma = 0.3, fs = 2000.0;
  const std::size_t n = 256, k = 1000;
  const SegmentSettings s{fs, n, 0.5, WindowKind::kHann, "noise"};
  const auto x = test::WhiteNoise(n + (k - 1) * n / 2, sigma, 23);
  const PsdEstimate p = WelchPsd(x, s);
  ASSERT_EQ(p.averages, k);
  ASSERT_EQ(p.hop, n / 2);
  const double level = sigma * sigma / (fs / 2.0);
  const double ratio = WelchVarianceRatio(s, k, p.hop);
  // Per bin: inside the chi^2 quantiles at z = +-5 (a false alarm ~6e-7 per bin).
  const double nu = 2.0 / ratio;
  const double lo = ChiSquaredOverNu(nu, -5.0), hi = ChiSquaredOverNu(nu, 5.0);
  double mean = 0.0;
  for (std::size_t b = 1; b < n / 2; ++b) {
    EXPECT_GT(p.psd[b] / level, lo) << b;
    EXPECT_LT(p.psd[b] / level, hi) << b;
    mean += p.psd[b] / level / static_cast<double>(n / 2 - 1);
  }
  // The mean over the 127 interior bins: Hann makes neighbouring bins' periodograms correlate by
  // (1/4 / (3/8))^2 = 4/9 and next neighbours' by 1/36, so the mean's variance is
  // ratio (1 + 2 (4/9 + 1/36)) / 127; 5 standard deviations.
  const double mean_sd = std::sqrt(ratio * (1.0 + 2.0 * (4.0 / 9.0 + 1.0 / 36.0)) / 127.0);
  std::printf("white noise: mean PSD / (s^2 / (fs/2)) = %.4f (sd %.4f), K = %zu, K_eff = %.1f\n",
              mean, mean_sd, p.averages, 1.0 / ratio);
  EXPECT_NEAR(mean, 1.0, 5.0 * mean_sd);
  // DC and Nyquist read half the level (one degree of freedom per segment: twice the variance).
  for (std::size_t b : {std::size_t{0}, n / 2}) {
    EXPECT_NEAR(p.psd[b] / (0.5 * level), 1.0, 5.0 * std::sqrt(2.0 * ratio)) << b;
  }
  EXPECT_DOUBLE_EQ(p.resolution_hz, fs / n);
  EXPECT_NEAR(p.noise_bandwidth_hz, 1.5 * fs / n, 1e-9);
}

// Var(P) / level^2 over R independent records of K averages, averaged over the interior bins.
double MeasuredVarianceRatio(const SegmentSettings& s, std::size_t length, std::size_t records,
                             std::size_t* averages) {
  const std::size_t bins = s.segment_length / 2 + 1;
  std::vector<double> sum(bins, 0.0), sum_sq(bins, 0.0);
  const double sigma = 1.0, level = 2.0 * sigma * sigma / s.sample_rate_hz;
  const auto all = test::WhiteNoise(length * records, sigma, 24);
  for (std::size_t r = 0; r < records; ++r) {
    const std::span<const double> x(all.data() + r * length, length);
    const PsdEstimate p = WelchPsd(x, s);
    *averages = p.averages;
    for (std::size_t b = 0; b < bins; ++b) {
      sum[b] += p.psd[b] / level;
      sum_sq[b] += (p.psd[b] / level) * (p.psd[b] / level);
    }
  }
  double ratio = 0.0;
  const double rr = static_cast<double>(records);
  for (std::size_t b = 1; b + 1 < bins; ++b) {
    const double mean = sum[b] / rr;
    ratio += (sum_sq[b] - rr * mean * mean) / (rr - 1.0) / static_cast<double>(bins - 2);
  }
  return ratio;
}

TEST(Welch, VarianceOverAveragesIsLevelSquaredOverTheEffectiveCount) {
  // 400 records of K = 15 segments. The measured ratio's own relative error: a per-bin sample
  // variance of 400 values of chi^2_nu / nu (nu ~ 30, excess kurtosis 12/nu) has relative sd
  // sqrt(2/399 + 0.4/400) = 0.078; over 127 bins correlating by about (4/9)^2 with neighbours,
  // 0.078 sqrt(1.4 / 127) = 0.8 %. Tolerance 3 %: below the 5 % that the overlap adds for Hann,
  // so the test tells the two formulas apart.
  const std::size_t n = 256, records = 400;
  struct Case {
    WindowKind window;
    double overlap;
    std::size_t length;
  };
  for (const Case& c : {Case{WindowKind::kRectangular, 0.0, 15 * n},
                        Case{WindowKind::kHann, 0.5, n + 14 * n / 2}}) {
    const SegmentSettings s{1000.0, n, c.overlap, c.window, "noise"};
    std::size_t k = 0;
    const double measured = MeasuredVarianceRatio(s, c.length, records, &k);
    ASSERT_EQ(k, 15u);
    const double expected = WelchVarianceRatio(s, k, n - static_cast<std::size_t>(c.overlap * n));
    std::printf("%s, %.0f %% overlap, K = %zu: Var/level^2 = %.5f, expected %.5f (1/K = %.5f)\n",
                std::string(WindowName(c.window)).c_str(), 100.0 * c.overlap, k, measured, expected,
                1.0 / static_cast<double>(k));
    EXPECT_NEAR(measured / expected, 1.0, 0.03);
  }
}

void ExpectInputError(const std::function<void()>& call, const std::string& fragment) {
  try {
    call();
    ADD_FAILURE() << "no InputError; expected one mentioning '" << fragment << "'";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "ch1");
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Welch, BadInputThrowsInputErrorSayingWhatWasExpected) {
  std::vector<double> x(1000, 0.5);
  const SegmentSettings good{1000.0, 256, 0.5, WindowKind::kHann, "ch1"};
  auto with = [&](auto change) {
    SegmentSettings s = good;
    change(s);
    return s;
  };
  ExpectInputError([&] { WelchPsd(x, with([](auto& s) { s.segment_length = 2000; })); },
                   "longer than the signal (1000 samples)");
  ExpectInputError([&] { WelchPsd(x, with([](auto& s) { s.overlap = 1.0; })); }, "[0, 1)");
  ExpectInputError([&] { WelchPsd(x, with([](auto& s) { s.overlap = -0.1; })); }, "[0, 1)");
  ExpectInputError([&] { WelchPsd(x, with([](auto& s) { s.overlap = 0.999; })); },
                   "leaves no sample");
  ExpectInputError([&] { WelchPsd(x, with([](auto& s) { s.sample_rate_hz = 0.0; })); },
                   "sample rate");
  ExpectInputError([&] { WelchPsd(x, with([](auto& s) { s.segment_length = 1; })); }, "at least 2");
  x[417] = std::nan("");
  ExpectInputError([&] { WelchPsd(x, good); }, "sample 417 is not a finite number");
  x[417] = 0.0;
  x[3] = INFINITY;
  ExpectInputError([&] { WelchCrossSpectra(std::vector<double>(1000, 0.0), x, good); },
                   "output signal sample 3");
  ExpectInputError([&] { WelchCrossSpectra(std::vector<double>(999, 0.0), x, good); },
                   "differ in length");
}

}  // namespace acoustics_welch_test
}  // namespace nvh
