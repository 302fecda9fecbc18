// Random-phase multisine synthesis: its mean square and Welch PSD against the target, the seed,
// the exact derivatives against differences and against the lines summed directly, a single
// line, passage harmonics, and bad input.
#include "acoustics/synthesis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "acoustics/welch.h"
#include "acoustics/window.h"
#include "core/constants.h"
#include "core/error.h"

namespace nvh {
namespace acoustics_synthesis_test {

constexpr double kEps = 2.220446049250313e-16;

// A trapezoid 2-5-40-80 Hz of 1e-4 unit^2/Hz: its corners lie on the grid k df of any T that is
// a multiple of 1 s (df = 1/T), and it is zero at both ends.
PsdSynthesisSettings Trapezoid(double fs, double duration, std::uint64_t seed) {
  return {{2.0, 5.0, 40.0, 80.0}, {0.0, 1e-4, 1e-4, 0.0}, fs, duration, seed, true, "track"};
}

// The target, interpolated by the test itself (linear, zero outside).
double TargetAt(const PsdSynthesisSettings& s, double f) {
  const auto& x = s.frequency_hz;
  if (f < x.front() || f > x.back()) return 0.0;
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (f <= x[i])
      return s.psd[i - 1] + (f - x[i - 1]) / (x[i] - x[i - 1]) * (s.psd[i] - s.psd[i - 1]);
  }
  return 0.0;
}

// sum_k A_k w_k^p: the scale of the p-th derivative, used for rounding tolerances.
double Scale(const SynthesizedRecord& r, int p) {
  double sum = 0.0;
  for (const auto& l : r.lines) sum += l.amplitude * std::pow(2.0 * kPi * l.frequency_hz, p);
  return sum;
}

double MeanSquare(const std::vector<double>& x) {
  double sum = 0.0;
  for (double v : x) sum += v * v;
  return sum / static_cast<double>(x.size());
}

TEST(Synthesis, RmsIsTheRootOfTheIntegralOfThePsd) {
  const auto s = Trapezoid(1024.0, 4.0, 7);
  const SynthesizedRecord r = SynthesizePsd(s);
  ASSERT_EQ(r.value.size(), 4096u);
  EXPECT_EQ(r.resolution_hz, 0.25);
  // Integral of the trapezoid: 1e-4 (3/2 + 35 + 40/2). The lines are orthogonal over the period,
  // so the mean square is sum A_k^2 / 2 = sum G(f_k) df, the trapezoidal rule on the grid, which
  // is exact for a piecewise-linear G with corners on the grid and zero ends. Rounding only:
  // sums of 4096 terms, 1e-12 relative.
  const double integral = 1e-4 * (1.5 + 35.0 + 20.0);
  EXPECT_NEAR(std::sqrt(MeanSquare(r.value)) / std::sqrt(integral), 1.0, 1e-12);
  // The derivatives likewise: mean squares sum G w^2 df and sum G w^4 df (the lines' own sums).
  double rate_ms = 0.0, acceleration_ms = 0.0;
  for (const auto& l : r.lines) {
    const double w = 2.0 * kPi * l.frequency_hz;
    rate_ms += 0.5 * std::pow(l.amplitude * w, 2);
    acceleration_ms += 0.5 * std::pow(l.amplitude * w * w, 2);
  }
  EXPECT_NEAR(MeanSquare(r.rate) / rate_ms, 1.0, 1e-12);
  EXPECT_NEAR(MeanSquare(r.acceleration) / acceleration_ms, 1.0, 1e-12);
}

TEST(Synthesis, PeriodogramOverOnePeriodIsTheTargetOnTheGrid) {
  // One rectangular segment of the whole period: |X[k]| = N A_k / 2, so the one-sided density
  // 2 |X[k]|^2 / (fs N) = A_k^2 / (2 df) = G(f_k) at every bin, with no statistical spread (only
  // the phases are random). Rounding of the FFT, 1e-10 of the peak level absolute.
  const auto s = Trapezoid(1024.0, 4.0, 8);
  const SynthesizedRecord r = SynthesizePsd(s);
  const SegmentSettings one{1024.0, r.value.size(), 0.0, WindowKind::kRectangular, "track"};
  const PsdEstimate p = WelchPsd(r.value, one);
  ASSERT_EQ(p.averages, 1u);
  for (std::size_t k = 0; k < p.psd.size(); ++k) {
    EXPECT_NEAR(p.psd[k], TargetAt(s, p.frequency_hz[k]), 1e-10 * 1e-4) << p.frequency_hz[k];
  }
}

// Var(band mean of P) / E^2 for Gaussian input with a locally flat spectrum: the covariance of two
// Welch periodogram values d samples and l bins apart is |c(d, l)|^2 E^2, with
// c(d, l) = sum_n w[n] w[n + d] exp(2 pi i l n / N) / S2 (Welch 1967; at l = 0 it is the rho_j of
// welch_test.cpp). Averaging K segments and M adjacent bins sums these over all pairs.
double BandMeanVarianceRatio(const SegmentSettings& s, std::size_t k, std::size_t hop,
                             std::size_t m) {
  const auto w = MakeWindow(s.window, s.segment_length);
  const std::size_t n = w.size();
  double s2 = 0.0;
  for (double v : w) s2 += v * v;
  double var = 0.0;
  for (std::size_t dm = 0; dm < k && dm * hop < n; ++dm) {
    const double seg_weight =
        (dm == 0 ? 1.0 : 2.0) * static_cast<double>(k - dm) / static_cast<double>(k * k);
    for (long dl = -static_cast<long>(m) + 1; dl < static_cast<long>(m); ++dl) {
      std::complex<double> c = 0.0;
      for (std::size_t i = 0; i + dm * hop < n; ++i) {
        c += w[i] * w[i + dm * hop] *
             std::polar(1.0, 2.0 * kPi * static_cast<double>(dl) * static_cast<double>(i) /
                                 static_cast<double>(n));
      }
      const double bin_weight = static_cast<double>(m - static_cast<std::size_t>(std::abs(dl))) /
                                static_cast<double>(m * m);
      var += seg_weight * bin_weight * std::norm(c / s2);
    }
  }
  return var;
}

// Wilson-Hilferty chi^2 quantile over nu at the standard-normal quantile z.
double ChiSquaredOverNu(double nu, double z) {
  const double c = 2.0 / (9.0 * nu);
  return std::pow(1.0 - c + z * std::sqrt(c), 3.0);
}

TEST(Synthesis, WelchPsdOfALongRecordMatchesTheTargetWithinTheChiSquaredSpread) {
  // A sloping target (1e-3 at 4 Hz down to 1e-5 at 100 Hz), 128 s at 512 Hz (df = 1/128 Hz);
  // Welch with 2 s Hann segments at 50 % (0.5 Hz bins, K = 127), averaged over bands of M = 8
  // bins from 8 to 96 Hz (22 bands, all at least 4 Hz from a corner of the target, where the
  // window's smoothing of a linear G is unbiased).
  const PsdSynthesisSettings s{
      {1.0, 4.0, 100.0, 150.0}, {0.0, 1e-3, 1e-5, 0.0}, 512.0, 128.0, 2024, false, "roughness"};
  const SynthesizedRecord r = SynthesizePsd(s);
  const SegmentSettings seg{512.0, 1024, 0.5, WindowKind::kHann, "roughness"};
  const PsdEstimate p = WelchPsd(r.value, seg);
  ASSERT_EQ(p.averages, 127u);
  const std::size_t m = 8;
  // Each band mean over its expectation is about chi^2 with nu = 2 / var degrees of freedom over
  // nu (var from the window's time and frequency overlaps; about 1/(127 * 8) times 2 here). The
  // bound is its 99.9 % two-sided interval (z = 3.29) per band: a random seed fails some band with
  // probability about 22 x 0.1 % = 2 %. The multisine's periodograms are those of a Gaussian
  // record in the limit of many lines per bin (64 here).
  const double var = BandMeanVarianceRatio(seg, p.averages, p.hop, m);
  const double nu = 2.0 / var;
  const double lo = ChiSquaredOverNu(nu, -3.29), hi = ChiSquaredOverNu(nu, 3.29);
  int bands = 0;
  for (std::size_t b0 = 16; b0 + m <= 192; b0 += m, ++bands) {
    double estimate = 0.0, target = 0.0;
    for (std::size_t k = b0; k < b0 + m; ++k) {
      estimate += p.psd[k];
      target += TargetAt(s, p.frequency_hz[k]);
    }
    const double ratio = estimate / target;
    EXPECT_GT(ratio, lo) << "band from " << p.frequency_hz[b0] << " Hz";
    EXPECT_LT(ratio, hi) << "band from " << p.frequency_hz[b0] << " Hz";
  }
  EXPECT_EQ(bands, 22);
}

TEST(Synthesis, SameSeedGivesTheSameBitsAndAnotherSeedOthers) {
  const SynthesizedRecord a = SynthesizePsd(Trapezoid(1024.0, 4.0, 11));
  const SynthesizedRecord b = SynthesizePsd(Trapezoid(1024.0, 4.0, 11));
  const SynthesizedRecord c = SynthesizePsd(Trapezoid(1024.0, 4.0, 12));
  EXPECT_TRUE(a.value == b.value);
  EXPECT_TRUE(a.rate == b.rate);
  EXPECT_TRUE(a.acceleration == b.acceleration);
  EXPECT_FALSE(a.value == c.value);
  // A phase belongs to its bin, drawn whatever the PSD: a narrower target keeps the common lines'
  // phases (exactly: the same draw, the same arithmetic).
  auto narrow = Trapezoid(1024.0, 4.0, 11);
  narrow.frequency_hz = {20.0, 30.0};
  narrow.psd = {1e-4, 1e-4};
  const SynthesizedRecord d = SynthesizePsd(narrow);
  ASSERT_FALSE(d.lines.empty());
  for (const auto& line : d.lines) {
    const auto same = std::find_if(a.lines.begin(), a.lines.end(), [&](const MultisineLine& l) {
      return l.frequency_hz == line.frequency_hz;
    });
    ASSERT_NE(same, a.lines.end());
    EXPECT_EQ(same->phase_rad, line.phase_rad);
  }
}

TEST(Synthesis, DerivativesMatchDifferencesWithinTheirTruncationError) {
  const SynthesizedRecord r = SynthesizePsd(Trapezoid(1024.0, 4.0, 3));
  const double h = 1.0 / r.sample_rate_hz;
  // A line's central difference is A w sin(w h) / (w h) and its second difference
  // A w^2 (2 - 2 cos(w h)) / (w h)^2 times the exact derivative's phase: the truncation error is
  // bounded by the sum of those gaps over the lines. Rounding adds eps |x| / h and 4 eps |x| / h^2.
  double rate_bound = 0.0, acceleration_bound = 0.0;
  for (const auto& l : r.lines) {
    const double w = 2.0 * kPi * l.frequency_hz;
    rate_bound += l.amplitude * std::abs(w - std::sin(w * h) / h);
    acceleration_bound += l.amplitude * std::abs(w * w - (2.0 - 2.0 * std::cos(w * h)) / (h * h));
  }
  rate_bound += 10.0 * kEps * Scale(r, 0) / h;
  acceleration_bound += 40.0 * kEps * Scale(r, 0) / (h * h);
  const std::size_t n = r.value.size();
  double worst_rate = 0.0, worst_acceleration = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    // The record is periodic: its ends are neighbours.
    const double prev = r.value[(i + n - 1) % n], next = r.value[(i + 1) % n];
    worst_rate = std::max(worst_rate, std::abs(r.rate[i] - (next - prev) / (2.0 * h)));
    worst_acceleration =
        std::max(worst_acceleration,
                 std::abs(r.acceleration[i] - (next - 2.0 * r.value[i] + prev) / (h * h)));
  }
  EXPECT_LE(worst_rate, rate_bound);
  EXPECT_LE(worst_acceleration, acceleration_bound);
  // And the bound is not vacuous: the differences are close, a few % of the derivatives' scale.
  EXPECT_LT(rate_bound, 0.05 * Scale(r, 1));
}

TEST(Synthesis, FftSamplesEqualTheLinesSummedDirectly) {
  // The FFT evaluation against the defining sum at scattered samples. Rounding: the FFT's error
  // is about eps log2 N times the sum of |C_k|, 1e-12 of each quantity's scale is generous.
  const SynthesizedRecord r = SynthesizePsd(Trapezoid(1024.0, 4.0, 5));
  for (std::size_t i : {0u, 1u, 777u, 2048u, 4095u}) {
    const double t = static_cast<double>(i) / r.sample_rate_hz;
    double y = 0.0, v = 0.0, a = 0.0;
    for (const auto& l : r.lines) {
      const double w = 2.0 * kPi * l.frequency_hz;
      y += l.amplitude * std::cos(w * t + l.phase_rad);
      v -= l.amplitude * w * std::sin(w * t + l.phase_rad);
      a -= l.amplitude * w * w * std::cos(w * t + l.phase_rad);
    }
    EXPECT_NEAR(r.value[i], y, 1e-12 * Scale(r, 0)) << i;
    EXPECT_NEAR(r.rate[i], v, 1e-12 * Scale(r, 1)) << i;
    EXPECT_NEAR(r.acceleration[i], a, 1e-12 * Scale(r, 2)) << i;
  }
}

TEST(Synthesis, ASingleLineHasItsAmplitudeAndFrequencyExactly) {
  // A triangle of height g at 10 Hz whose feet are the neighbouring grid points (df = 0.5 Hz):
  // exactly one line, A = sqrt(2 g df), at 10 Hz.
  const double g = 2e-3;
  const PsdSynthesisSettings s{{9.5, 10.0, 10.5}, {0.0, g, 0.0}, 1000.0, 2.0, 99, true, "tone"};
  const SynthesizedRecord r = SynthesizePsd(s);
  ASSERT_EQ(r.lines.size(), 1u);
  const MultisineLine& l = r.lines[0];
  EXPECT_EQ(l.frequency_hz, 10.0);
  EXPECT_DOUBLE_EQ(l.amplitude, std::sqrt(2.0 * g * 0.5));
  EXPECT_GE(l.phase_rad, 0.0);
  EXPECT_LT(l.phase_rad, 2.0 * kPi);
  // Samples: the cosine itself, to the FFT's rounding (1e-13 of A).
  double peak = 0.0;
  for (std::size_t i = 0; i < r.value.size(); ++i) {
    const double t = static_cast<double>(i) / 1000.0;
    EXPECT_NEAR(r.value[i], l.amplitude * std::cos(2.0 * kPi * 10.0 * t + l.phase_rad),
                1e-13 * l.amplitude);
    peak = std::max(peak, std::abs(r.value[i]));
  }
  // The rms of one cosine over whole periods is A / sqrt(2); the peak is within A (1 - cos(pi /
  // 100)) of A, as samples fall every 1/100 of a period.
  EXPECT_NEAR(std::sqrt(MeanSquare(r.value)), l.amplitude / std::sqrt(2.0), 1e-13 * l.amplitude);
  EXPECT_LE(peak, l.amplitude * (1.0 + 1e-13));
  EXPECT_GE(peak, l.amplitude * std::cos(kPi / 100.0));
}

TEST(Synthesis, PassageHarmonicsAreAtMultiplesOfSpeedOverSpacingAndAddExactly) {
  // 0.6 m sleepers at 80 m/s: 133.3 Hz, inside [metro-suspension]'s 128-134 Hz line.
  const std::vector<double> amplitudes{1e-5, 3e-6}, phases{0.3, 1.2};
  const auto lines = PassageHarmonics(80.0, 0.6, amplitudes, phases, "sleepers");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_DOUBLE_EQ(lines[0].frequency_hz, 80.0 / 0.6);
  EXPECT_DOUBLE_EQ(lines[1].frequency_hz, 2.0 * 80.0 / 0.6);
  EXPECT_EQ(lines[1].amplitude, 3e-6);
  EXPECT_EQ(lines[1].phase_rad, 1.2);

  const SynthesizedRecord base = SynthesizePsd(Trapezoid(1024.0, 2.0, 1));
  SynthesizedRecord r = base;
  AddLines(r, lines, "sleepers");
  EXPECT_EQ(r.lines.size(), base.lines.size() + 2);
  // The added part is the closed form of the two cosines (rounding, 1e-12 of their scale).
  for (std::size_t i : {0u, 100u, 2047u}) {
    const double t = static_cast<double>(i) / 1024.0;
    double y = 0.0, v = 0.0, a = 0.0;
    for (const auto& l : lines) {
      const double w = 2.0 * kPi * l.frequency_hz;
      y += l.amplitude * std::cos(w * t + l.phase_rad);
      v -= l.amplitude * w * std::sin(w * t + l.phase_rad);
      a -= l.amplitude * w * w * std::cos(w * t + l.phase_rad);
    }
    const double w2 = 2.0 * kPi * lines[1].frequency_hz;
    EXPECT_NEAR(r.value[i] - base.value[i], y, 1e-12 * 1.3e-5);
    EXPECT_NEAR(r.rate[i] - base.rate[i], v, 1e-12 * 1.3e-5 * w2);
    EXPECT_NEAR(r.acceleration[i] - base.acceleration[i], a, 1e-12 * 1.3e-5 * w2 * w2);
  }
  // Zero phases when none are given.
  EXPECT_EQ(PassageHarmonics(80.0, 0.6, amplitudes, {}, "s")[0].phase_rad, 0.0);
}

void ExpectInputError(const PsdSynthesisSettings& s, const std::string& words) {
  try {
    (void)SynthesizePsd(s);
    ADD_FAILURE() << "no InputError for " << words;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), s.where);
    EXPECT_NE(e.problem().find(words), std::string::npos) << e.what();
  }
}

TEST(Synthesis, BadInputThrowsInputErrorNamingTheProblem) {
  auto s = Trapezoid(1024.0, 4.0, 1);
  s.frequency_hz = {2.0, 5.0, 5.0, 80.0};
  ExpectInputError(s, "ascending");
  s = Trapezoid(1024.0, 4.0, 1);
  s.frequency_hz = {2.0, 40.0, 5.0, 80.0};
  ExpectInputError(s, "ascending");
  s = Trapezoid(1024.0, 4.0, 1);
  s.psd[2] = -1e-6;
  ExpectInputError(s, "PSD value at point 2");
  s = Trapezoid(1024.0, 4.0, 1);
  s.psd.pop_back();
  ExpectInputError(s, "4 frequencies but 3 values");
  s = Trapezoid(0.0, 4.0, 1);
  ExpectInputError(s, "sample rate");
  s = Trapezoid(-10.0, 4.0, 1);
  ExpectInputError(s, "sample rate");
  s = Trapezoid(1024.0, 0.0, 1);
  ExpectInputError(s, "duration");
  s = Trapezoid(1024.0, -1.0, 1);
  ExpectInputError(s, "duration");
  s = Trapezoid(1024.0, 1e-3, 1);  // one sample
  ExpectInputError(s, "samples");
  EXPECT_THROW(PassageHarmonics(0.0, 0.6, std::vector<double>{1.0}, {}, "s"), InputError);
  EXPECT_THROW(
      PassageHarmonics(80.0, 0.6, std::vector<double>{1.0}, std::vector<double>{0, 1}, "s"),
      InputError);
  SynthesizedRecord r = SynthesizePsd(Trapezoid(1024.0, 1.0, 1));
  const std::vector<MultisineLine> at_nyquist{{512.0, 1.0, 0.0}};
  EXPECT_THROW(AddLines(r, at_nyquist, "s"), InputError);
}

}  // namespace acoustics_synthesis_test
}  // namespace nvh
