// H1, H2 and coherence of a known first-order filter y[n] = a y[n-1] + b x[n], driven by white
// noise, without and with white noise added to the output. Expected values are the filter's
// closed-form response and, with output noise of variance sn^2 (input variance sx^2):
//   SNR(f) = |H(f)|^2 sx^2 / sn^2 (both white, so the density ratio is the variance ratio),
//   gamma^2 = SNR / (1 + SNR),  H1 = H (unbiased),  H2 = H (1 + 1 / SNR).
// Random errors (Bendat & Piersol, Random Data, 4th ed., Table 9.6), with n_d = K_eff averages:
//   sd(|H1|) / |H| = sd(phase, rad) = sqrt(1 - gamma^2) / (|gamma| sqrt(2 n_d)),
//   sd(gamma^2) / gamma^2 = sqrt(2) (1 - gamma^2) / (|gamma| sqrt(n_d)),
// and gamma^2's estimate is biased up by about (1 - gamma^2)^2 / n_d.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "acoustics/transfer.h"
#include "signal_test_util.h"

namespace nvh {
namespace acoustics_transfer_test {

constexpr double kA = 0.6, kB = 0.4, kFs = 1000.0;
constexpr std::size_t kN = 1024;
// Hann at 50 %: K_eff = K / (1 + (1 - 1/K) / 18) (welch_test.cpp).
double EffectiveAverages(std::size_t k) {
  return static_cast<double>(k) / (1.0 + (1.0 - 1.0 / static_cast<double>(k)) / 18.0);
}

struct Record {
  std::vector<double> x, y;
};

// 400 segments of kN at 50 % overlap, after a 200-sample run-in that lets the filter forget its
// start from rest (its memory a^n falls below 1e-40 by then).
Record MakeRecord(double noise_sigma) {
  const std::size_t run_in = 200, length = kN + 399 * kN / 2;
  const auto drive = test::WhiteNoise(run_in + length, 1.0, 31);
  const auto filtered = test::FirstOrderFilter(drive, kA, kB);
  const auto noise = test::WhiteNoise(length, noise_sigma, 32);
  Record r;
  r.x.assign(drive.begin() + run_in, drive.end());
  r.y.assign(filtered.begin() + run_in, filtered.end());
  for (std::size_t i = 0; i < length; ++i) r.y[i] += noise[i];
  return r;
}

const SegmentSettings kSettings{kFs, kN, 0.5, WindowKind::kHann, "rig"};

TEST(Transfer, NoiselessH1AndH2EqualTheFilterAndCoherenceIsNearOne) {
  const Record r = MakeRecord(0.0);
  const TransferEstimate t = EstimateTransfer(r.x, r.y, kSettings);
  ASSERT_EQ(t.spectra.averages, 400u);
  double worst_h = 0.0, lowest_coherence = 1.0;
  for (std::size_t k = 1; k < kN / 2; ++k) {
    const auto h = test::FirstOrderResponse(kA, kB, t.frequency_hz[k], kFs);
    worst_h = std::max({worst_h, std::abs(t.h1[k] / h - 1.0), std::abs(t.h2[k] / h - 1.0)});
    lowest_coherence = std::min(lowest_coherence, t.coherence[k]);
    // H1 / H2 = gamma^2 identically (rounding only).
    EXPECT_NEAR(std::abs(t.h1[k] / t.h2[k] - t.coherence[k]), 0.0, 1e-12) << k;
  }
  std::printf("noiseless: worst |H_est/H - 1| = %.2e, lowest coherence = %.6f\n", worst_h,
              lowest_coherence);
  // Without noise the only error is leakage: the output in a segment carries input from before
  // it through the filter's memory (time constant -1/ln a = 2 samples), a fraction of order
  // 2/N = 0.2 % of a segment's energy, less where the window tapers. 0.3 % and 0.999 bound it.
  EXPECT_LT(worst_h, 0.003);
  EXPECT_GT(lowest_coherence, 0.999);
}

TEST(Transfer, OutputNoiseLowersCoherenceBySnrOverOnePlusSnrAndLeavesH1Unbiased) {
  const double noise_sigma = 0.3;
  const Record r = MakeRecord(noise_sigma);
  const TransferEstimate t = EstimateTransfer(r.x, r.y, kSettings);
  const double nd = EffectiveAverages(t.spectra.averages);
  double coherence_sum = 0.0, expected_sum = 0.0, worst_h1_sd = 0.0, worst_g_sd = 0.0;
  for (std::size_t k = 1; k < kN / 2; ++k) {
    const auto h = test::FirstOrderResponse(kA, kB, t.frequency_hz[k], kFs);
    const double snr = std::norm(h) / (noise_sigma * noise_sigma);
    const double g2 = snr / (1.0 + snr);
    const double g = std::sqrt(g2);
    const double bias = (1.0 - g2) * (1.0 - g2) / nd;
    const double h_sd = std::sqrt(1.0 - g2) / (g * std::sqrt(2.0 * nd));
    const double g2_sd = std::sqrt(2.0) * (1.0 - g2) * g2 / (g * std::sqrt(nd));
    // Per bin, 5 standard deviations; plus the leakage allowance of the noiseless test.
    const auto ratio = t.h1[k] / h;
    EXPECT_NEAR(std::abs(ratio), 1.0, 5.0 * h_sd + 0.003) << t.frequency_hz[k];
    EXPECT_NEAR(std::arg(ratio), 0.0, 5.0 * h_sd + 0.003) << t.frequency_hz[k];
    EXPECT_NEAR(t.coherence[k], g2 + bias, 5.0 * g2_sd + 0.003) << t.frequency_hz[k];
    EXPECT_LT(t.coherence[k], 1.0 - 0.5 * (1.0 - g2)) << t.frequency_hz[k];
    // H2 reads high by 1 / SNR: 5 sd of H (the H2 error is of the same order as H1's).
    EXPECT_NEAR(std::abs(t.h2[k] / h), 1.0 + 1.0 / snr, 5.0 * h_sd * (1.0 + 1.0 / snr) + 0.003)
        << t.frequency_hz[k];
    coherence_sum += t.coherence[k];
    expected_sum += g2 + bias;
    worst_h1_sd = std::max(worst_h1_sd, std::abs(std::abs(ratio) - 1.0) / h_sd);
    worst_g_sd = std::max(worst_g_sd, std::abs(t.coherence[k] - g2 - bias) / g2_sd);
  }
  const double bins = static_cast<double>(kN / 2 - 1);
  std::printf(
      "output noise: mean coherence %.4f, expected SNR/(1+SNR) mean %.4f (at DC %.3f, "
      "Nyquist %.3f); worst |H1| error %.2f sd, worst coherence error %.2f sd\n",
      coherence_sum / bins, expected_sum / bins, 1.0 / (1.0 + 0.09), 0.0625 / (0.0625 + 0.09),
      worst_h1_sd, worst_g_sd);
  // The mean over 511 bins: its error is about the per-bin sd (< 0.03 here) over sqrt(511 / 2).
  EXPECT_NEAR(coherence_sum / bins, expected_sum / bins, 0.005);
}

}  // namespace acoustics_transfer_test
}  // namespace nvh
