// Tests of the generalised Maxwell series and its time-domain element. Expected values are closed
// forms (a branch at w tau = 1; relaxation and ramp responses of first-order branches; the
// discrete transfer function of the step rule), bounds derived in the comments, and finite
// differences.
#include "model/maxwell_series.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <string>

#include "core/constants.h"
#include "core/error.h"
#include "model/maxwell_fit.h"

namespace nvh {
namespace model_maxwell_series_test {

using Complex = std::complex<double>;

// k_0 = 1 MN/m and three branches; the last is much faster than the 1e-4 s steps used below
// (tau = 1e-6 s), to show the rule stays exact and free of oscillation for stiff branches.
MaxwellSeries ThreeBranches() {
  return {1.0e6,
          {{4.0e5, 1.0 / (2.0 * kPi * 5.0)}, {3.0e5, 1.0 / (2.0 * kPi * 80.0)}, {2.0e5, 1.0e-6}}};
}

// The hysteretic law 1 MN/m (1 + 0.12 i) fitted over 20-2000 Hz with the default settings.
MaxwellSeries FittedHysteretic() {
  MaxwellFitSettings s;
  s.where = "test";
  s.lowest_hz = 20.0;
  s.highest_hz = 2000.0;
  return FitMaxwellSeries([](double) { return Complex(1.0e6, 1.2e5); }, s).series;
}

// Drives the element with x = X sin(w t) in steps of h for `periods` whole periods after
// `settle` seconds, and returns the force's complex amplitude F with F(t) ~ Im(F e^{iwt}), by
// projection onto sin and cos over the whole periods (the sum over N equal steps per period is
// exact for a sinusoid), and the work done on the element over those periods.
struct Drive {
  Complex amplitude;
  double work_per_cycle;
};
Drive DriveSinusoid(ForceElement& e, double f, double x_amp, int steps_per_period, double settle,
                    int periods) {
  const double w = 2.0 * kPi * f, h = 1.0 / (f * steps_per_period);
  const int n_settle =
      static_cast<int>(std::ceil(settle / h / steps_per_period)) * steps_per_period;
  e.Reset();
  double re = 0.0, im = 0.0, work = 0.0, f_prev = 0.0, x_prev = 0.0;
  for (int n = 1; n <= n_settle + periods * steps_per_period; ++n) {
    const double t = n * h, x = x_amp * std::sin(w * t), v = x_amp * w * std::cos(w * t);
    const double force = e.Evaluate(x, v, h).force;
    e.Commit(x, v, h);
    if (n > n_settle) {
      // F = Re(F) sin + Im(F) cos for F e^{iwt} = amplitude of x's phasor X (sin as reference).
      re += force * std::sin(w * t);
      im += force * std::cos(w * t);
      work += 0.5 * (force + f_prev) * (x - x_prev);  // trapezoidal integral of F dx
    }
    f_prev = force;
    x_prev = x;
  }
  const double norm = 2.0 / (periods * steps_per_period);
  return {Complex(re * norm, im * norm), work / periods};
}

TEST(MaxwellSeries, OneBranchAtItsRelaxationFrequency) {
  // At w tau = 1: i / (1 + i) = (1 + i) / 2, so K = k_0 + k (1 + i) / 2 (hand arithmetic).
  const MaxwellSeries s{1.0e6, {{4.0e5, 1.0 / (2.0 * kPi * 100.0)}}};
  EXPECT_NEAR(s.At(100.0).real(), 1.2e6, 1e-6);
  EXPECT_NEAR(s.At(100.0).imag(), 2.0e5, 1e-6);
  EXPECT_DOUBLE_EQ(s.At(0.0).real(), 1.0e6);  // static
  EXPECT_DOUBLE_EQ(s.InstantaneousStiffness(), 1.4e6);
}

TEST(MaxwellSeriesElement, RampAndHoldIsExactForAnyStepSize) {
  // A stretch ramp x = R t then held at X = R T: each branch obeys ds/dt = dx/dt - s / tau, so
  // s(T) = R tau (1 - e^{-T/tau}) and during the hold s decays as e^{-(t-T)/tau} (closed form).
  // The rule is exact for a stretch linear over each step, so even steps of several tau agree to
  // rounding (1e-9 relative).
  const MaxwellSeries series = ThreeBranches();
  MaxwellSeriesElement e(series, "test");
  const double rate = 1e-3, ramp_end = 0.05, h = 0.01;  // h = 3.1 tau of the slowest branch
  auto closed_form = [&](double t) {
    const double x = rate * std::min(t, ramp_end);
    double force = series.static_stiffness * x;
    for (const MaxwellBranch& b : series.branches) {
      const double tau = b.relaxation_time, t1 = std::min(t, ramp_end);
      double s = rate * tau * (1.0 - std::exp(-t1 / tau));
      if (t > ramp_end) s *= std::exp(-(t - ramp_end) / tau);
      force += b.stiffness * s;
    }
    return force;
  };
  for (int n = 1; n <= 20; ++n) {
    const double t = n * h, x = rate * std::min(t, ramp_end);
    const double force = e.Evaluate(x, 0.0, h).force;
    e.Commit(x, 0.0, h);
    EXPECT_NEAR(force, closed_form(t), 1e-9 * std::abs(closed_form(t))) << "t = " << t;
  }
  // Held long enough, only k_0 carries the stretch.
  EXPECT_NEAR(closed_form(10.0), series.static_stiffness * rate * ramp_end, 1e-6);
}

TEST(MaxwellSeriesElement, SteadySinusoidMatchesTheDiscreteTransferFunctionExactly) {
  // With x_n = Im(X z^n), z = e^{i w h}, the rule s_n = a s_(n-1) + b (x_n - x_(n-1)) has the
  // steady response s = b (1 - 1/z) / (1 - a/z) X (z-transform, closed form). After the
  // transient (30 slowest relaxation times: e^-30 ~ 1e-13) the projected force matches it to
  // rounding.
  const MaxwellSeries series = ThreeBranches();
  MaxwellSeriesElement e(series, "test");
  for (double f : {10.0, 50.0, 200.0}) {
    const int n = 100;
    const double h = 1.0 / (f * n);
    const Complex z = std::polar(1.0, 2.0 * kPi * f * h);
    Complex k_discrete = series.static_stiffness;
    for (const MaxwellBranch& b : series.branches) {
      const double a = std::exp(-h / b.relaxation_time), g = b.relaxation_time * (1.0 - a) / h;
      k_discrete += b.stiffness * g * (1.0 - 1.0 / z) / (1.0 - a / z);
    }
    const Drive d = DriveSinusoid(e, f, 1e-3, n, 30.0 * series.branches[0].relaxation_time, 4);
    EXPECT_LT(std::abs(d.amplitude - 1e-3 * k_discrete) / std::abs(1e-3 * k_discrete), 1e-9)
        << f << " Hz";
  }
}

TEST(MaxwellSeriesElement, SinusoidalDriveReproducesTheFittedSeries) {
  // The time-domain element is the frequency-domain series, to the step rule's error. At step
  // ends the rule gives exactly the response to the piecewise-linear interpolant of x, which
  // differs from the sinusoid by at most (w h)^2 / 8 X; writing F = k_0 x + int G(t - s) dx(s),
  // G = sum k_j e^{-t/tau_j}, and integrating by parts, that input error changes the force at
  // step ends by at most (int |G'|) (w h)^2 / 8 X = sum k_j (w h)^2 / 8 X, and the projection
  // (2/N) sum e_n e^{-i w t_n} at most doubles it. Tolerance: (w h)^2 / 4 sum k_j / |K(w)|.
  const MaxwellSeries series = FittedHysteretic();
  MaxwellSeriesElement e(series, "test");
  double slowest = 0.0;
  for (const MaxwellBranch& b : series.branches) slowest = std::max(slowest, b.relaxation_time);
  const double sum_k = series.InstantaneousStiffness() - series.static_stiffness;
  // 25 slowest relaxation times of settling leave a transient of e^-25 ~ 1e-11.
  for (double f : {20.0, 63.0, 200.0, 630.0, 2000.0}) {
    const int n = 200;
    const double wh = 2.0 * kPi / n, x_amp = 1e-3;
    const Complex k_fit = series.At(f);
    const Drive d = DriveSinusoid(e, f, x_amp, n, 25.0 * slowest, 3);
    const double rel = std::abs(d.amplitude / x_amp - k_fit) / std::abs(k_fit);
    const double tol = wh * wh / 4.0 * sum_k / std::abs(k_fit);
    EXPECT_LT(rel, tol) << f << " Hz";
    std::printf("[ sinusoid ] %6.0f Hz: |F/X - K_fit| / |K_fit| = %.2e (bound %.2e)\n", f, rel,
                tol);
  }
}

TEST(MaxwellSeriesElement, ConsistentTangentIsTheDerivativeOfEvaluate) {
  // F is affine in the trial stretch for a given committed state, so a central difference is
  // exact up to rounding of F ~ 1e3 N over 2 delta: 1e-6 relative is generous.
  MaxwellSeriesElement e(ThreeBranches(), "test");
  for (int n = 1; n <= 7; ++n) e.Commit(1e-3 * std::sin(0.3 * n), 0.0, 2e-3);  // some history
  for (double dt : {0.0, 1e-5, 2e-3, 0.5}) {
    const double x = 1.3e-3, v = 0.2, delta = 1e-7;
    const ElementForce mid = e.Evaluate(x, v, dt);
    const double fd =
        (e.Evaluate(x + delta, v, dt).force - e.Evaluate(x - delta, v, dt).force) / (2.0 * delta);
    EXPECT_NEAR(mid.d_stretch, fd, 1e-6 * std::abs(fd)) << "dt " << dt;
    EXPECT_EQ(e.Evaluate(x, v + 1.0, dt).force, mid.force);  // no rate dependence
    EXPECT_EQ(mid.d_rate, 0.0);
  }
  // dt = 0 is the instantaneous (glassy) stiffness k_0 + sum k_j.
  EXPECT_DOUBLE_EQ(e.Evaluate(0.0, 0.0, 0.0).d_stretch, ThreeBranches().InstantaneousStiffness());
}

TEST(MaxwellSeriesElement, PassiveAtEveryFrequency) {
  // Im K = sum k_j w tau_j / (1 + (w tau_j)^2) >= 0 for nonnegative k_j: checked from 1 mHz to
  // 1 MHz; and in the time domain the work done on the element per steady cycle is positive and
  // equals pi X^2 Im K(w). The step rule and the trapezoidal sum of F dx are each O((w h)^2)
  // ~ 1e-3 of |K| X^2 at 200 steps per period; relative to the dissipated part (Im K ~ 0.12 |K|)
  // that is ~1 %: tolerance 2 % (measured: 2.5e-4 low at every frequency, (w h)^2 / 4).
  const MaxwellSeries series = FittedHysteretic();
  for (double f = 1e-3; f <= 1e6; f *= 1.05) EXPECT_GE(series.At(f).imag(), 0.0) << f;
  MaxwellSeriesElement e(series, "test");
  double slowest = 0.0;
  for (const MaxwellBranch& b : series.branches) slowest = std::max(slowest, b.relaxation_time);
  for (double f : {2.0, 20.0, 200.0, 2000.0, 20000.0}) {
    const double x_amp = 1e-3;
    const Drive d = DriveSinusoid(e, f, x_amp, 200, 25.0 * slowest, 2);
    const double expected = kPi * x_amp * x_amp * series.At(f).imag();
    std::printf("[ passive ] %6.0f Hz: work per cycle / (pi X^2 Im K_fit) = %.5f\n", f,
                d.work_per_cycle / expected);
    EXPECT_GT(d.work_per_cycle, 0.0) << f << " Hz";
    EXPECT_NEAR(d.work_per_cycle / expected, 1.0, 0.02) << f << " Hz";
  }
}

TEST(MaxwellSeriesElement, CloneKeepsAndResetClearsTheState) {
  MaxwellSeriesElement e(ThreeBranches(), "test");
  e.Commit(1e-3, 0.0, 1e-3);
  const std::unique_ptr<ForceElement> copy = e.Clone();
  EXPECT_EQ(copy->Evaluate(1e-3, 0.0, 1e-2).force, e.Evaluate(1e-3, 0.0, 1e-2).force);
  e.Reset();
  EXPECT_EQ(e.Evaluate(0.0, 0.0, 1e-2).force, 0.0);
  EXPECT_EQ(e.BranchStretch(0), 0.0);
  EXPECT_NE(copy->Evaluate(0.0, 0.0, 1e-2).force, 0.0);  // the copy kept its stroke
}

void ExpectInputError(const MaxwellSeries& s, const std::string& words) {
  try {
    MaxwellSeriesElement e(s, "mount.toml:law");
    FAIL() << "no InputError, expected one mentioning " << words;
  } catch (const InputError& err) {
    EXPECT_EQ(err.where(), "mount.toml:law");
    EXPECT_NE(std::string(err.what()).find(words), std::string::npos) << err.what();
  }
}

TEST(MaxwellSeriesElement, RejectsNegativeStiffnessAndBadTimes) {
  ExpectInputError({-1.0, {}}, "static stiffness");
  ExpectInputError({1e6, {{-1e5, 0.01}}}, "makes the series active");
  ExpectInputError({1e6, {{1e5, 0.0}}}, "relaxation time");
  ExpectInputError({1e6, {{1e5, std::nan("")}}}, "relaxation time");
  ExpectInputError({0.0, {{0.0, 0.01}}}, "must be > 0");
}

}  // namespace model_maxwell_series_test
}  // namespace nvh
