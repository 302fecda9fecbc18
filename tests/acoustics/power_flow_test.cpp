// Power flow through connection paths: Parseval, closed forms of a damper and a spring driven
// harmonically, a damper under random velocity, band integration and the shares of several paths.
//
// Weighted-mean statistics used for random records (independent Gaussian samples of variance
// s^2): Var(sum_j a_j v_j^2) = 2 s^4 sum_j a_j^2. A Welch estimate integrates to the time average
// weighted by W_j = sum_m w[j - m hop]^2 / (K S2) (sum_j W_j = 1), see WindowWeights below.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "acoustics/power_flow.h"
#include "acoustics/welch.h"
#include "acoustics/window.h"
#include "core/constants.h"
#include "core/error.h"
#include "signal_test_util.h"

namespace nvh {
namespace acoustics_power_flow_test {

double Mean(std::span<const double> a, std::span<const double> b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s / static_cast<double>(a.size());
}

double Rms(std::span<const double> a) {
  return std::sqrt(Mean(a, a));
}

std::vector<double> Scaled(std::span<const double> a, double factor) {
  std::vector<double> out(a.begin(), a.end());
  for (double& v : out) v *= factor;
  return out;
}

// W_j: the weight of sample j in the time average a Welch estimate integrates to.
std::vector<double> WindowWeights(const SegmentSettings& s, std::size_t length) {
  const SegmentPlan plan = PlanSegments(length, s);
  const auto w = MakeWindow(s.window, s.segment_length);
  double s2 = 0.0;
  for (double v : w) s2 += v * v;
  std::vector<double> weight(length, 0.0);
  for (std::size_t m = 0; m < plan.count; ++m) {
    for (std::size_t n = 0; n < w.size(); ++n) {
      weight[m * plan.hop + n] += w[n] * w[n] / (static_cast<double>(plan.count) * s2);
    }
  }
  return weight;
}

TEST(PowerFlow, HarmonicPowerIsHalfFVCosTheta) {
  // Closed form |F| |V| cos(theta) / 2; rounding only, so 1e-15 relative to |F| |V|.
  const double f = 120.0, v = 0.035;
  for (double theta : {0.0, 0.3, kPi / 2.0, 2.0, kPi, -1.1}) {
    const std::complex<double> force = std::polar(f, 0.7 + theta);
    const std::complex<double> velocity = std::polar(v, 0.7);
    EXPECT_NEAR(HarmonicPower(force, velocity), 0.5 * f * v * std::cos(theta), 1e-15 * f * v)
        << theta;
  }
}

TEST(PowerFlow, DensityIntegratesToTheMeanPower) {
  // Correlated records with means (DC included): F a filtered copy of v plus noise.
  for (std::size_t length : {1000u, 1001u}) {  // even N has a Nyquist bin, odd N none
    auto v = test::WhiteNoise(length, 0.02, 51);
    for (double& x : v) x += 0.003;
    auto f = test::FirstOrderFilter(Scaled(v, 800.0), 0.7, 0.5);
    const auto noise = test::WhiteNoise(length, 3.0, 52);
    for (std::size_t i = 0; i < length; ++i) f[i] += noise[i] + 5.0;
    const double scale = Rms(f) * Rms(v);
    // Rectangular window, one segment over the whole record: Parseval makes the integral the
    // plain time average <F v>; rounding only, 1e-12 of F_rms v_rms.
    const SegmentSettings rect{1000.0, length, 0.0, WindowKind::kRectangular, "rod"};
    const PowerDensity p = PathPowerDensity(f, v, rect);
    EXPECT_NEAR(TotalPower(p), Mean(f, v), 1e-12 * scale) << length;
    // Hann segments at 50 %: the integral is the window-weighted average sum_j W_j F_j v_j.
    const SegmentSettings hann{1000.0, 200, 0.5, WindowKind::kHann, "rod"};
    const auto w = WindowWeights(hann, length);
    double weighted = 0.0;
    for (std::size_t j = 0; j < length; ++j) weighted += w[j] * f[j] * v[j];
    EXPECT_NEAR(TotalPower(PathPowerDensity(f, v, hann)), weighted, 1e-12 * scale) << length;
    // Re S_Fv = Re S_vF: the order of the records does not matter (rounding only).
    const PowerDensity swapped = PathPowerDensity(v, f, rect);
    for (std::size_t k = 0; k < p.density.size(); ++k) {
      EXPECT_NEAR(swapped.density[k], p.density[k], 1e-12 * scale / p.resolution_hz) << k;
    }
  }
}

TEST(PowerFlow, ViscousDamperDissipatesCOmegaSquaredXSquaredOverTwo) {
  // x = X sin(w t), v = X w cos(w t), F = c v on the receiver: mean power c w^2 X^2 / 2.
  // 50 Hz at fs = 1000 Hz: 1000 samples hold 50 periods and 200 samples 10, so the tone sits on
  // a bin and nothing leaks. Rectangular, one segment: all the power on the tone's bin.
  const double c = 4000.0, amplitude = 2e-4, f0 = 50.0, fs = 1000.0, w0 = 2.0 * kPi * f0;
  std::vector<double> velocity(1000), force(1000);
  for (std::size_t n = 0; n < velocity.size(); ++n) {
    velocity[n] = amplitude * w0 * std::cos(w0 * static_cast<double>(n) / fs);
    force[n] = c * velocity[n];
  }
  const double expected = 0.5 * c * w0 * w0 * amplitude * amplitude;
  const PowerDensity rect =
      PathPowerDensity(force, velocity, {fs, 1000, 0.0, WindowKind::kRectangular, "damper"});
  // Rounding only: 1e-12 relative.
  EXPECT_NEAR(TotalPower(rect), expected, 1e-12 * expected);
  EXPECT_NEAR(rect.density[50] * rect.resolution_hz, expected, 1e-12 * expected);
  // Hann, 10 segments of 200 at 50 %: the tone spreads over bins 9..11 but the total stays
  // exact, because w^2 has components at 0, 1 and 2 bins only and the tone's power varies at
  // 2 x 10 bins, so sum w^2 cos^2 = S2 / 2 exactly. Rounding only: 1e-12.
  const PowerDensity hann =
      PathPowerDensity(force, velocity, {fs, 200, 0.5, WindowKind::kHann, "damper"});
  EXPECT_NEAR(TotalPower(hann), expected, 1e-12 * expected);
}

TEST(PowerFlow, SpringCarriesNoMeanPower) {
  // F = k x and v = dx/dt are in quadrature: <F v> = k X^2 w <sin cos> = 0 over whole periods.
  // Rounding only: |P| below 1e-12 of F_rms v_rms (= k X^2 w / 2), with both windows (Hann,
  // segments of 280 = 7 periods: w^2 has components at 0, 1 and 2 bins, F v = sin(2 w t) k X^2
  // w / 2 lies on bin 14, so the windowed sum vanishes too).
  const double k = 2e6, amplitude = 1e-4, f0 = 35.0, fs = 1400.0, w0 = 2.0 * kPi * f0;
  std::vector<double> velocity(1400), force(1400);
  for (std::size_t n = 0; n < velocity.size(); ++n) {
    const double t = static_cast<double>(n) / fs;
    force[n] = k * amplitude * std::sin(w0 * t);
    velocity[n] = amplitude * w0 * std::cos(w0 * t);
  }
  const double scale = Rms(force) * Rms(velocity);
  EXPECT_NEAR(scale, 0.5 * k * amplitude * amplitude * w0, 1e-9 * scale);
  for (const SegmentSettings& s :
       {SegmentSettings{fs, 1400, 0.0, WindowKind::kRectangular, "spring"},
        SegmentSettings{fs, 280, 0.5, WindowKind::kHann, "spring"}}) {
    const PowerDensity p = PathPowerDensity(force, velocity, s);
    EXPECT_LT(std::abs(TotalPower(p)), 1e-12 * scale) << s.segment_length;
  }
}

TEST(PowerFlow, RandomVelocityThroughADamperGivesCTimesTheVelocityPsd) {
  const double c = 2000.0, sigma = 0.1, fs = 1000.0;
  const std::size_t n = 256, length = 256 * 40;
  const auto v = test::WhiteNoise(length, sigma, 53);
  const auto f = Scaled(v, c);
  const SegmentSettings s{fs, n, 0.5, WindowKind::kHann, "damper"};
  const PowerDensity p = PathPowerDensity(f, v, s);
  const PsdEstimate svv = WelchPsd(v, s);
  // p = Re S_Fv = c S_vv bin by bin: the same transforms, so rounding only (1e-12 relative).
  for (std::size_t k = 0; k < p.density.size(); ++k) {
    EXPECT_NEAR(p.density[k], c * svv.psd[k], 1e-12 * c * svv.psd[k]) << k;
  }
  // The total against c <v^2> (plain mean over the record) and against c s^2: both differ from
  // the window-weighted mean by sampling alone, sd = s^2 sqrt(2 sum a_j^2) with a_j = W_j - 1/L
  // and a_j = W_j respectively. 5 standard deviations.
  const auto w = WindowWeights(s, length);
  double sum_a2 = 0.0, sum_w2 = 0.0;
  for (double wj : w) {
    sum_a2 += (wj - 1.0 / static_cast<double>(length)) * (wj - 1.0 / static_cast<double>(length));
    sum_w2 += wj * wj;
  }
  const double total = TotalPower(p);
  EXPECT_NEAR(total, c * Mean(v, v), 5.0 * c * sigma * sigma * std::sqrt(2.0 * sum_a2));
  EXPECT_NEAR(total, c * sigma * sigma, 5.0 * c * sigma * sigma * std::sqrt(2.0 * sum_w2));
}

TEST(PowerFlow, ThreeDimensionalPathSumsItsDirections) {
  const std::size_t length = 600;
  const auto vx = test::WhiteNoise(length, 0.01, 54), vy = test::WhiteNoise(length, 0.02, 55);
  const auto fx = Scaled(vx, 500.0);
  auto fy = test::FirstOrderFilter(Scaled(vy, -300.0), 0.5, 1.0);  // power out in y
  const SegmentSettings s{500.0, length, 0.0, WindowKind::kRectangular, "air spring"};
  const PathDirection directions[] = {{fx, vx}, {fy, vy}};
  const PowerDensity both = PathPowerDensity(directions, s);
  const PowerDensity x = PathPowerDensity(fx, vx, s), y = PathPowerDensity(fy, vy, s);
  const double scale = Rms(fx) * Rms(vx) + Rms(fy) * Rms(vy);
  // Rounding only: 1e-12 of the rms products.
  for (std::size_t k = 0; k < both.density.size(); ++k) {
    EXPECT_NEAR(both.density[k], x.density[k] + y.density[k], 1e-12 * scale) << k;
  }
  EXPECT_NEAR(TotalPower(both), Mean(fx, vx) + Mean(fy, vy), 1e-12 * scale);
}

PowerDensity HandMadeDensity(double fs, std::size_t n, double (*density)(double)) {
  PowerDensity p;
  p.settings = {fs, n, 0.5, WindowKind::kHann, "hand"};
  p.resolution_hz = fs / static_cast<double>(n);
  for (std::size_t k = 0; k <= n / 2; ++k) {
    p.frequency_hz.push_back(static_cast<double>(k) * p.resolution_hz);
    p.density.push_back(density(p.frequency_hz.back()));
  }
  return p;
}

TEST(PowerFlow, FlatDensityGivesDensityTimesBandwidth) {
  // Closed form: the band's width times the density, rounding only (1e-12), positive or not.
  for (double level : {0.02, -0.005}) {
    PowerDensity p = HandMadeDensity(4800.0, 480, [](double) { return 1.0; });
    for (double& d : p.density) d *= level;
    for (int fraction : {3, 12}) {
      const PathBandPowers b = BandPowersFromDensity(p, fraction, FrequencyRange{100.0, 2000.0});
      ASSERT_FALSE(b.bands.empty());
      for (std::size_t i = 0; i < b.bands.size(); ++i) {
        const double width = b.bands[i].upper_hz - b.bands[i].lower_hz;
        EXPECT_NEAR(b.power_w[i], level * width, 1e-12 * std::abs(level) * width)
            << fraction << " " << b.bands[i].nominal_hz;
      }
    }
  }
}

TEST(PowerFlow, ContiguousBandsSumToTheIntegralOverTheirSpan) {
  // p(f) = a f sampled at bin centres, df = 1 Hz. Taken constant over each bin, it integrates
  // exactly over whole bins (the mean of a f over a bin is its centre value); only the two bins
  // cut by the span's ends differ, each by a u (df - u) / 2 <= a df^2 / 8 for a cut of u. So the
  // sum over the bands is a (hi^2 - lo^2) / 2 within a df^2 / 4.
  constexpr double kA = 1e-3;
  const PowerDensity p = HandMadeDensity(2048.0, 2048, [](double f) { return kA * f; });
  for (int fraction : {3, 12, 24}) {
    const PathBandPowers b = BandPowersFromDensity(p, fraction, FrequencyRange{50.0, 800.0});
    double sum = 0.0;
    for (double w : b.power_w) sum += w;
    for (std::size_t i = 1; i < b.bands.size(); ++i) {
      EXPECT_EQ(b.bands[i].lower_hz, b.bands[i - 1].upper_hz) << i;  // contiguous
    }
    const double lo = b.bands.front().lower_hz, hi = b.bands.back().upper_hz;
    EXPECT_NEAR(sum, 0.5 * kA * (hi * hi - lo * lo), 0.25 * kA) << fraction;
  }
}

TEST(PowerFlow, SharesOfTwoDampersSumToOneInEveryBand) {
  // Two dampers on the same random velocity: P_i = c_i x the band's velocity power, so the
  // shares are c_i / (c_1 + c_2) in every band, all 1/12-octave bands of the usable span.
  // Rounding only (1e-12).
  const double c1 = 1000.0, c2 = 3000.0, fs = 1024.0;
  const auto v = test::WhiteNoise(256 * 20, 0.05, 56);
  const SegmentSettings s{fs, 256, 0.5, WindowKind::kHann, "bogie"};
  const auto b1 = BandPowersFromDensity(PathPowerDensity(Scaled(v, c1), v, s), 12);
  const auto b2 = BandPowersFromDensity(PathPowerDensity(Scaled(v, c2), v, s), 12);
  const std::vector<std::vector<double>> powers = {b1.power_w, b2.power_w};
  const PathShares shares = SharePathPowers(powers, "bogie");
  ASSERT_EQ(shares.absolute.size(), 2u);
  ASSERT_EQ(shares.absolute[0].size(), b1.bands.size());
  for (std::size_t b = 0; b < b1.bands.size(); ++b) {
    EXPECT_NEAR(shares.absolute[0][b], c1 / (c1 + c2), 1e-12) << b;
    EXPECT_NEAR(shares.absolute[1][b], c2 / (c1 + c2), 1e-12) << b;
    EXPECT_NEAR(shares.absolute[0][b] + shares.absolute[1][b], 1.0, 1e-12) << b;
    EXPECT_NEAR(shares.net[0][b], shares.absolute[0][b], 1e-12) << b;  // all flow in
    EXPECT_FALSE(shares.no_power[b]) << b;
  }
}

TEST(PowerFlow, PathCarryingPowerBackGivesNetSharesOutsideZeroToOne) {
  // Path 0 a damper (+3 units into the receiver), path 1 F = -1000 v (an active path that
  // takes 1 unit back): |P| shares 3/4 and 1/4, eq. 9's net shares 3/2 and -1/2. Same transforms
  // scaled, so rounding only (1e-12).
  const auto v = test::WhiteNoise(2048, 0.05, 57);
  const SegmentSettings s{1024.0, 256, 0.5, WindowKind::kHann, "bogie"};
  const auto in = BandPowersFromDensity(PathPowerDensity(Scaled(v, 3000.0), v, s), 3);
  const auto out = BandPowersFromDensity(PathPowerDensity(Scaled(v, -1000.0), v, s), 3);
  const std::vector<std::vector<double>> powers = {in.power_w, out.power_w};
  const PathShares shares = SharePathPowers(powers, "bogie");
  for (std::size_t b = 0; b < in.bands.size(); ++b) {
    EXPECT_LT(out.power_w[b], 0.0) << b;
    EXPECT_NEAR(shares.absolute[0][b], 0.75, 1e-12) << b;
    EXPECT_NEAR(shares.absolute[1][b], 0.25, 1e-12) << b;
    EXPECT_NEAR(shares.net[0][b], 1.5, 1e-12) << b;
    EXPECT_NEAR(shares.net[1][b], -0.5, 1e-12) << b;
    EXPECT_TRUE(shares.counter_flow[b]) << b;
  }
}

TEST(PowerFlow, SharesFlagBandsWithoutPowerAndCancellingPaths) {
  // Band powers by hand, W. Dyadic values, so the shares are exact but for 1/3 and 2/3.
  const std::vector<std::vector<double>> powers = {{2.0, 0.0, -1.0, 1.0}, {-1.0, 0.0, -3.0, -1.0}};
  const PathShares s = SharePathPowers(powers, "hand");
  // Band 0: both ways. |P| shares 2/3, 1/3; net 2, -1.
  EXPECT_NEAR(s.absolute[0][0], 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(s.absolute[1][0], 1.0 / 3.0, 1e-15);
  EXPECT_EQ(s.net[0][0], 2.0);
  EXPECT_EQ(s.net[1][0], -1.0);
  EXPECT_TRUE(s.counter_flow[0]);
  // Band 1: no power at all: zeros, flagged.
  EXPECT_TRUE(s.no_power[1]);
  EXPECT_EQ(s.absolute[0][1] + s.absolute[1][1] + s.net[0][1] + s.net[1][1], 0.0);
  EXPECT_FALSE(s.counter_flow[1]);
  // Band 2: all out of the receiver; the two shares agree, the net total says "out".
  EXPECT_EQ(s.absolute[0][2], 0.25);
  EXPECT_EQ(s.net[0][2], 0.25);
  EXPECT_EQ(s.net_total_w[2], -4.0);
  EXPECT_EQ(s.absolute_total_w[2], 4.0);
  EXPECT_FALSE(s.counter_flow[2]);
  // Band 3: paths cancel: no net power, so eq. 9 is undefined (zeros); |P| shares 1/2 each.
  EXPECT_FALSE(s.no_power[3]);
  EXPECT_TRUE(s.counter_flow[3]);
  EXPECT_EQ(s.net[0][3], 0.0);
  EXPECT_EQ(s.absolute[0][3], 0.5);
  EXPECT_EQ(s.absolute[1][3], 0.5);
}

TEST(PowerFlow, BadInputIsNamed) {
  const std::vector<double> a(100, 1.0), b(90, 1.0);
  const SegmentSettings s{100.0, 50, 0.5, WindowKind::kHann, "lateral damper"};
  const PathDirection directions[] = {{a, a}, {b, b}};
  try {
    PathPowerDensity(directions, s);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "lateral damper");
    EXPECT_NE(std::string(e.what()).find("direction 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(PathPowerDensity(std::span<const PathDirection>{}, s), InputError);
  EXPECT_THROW(PathPowerDensity(a, b, s), InputError);  // WelchCrossSpectra: lengths differ

  const std::vector<std::vector<double>> ragged = {{1.0, 2.0}, {1.0}};
  EXPECT_THROW(SharePathPowers(ragged, "bogie"), InputError);
  EXPECT_THROW(SharePathPowers({}, "bogie"), InputError);
  const std::vector<std::vector<double>> nan = {{1.0, std::nan("")}};
  try {
    SharePathPowers(nan, "bogie");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "bogie");
    EXPECT_NE(std::string(e.what()).find("path 0, band 1"), std::string::npos) << e.what();
  }
}

}  // namespace acoustics_power_flow_test
}  // namespace nvh
