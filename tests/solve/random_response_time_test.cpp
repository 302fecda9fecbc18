// Random response against a time-domain simulation of the same system (issue 17): a bounce and
// pitch bar on two suspension springs whose base inputs follow each other over one track (the
// rear sees the front's input tau = 2a / v later). The input is a sum of cosines with random
// phases whose amplitudes carry the PSD G on the lines f_k = k / T (the spectral representation):
// over one period T its mean square is exactly that of G sampled on the lines, and so is the
// steady-state response's, sum_k S_y(f_k) df with S_y = H S_x H^H, S_x = LaggedInputSpectra.
// The integrated record's mean square and its Welch PSD in one-third octaves are compared with
// that.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "acoustics/psd_bands.h"
#include "acoustics/welch.h"
#include "core/constants.h"
#include "model/lumped_model.h"
#include "model/time_function.h"
#include "solve/lumped_modes.h"
#include "solve/lumped_time_model.h"
#include "solve/random_response.h"
#include "solve/time_integration.h"

namespace nvh {
namespace solve_random_response_time_test {

constexpr double kHalfBase = 1.2;  // m, a: springs at +-a
constexpr double kSpeed = 20.0;    // m/s
constexpr double kPeriod = 64.0;   // s, T: the input repeats, lines at k / T
constexpr double kFLo = 0.3, kFHi = 10.0;

// G(f), m^2/Hz: a band-limited f^-2 track (the shape of a long-wavelength irregularity).
double G(double f) {
  return 1e-6 * std::pow(f, -2.0);
}

struct Line {
  double f, a, phase;
};

// y(t) = sum a_k cos(2 pi f_k (t - delay) + phi_k), with exact derivatives.
class CosineSum final : public TimeFunction {
 public:
  CosineSum(std::vector<Line> lines, double delay) : lines_(std::move(lines)), delay_(delay) {}
  TimeValue At(double t) const override {
    TimeValue v;
    for (const Line& l : lines_) {
      const double w = kTwoPi * l.f, arg = w * (t - delay_) + l.phase;
      v.value += l.a * std::cos(arg);
      v.rate -= l.a * w * std::sin(arg);
      v.acceleration -= l.a * w * w * std::cos(arg);
    }
    return v;
  }

 private:
  std::vector<Line> lines_;
  double delay_;
};

LumpedModel Bar() {
  LumpedModel m;
  m.where = "bar";
  m.dofs = {{"z", DofKind::kTranslation, 1000.0},
            {"theta", DofKind::kRotation, 800.0},
            {"front", DofKind::kTranslation, 0.0},
            {"rear", DofKind::kTranslation, 0.0}};
  LumpedSpring f;
  f.name = "front_spring";
  f.a = {"z", "theta", kHalfBase};
  f.b.dof = "front";
  f.stiffness = 4e4;
  f.damping = 1.5e3;
  LumpedSpring r = f;
  r.name = "rear_spring";
  r.a.lever_arm = -kHalfBase;
  r.b.dof = "rear";
  m.springs = {f, r};
  m.excitations = {{"front", "front", ExcitationKind::kDisplacement},
                   {"rear", "rear", ExcitationKind::kDisplacement}};
  return m;
}

TEST(RandomResponseTime, LaggedInputsMatchATimeDomainSimulation) {
  const AssembledLumped bar = AssembleLumped(Bar());
  const double tau = 2 * kHalfBase / kSpeed, df = 1 / kPeriod;
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> phase(0, kTwoPi);
  std::vector<Line> lines;
  for (int k = static_cast<int>(std::ceil(kFLo / df)); k * df <= kFHi; ++k)
    lines.push_back({k * df, std::sqrt(2 * G(k * df) * df), phase(rng)});

  // The theory on the lines: S_y(f_k) df summed, bounce z (free DOF index of "z").
  const int z = bar.FreeIndex("z");
  std::vector<double> line_f, line_sy;
  double theory = 0;
  for (const Line& l : lines) {
    Eigen::MatrixXcd h(1, 2);
    for (int j = 0; j < 2; ++j) {
      Eigen::VectorXcd unit = Eigen::VectorXcd::Zero(2);
      unit(j) = 1;
      h(0, j) = LumpedDirectResponse(bar, unit, kTwoPi * l.f)(z);
    }
    const double sy = ResponseSpectra(h, LaggedInputSpectra(G(l.f), l.f, {0.0, tau}))(0, 0).real();
    line_f.push_back(l.f);
    line_sy.push_back(sy);
    theory += sy * df;
  }

  // The time domain: settle 20 s (slowest decay ~1 s), then one period at fs = 500 Hz.
  const double settle = 20.0, dt = 0.002;
  const TimeDomainModel model =
      BuildLumpedTimeModel(bar, "bar",
                           {{"front", std::make_shared<CosineSum>(lines, 0.0)},
                            {"rear", std::make_shared<CosineSum>(lines, tau)}});
  HhtSettings h;
  h.where = "bar";
  h.step = dt;
  h.end_time = settle + kPeriod;
  const TimeHistory th = IntegrateHht(model, h);
  ASSERT_EQ(th.rejected_steps, 0);
  std::vector<double> record;
  for (size_t i = 0; i < th.time.size(); ++i)
    if (th.time[i] > settle + dt / 2)
      record.push_back(th.displacement(z, static_cast<Eigen::Index>(i)));
  ASSERT_EQ(record.size(), static_cast<size_t>(std::lround(kPeriod / dt)));
  double simulated = 0;
  for (double x : record) simulated += x * x / record.size();  // a full period: exact average

  // Newmark's period error (w dt)^2 / 12 shifts each line by < 1.3e-3 at 10 Hz, less at the
  // 1 Hz modes where the response lives (1e-5): the mean squares agree within 0.5 %.
  EXPECT_NEAR(simulated, theory, 0.005 * theory);

  // The Welch PSD of the record in one-third octaves against the line sums: Hann segments of
  // 16 s (df = 0.0625 Hz, 4 input lines per bin), 50 % overlap, 7 averages of one period. A
  // band value is only as good as the bins in it: with Hann leakage and few averages, 15 % per
  // band where a band holds 5 or more bins (ISO 10846's minimum for band values), which is from
  // about 1.6 Hz up; the narrower low bands are left out.
  SegmentSettings seg;
  seg.where = "bounce record";
  seg.sample_rate_hz = 1 / dt;
  seg.segment_length = 8000;
  const PsdEstimate psd = WelchPsd(record, seg);
  const PsdBandPowers bands = BandPowersFromWelch(psd, 3, FrequencyRange{0.5, 6.3});
  const std::vector<double> expected = BandPowersFromPsd(line_f, line_sy, bands.bands);
  int compared = 0;
  for (size_t b = 0; b < bands.bands.size(); ++b) {
    if (bands.lines[b] < 5) continue;
    EXPECT_NEAR(bands.power[b], expected[b], 0.15 * expected[b]) << bands.bands[b].nominal_hz;
    ++compared;
  }
  EXPECT_GE(compared, 6);
}

}  // namespace solve_random_response_time_test
}  // namespace nvh
