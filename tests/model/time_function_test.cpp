// Input histories: values against their defining formulas, derivatives against central
// differences, the natural spline against functions it reproduces, and bad input.
#include "model/time_function.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/constants.h"
#include "core/error.h"

namespace nvh {
namespace model_time_function_test {

// rate and acceleration against central differences of value and rate (h = 1e-6 s; truncation
// h^2 y'''/6 and round-off eps |y| / h stay below 1e-6 of the derivatives' scale used here).
void ExpectDerivativesMatch(const TimeFunction& f, double t, double rate_scale,
                            double acceleration_scale) {
  const double h = 1e-6;
  const TimeValue p = f.At(t + h), m = f.At(t - h), c = f.At(t);
  EXPECT_NEAR(c.rate, (p.value - m.value) / (2 * h), 1e-6 * rate_scale) << "t = " << t;
  EXPECT_NEAR(c.acceleration, (p.rate - m.rate) / (2 * h), 1e-6 * acceleration_scale)
      << "t = " << t;
}

TEST(TimeFunction, RoundedStepMatchesSeed004Formula) {
  // [rail-suspension-2dof] eq. 18 with Y = 0.01 m, w = 10 rad/s, g = 2, t0 = 0.1 s. At
  // t = 0.15 s: w tau = 0.5, g w tau = 1, so y = 0.01 (1 - 2/e), y' = 0.01 * 10 * 4 * 0.5 / e,
  // y'' = 0 (the inflection, where 1 - g w tau = 0).
  const RoundedStep f(0.01, 10.0, 2.0, 0.1, "road");
  const TimeValue y = f.At(0.15);
  EXPECT_NEAR(y.value, 0.01 * (1.0 - 2.0 / std::exp(1.0)), 1e-15);
  EXPECT_NEAR(y.rate, 0.2 / std::exp(1.0), 1e-15);
  EXPECT_NEAR(y.acceleration, 0.0, 1e-14);
  EXPECT_NEAR(f.At(0.1).acceleration, 0.01 * 100.0 * 4.0, 1e-12);  // starts at Y w^2 g^2
  EXPECT_EQ(f.At(0.05).value, 0.0);
  EXPECT_NEAR(f.At(100.0).value, 0.01, 1e-15);
  for (double t : {0.13, 0.2, 0.5}) ExpectDerivativesMatch(f, t, 0.1, 4.0);
}

TEST(TimeFunction, RampedStep) {
  const StepFunction f(2.0, 1.0, 0.5, "s");
  EXPECT_EQ(f.At(0.9).value, 0.0);
  EXPECT_NEAR(f.At(1.25).value, 1.0, 1e-15);                   // half way up the half cosine
  EXPECT_NEAR(f.At(1.25).rate, 2.0 * kPi / (2 * 0.5), 1e-12);  // Y pi / (2 t_r)
  EXPECT_EQ(f.At(1.6).value, 2.0);
  ExpectDerivativesMatch(f, 1.1, 6.3, 40.0);
  EXPECT_EQ(StepFunction(3.0, 0.0, 0.0, "s").At(0.0).value, 3.0);
}

TEST(TimeFunction, SineAndSweeps) {
  const SineFunction s(0.5, 4.0, 0.3, 0.0, "s");
  EXPECT_NEAR(s.At(0.1).value, 0.5 * std::sin(2 * kPi * 0.4 + 0.3), 1e-15);
  ExpectDerivativesMatch(s, 0.1, 12.6, 316.0);
  // Linear sweep 2 -> 10 Hz over 4 s: phase 2 pi (f0 t + (f1 - f0) t^2 / (2 D)).
  const SweepFunction lin(SweepKind::kLinear, 1.0, 2.0, 10.0, 4.0, 0.0, "lin");
  const double t = 1.7, phase = 2 * kPi * (2.0 * t + 8.0 * t * t / 8.0);
  EXPECT_NEAR(lin.At(t).value, std::sin(phase), 1e-12);
  ExpectDerivativesMatch(lin, t, 63.0, 4000.0);
  // Exponential 2 -> 32 Hz over 4 s: f = 2 * 2^t, phase 2 pi (f - f0) / ln(f1/f0) * D.
  const SweepFunction ex(SweepKind::kExponential, 1.0, 2.0, 32.0, 4.0, 0.0, "exp");
  const double f_t = 2.0 * std::pow(2.0, t);
  EXPECT_NEAR(ex.At(t).value, std::sin(2 * kPi * (f_t - 2.0) * 4.0 / std::log(16.0)), 1e-11);
  EXPECT_NEAR(ex.At(t).rate, 2 * kPi * f_t * std::cos(2 * kPi * (f_t - 2.0) * 4.0 / std::log(16.0)),
              1e-9);
  ExpectDerivativesMatch(ex, t, 63.0, 4000.0);
  // After D the frequency stays f1 (here 32 Hz): the phase advances 2 pi f1 per second.
  EXPECT_NEAR(ex.At(5.0).value, std::sin(2 * kPi * 30.0 * 4.0 / std::log(16.0) + 2 * kPi * 32.0),
              1e-9);
}

TEST(TimeFunction, SampledSplineReproducesLineAndSine) {
  // The natural spline of samples on a straight line is that line (zero curvature everywhere).
  const SampledFunction line({0.0, 0.1, 0.35, 0.4, 1.0}, {1.0, 1.2, 1.7, 1.8, 3.0}, "line.csv");
  EXPECT_NEAR(line.At(0.6).value, 2.2, 1e-14);
  EXPECT_NEAR(line.At(0.6).rate, 2.0, 1e-12);
  EXPECT_NEAR(line.At(0.6).acceleration, 0.0, 1e-10);
  // sin(2 pi t) sampled at 200 points per period over [0, 1] (the natural end condition y'' = 0
  // holds for this sine): a cubic spline errs by at most (5/384) h^4 |y''''| = 1.3e-8 in value,
  // about h^3 |y''''| / 24 = 8e-6 in rate and h^2 |y''''| / 12 = 3e-3 in acceleration (of 39.5):
  // tolerances 2e-8, 3e-5 and 0.1.
  std::vector<double> t, y;
  for (int i = 0; i <= 200; ++i) {
    t.push_back(i / 200.0);
    y.push_back(std::sin(2 * kPi * i / 200.0));
  }
  const SampledFunction sine(t, y, "sine.csv");
  for (double x : {0.1234, 0.5001, 0.777}) {
    EXPECT_NEAR(sine.At(x).value, std::sin(2 * kPi * x), 2e-8);
    EXPECT_NEAR(sine.At(x).rate, 2 * kPi * std::cos(2 * kPi * x), 3e-5);
    EXPECT_NEAR(sine.At(x).acceleration, -4 * kPi * kPi * std::sin(2 * kPi * x), 0.1);
    ExpectDerivativesMatch(sine, x, 6.3, 40.0);
  }
  // Outside the samples the end value is held at rest.
  EXPECT_EQ(line.At(2.0).value, 3.0);
  EXPECT_EQ(line.At(2.0).rate, 0.0);
  EXPECT_EQ(line.At(-1.0).value, 1.0);
}

TEST(TimeFunction, BadInputNamesWhere) {
  try {
    SampledFunction({0.0, 0.2, 0.1}, {0.0, 1.0, 2.0}, "road.csv");
    FAIL() << "non-increasing sample times accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "road.csv");
  }
  EXPECT_THROW(SampledFunction({0.0}, {1.0}, "x"), InputError);
  EXPECT_THROW(StepFunction(1.0, 0.0, -1.0, "x"), InputError);
  EXPECT_THROW(RoundedStep(1.0, 0.0, 1.0, 0.0, "x"), InputError);
  EXPECT_THROW(SineFunction(1.0, -2.0, 0.0, 0.0, "x"), InputError);
  EXPECT_THROW(SweepFunction(SweepKind::kExponential, 1.0, 0.0, 10.0, 1.0, 0.0, "x"), InputError);
  EXPECT_THROW(SweepFunction(SweepKind::kLinear, 1.0, 1.0, 10.0, 0.0, 0.0, "x"), InputError);
}

}  // namespace model_time_function_test
}  // namespace nvh
