// The FFT wrapper against a direct DFT sum and against Parseval's theorem.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <thread>
#include <vector>

#include "acoustics/fft.h"
#include "signal_test_util.h"

namespace nvh {
namespace acoustics_fft_test {

// Direct O(N^2) sum of the definition in long double: a second method.
std::vector<std::complex<long double>> DirectDft(const std::vector<double>& x) {
  const std::size_t n = x.size();
  std::vector<std::complex<long double>> out(n / 2 + 1);
  for (std::size_t k = 0; k < out.size(); ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      const long double phase = -2.0L * std::numbers::pi_v<long double> *
                                static_cast<long double>((k * i) % n) / static_cast<long double>(n);
      out[k] += static_cast<long double>(x[i]) * std::polar(1.0L, phase);
    }
  }
  return out;
}

TEST(Fft, MatchesTheDirectSumForEvenOddAndPowerOfTwoLengths) {
  for (std::size_t n : {1u, 2u, 7u, 60u, 64u, 243u}) {
    const auto x = test::WhiteNoise(n, 1.0, 11 + n);
    const auto fast = RealDft(x);
    const auto slow = DirectDft(x);
    ASSERT_EQ(fast.size(), n / 2 + 1);
    double scale = 0.0;
    for (double v : x) scale += std::abs(v);
    for (std::size_t k = 0; k < fast.size(); ++k) {
      // FFT rounding grows like eps log N times sum |x|: 1e-13 of the sum is far above it.
      EXPECT_NEAR(fast[k].real(), static_cast<double>(slow[k].real()), 1e-13 * scale)
          << n << " " << k;
      EXPECT_NEAR(fast[k].imag(), static_cast<double>(slow[k].imag()), 1e-13 * scale)
          << n << " " << k;
    }
  }
}

TEST(Fft, ParsevalSumOfSquaresEqualsSpectrumEnergyOverN) {
  for (std::size_t n : {1000u, 1024u, 999u}) {
    const auto x = test::WhiteNoise(n, 2.0, 5);
    const auto spectrum = RealDft(x);
    double time_energy = 0.0;
    for (double v : x) time_energy += v * v;
    // The full spectrum's upper half mirrors bins 1 .. ceil(N/2) - 1: count them twice.
    double freq_energy = 0.0;
    for (std::size_t k = 0; k < spectrum.size(); ++k) {
      const bool self_mirrored = k == 0 || (n % 2 == 0 && k == n / 2);
      freq_energy += (self_mirrored ? 1.0 : 2.0) * std::norm(spectrum[k]);
    }
    freq_energy /= static_cast<double>(n);
    // Sums of ~1000 positive terms and an FFT: relative rounding far below 1e-12.
    EXPECT_NEAR(freq_energy / time_energy, 1.0, 1e-12) << n;
  }
}

TEST(Fft, ReusedPlanGivesIdenticalBytes) {
  // FFTW_ESTIMATE plans on aligned private buffers: the same input gives the same bits every time.
  const auto x = test::WhiteNoise(4096, 1.0, 3);
  RealFft fft(x.size());
  std::vector<std::complex<double>> a(fft.bins()), b(fft.bins());
  fft.Forward(x, a);
  RealFft other(x.size());
  other.Forward(x, b);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k], b[k]) << k;
  }
  EXPECT_EQ(RealDft(x), a);
}

TEST(Fft, PlansMadeOnSeveralThreadsAtOnceGiveTheSerialResults) {
  // FFTW's planner is not thread-safe; RealFft serialises planning behind a mutex. Without it
  // this test corrupts the planner's state (crashes or wrong bins) now and then.
  const std::vector<std::size_t> lengths = {64, 100, 256, 1000, 1024, 4096};
  std::vector<std::vector<std::complex<double>>> serial;
  for (std::size_t n : lengths) serial.push_back(RealDft(test::WhiteNoise(n, 1.0, n)));
  std::vector<int> mismatches(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int round = 0; round < 25; ++round) {
        for (std::size_t i = 0; i < lengths.size(); ++i) {
          if (RealDft(test::WhiteNoise(lengths[i], 1.0, lengths[i])) != serial[i]) ++mismatches[t];
        }
      }
    });
  }
  for (auto& thread : threads) thread.join();
  for (int m : mismatches) EXPECT_EQ(m, 0);
}

}  // namespace acoustics_fft_test
}  // namespace nvh
