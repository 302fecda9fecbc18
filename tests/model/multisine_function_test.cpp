// The multisine input history: its value against the defining sum, its derivatives against
// central differences, the start and the fade, and bad input.
#include "model/multisine_function.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/constants.h"
#include "core/error.h"

namespace nvh {
namespace model_multisine_function_test {

const std::vector<MultisineLine> kLines{{3.0, 0.02, 0.4}, {17.5, 0.005, 2.0}, {0.0, 0.001, 0.0}};

// Central differences of value and rate (h = 1e-6 s; truncation h^2 w^3 A / 6 ~ 1e-10 and
// round-off eps |y| / h ~ 1e-11 of the scales used here, so 1e-7 of the scale).
void ExpectDerivativesMatch(const TimeFunction& f, double t, double rate_scale,
                            double acceleration_scale) {
  const double h = 1e-6;
  const TimeValue p = f.At(t + h), m = f.At(t - h), c = f.At(t);
  EXPECT_NEAR(c.rate, (p.value - m.value) / (2 * h), 1e-7 * rate_scale) << "t = " << t;
  EXPECT_NEAR(c.acceleration, (p.rate - m.rate) / (2 * h), 1e-7 * acceleration_scale)
      << "t = " << t;
}

TEST(MultisineFunction, ValueIsTheSumOfTheLinesAfterTheStart) {
  const MultisineFunction f(kLines, 0.5, 0.0, "track");
  for (double t : {0.5, 0.61, 1.3, 250.0}) {
    const double tau = t - 0.5;
    double y = 0.0;
    for (const auto& l : kLines)
      y += l.amplitude * std::cos(2 * kPi * l.frequency_hz * tau + l.phase_rad);
    // Rounding of the argument: 2 pi f tau reaches 3e4 rad at 250 s, eps 3e4 ~ 1e-11 rad, times A.
    EXPECT_NEAR(f.At(t).value, y, 1e-12) << t;
  }
  const TimeValue before = f.At(0.49);
  EXPECT_EQ(before.value, 0.0);
  EXPECT_EQ(before.rate, 0.0);
  EXPECT_EQ(before.acceleration, 0.0);
}

TEST(MultisineFunction, DerivativesMatchCentralDifferences) {
  const MultisineFunction f(kLines, 0.0, 0.0, "track");
  const double w = 2 * kPi * 17.5;  // the top line sets the scales
  for (double t : {0.01, 0.2, 3.7}) ExpectDerivativesMatch(f, t, 0.03 * w, 0.03 * w * w);
}

TEST(MultisineFunction, FadeStartsAtRestAndJoinsTheSum) {
  const double t0 = 0.1, tf = 0.4;
  const MultisineFunction faded(kLines, t0, tf, "track"), plain(kLines, t0, 0.0, "track");
  const TimeValue start = faded.At(t0);
  EXPECT_EQ(start.value, 0.0);
  EXPECT_EQ(start.rate, 0.0);
  // w''(0) y(t0) = pi^2 / (2 tf^2) y(t0), the header's statement.
  EXPECT_NEAR(start.acceleration, kPi * kPi / (2 * tf * tf) * plain.At(t0).value, 1e-12);
  // After the fade the two agree exactly; within it, derivatives are the product rule's.
  const TimeValue a = faded.At(t0 + tf + 0.01), b = plain.At(t0 + tf + 0.01);
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.acceleration, b.acceleration);
  const double w = 2 * kPi * 17.5;
  for (double t : {0.15, 0.3, 0.45}) ExpectDerivativesMatch(faded, t, 0.03 * w, 0.03 * w * w);
  // Value and rate continuous at the fade's end (w' = 0 there): the jump over 2e-9 s is that of
  // the derivative times 2e-9.
  const TimeValue left = faded.At(t0 + tf - 1e-9), right = faded.At(t0 + tf + 1e-9);
  EXPECT_NEAR(left.value, right.value, 2e-9 * 0.03 * w);
  EXPECT_NEAR(left.rate, right.rate, 2e-9 * 0.03 * w * w * 3);
}

TEST(MultisineFunction, NoLinesIsZero) {
  const MultisineFunction f({}, 0.0, 0.0, "none");
  EXPECT_EQ(f.At(1.0).value, 0.0);
}

TEST(MultisineFunction, BadInputThrowsInputError) {
  EXPECT_THROW(MultisineFunction({{-1.0, 1.0, 0.0}}, 0.0, 0.0, "x"), InputError);
  EXPECT_THROW(MultisineFunction({{NAN, 1.0, 0.0}}, 0.0, 0.0, "x"), InputError);
  EXPECT_THROW(MultisineFunction({{1.0, INFINITY, 0.0}}, 0.0, 0.0, "x"), InputError);
  EXPECT_THROW(MultisineFunction({{1.0, 1.0, NAN}}, 0.0, 0.0, "x"), InputError);
  EXPECT_THROW(MultisineFunction(kLines, NAN, 0.0, "x"), InputError);
  EXPECT_THROW(MultisineFunction(kLines, 0.0, -1.0, "x"), InputError);
}

}  // namespace model_multisine_function_test
}  // namespace nvh
