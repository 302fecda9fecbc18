// Force-deflection laws: tangents against central differences, the tabulated curve against the
// polynomial it samples, Fritsch-Carlson monotonicity, and bad input.
#include "model/force_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.h"

namespace nvh {
namespace model_force_law_test {

// Central difference (F(x + h) - F(x - h)) / 2h: truncation h^2 F'''/6, round-off eps |F| / h.
double CentralDifference(const ForceLaw& law, double x, double h) {
  return (law.Evaluate(x + h).force - law.Evaluate(x - h).force) / (2.0 * h);
}

// Checks dF/dx at points inside intervals, at knots' neighbourhoods and outside a table. With
// h = 1e-7 m on forces of ~1e3 N the difference is good to ~1e-6 relative (truncation ~1e-12,
// round-off ~1e-16 * 1e3 / 1e-7 = 1e-6 N/m on tangents of ~1e5 N/m): tolerance 1e-5 relative.
void ExpectTangentMatches(const ForceLaw& law, const std::vector<double>& xs) {
  for (double x : xs) {
    const double fd = CentralDifference(law, x, 1e-7);
    const double t = law.Evaluate(x).tangent;
    EXPECT_NEAR(t, fd, 1e-5 * std::max(1.0, std::abs(fd))) << "at x = " << x;
  }
}

const std::vector<double> kPoints = {-0.0237, -0.011, -0.0004, 0.0, 0.0031, 0.0123, 0.0199, 0.031};

TEST(ForceLaw, PolynomialValueAndTangent) {
  // [traction-rod] eq. 1 form: a0 + a1 x + a2 x^2 + a3 x^3.
  const PolynomialLaw law({12.0, 2e5, -3e6, 4e9}, "p");
  const double x = 0.01;
  EXPECT_DOUBLE_EQ(law.Evaluate(x).force, 12.0 + 2e3 - 300.0 + 4e3);
  EXPECT_DOUBLE_EQ(law.Evaluate(x).tangent, 2e5 - 6e4 + 1.2e6);
  EXPECT_DOUBLE_EQ(law.TangentAtZero(), 2e5);
  ExpectTangentMatches(law, kPoints);
}

TEST(ForceLaw, CubicValueAndTangent) {
  // [rail-suspension-2dof]: F = k x + alpha k x^3; at x = 0.02 m, k = 1e5, alpha = 500:
  // F = 2000 + 500 * 1e5 * 8e-6 = 2400 N, dF/dx = 1e5 (1 + 3 * 500 * 4e-4) = 1.6e5 N/m.
  const CubicLaw law(1e5, 500.0, "c");
  EXPECT_NEAR(law.Evaluate(0.02).force, 2400.0, 1e-9);
  EXPECT_NEAR(law.Evaluate(0.02).tangent, 1.6e5, 1e-6);
  EXPECT_NEAR(law.Evaluate(-0.02).force, -2400.0, 1e-9);  // odd law
  ExpectTangentMatches(law, kPoints);
  ExpectTangentMatches(CubicLaw(1e5, -300.0, "softening"), kPoints);
}

// F(x) = 1e5 x + 5e7 x^3 (a hardening spring) sampled every 1 mm over +-25 mm.
std::vector<double> Grid() {
  std::vector<double> x;
  for (int i = -25; i <= 25; ++i) x.push_back(1e-3 * i);
  return x;
}
double Hardening(double x) {
  return 1e5 * x + 5e7 * x * x * x;
}

TEST(ForceLaw, TableReproducesPolynomialSamples) {
  std::vector<double> x = Grid(), f;
  for (double xi : x) f.push_back(Hardening(xi));
  const TabulatedForceLaw law(x, f, "curve.csv");
  // Knots exactly.
  for (size_t i = 0; i < x.size(); ++i) EXPECT_DOUBLE_EQ(law.Evaluate(x[i]).force, f[i]);
  // Between knots: the three-point slopes err by h^2 F'''/6 = 1e-6 * 3e8 / 6 = 50 N/m (5e-4 of
  // k), the Hermite cubic adds h^4 F''''/384 = 0 here, so the value errs by at most about
  // h * 50 N/m * 4/27 (largest Hermite slope basis) = 7.4e-3 N; beside the ends (one-sided
  // slopes, error h^2 F'''/3 = 100 N/m) up to h (100 + 50) 4/27 = 0.022 N: tolerance 0.03 N
  // against forces up to 3281 N (1e-5 relative).
  // Tangents err by at most about the two end slopes' errors: 150 N/m (tolerance 200) of 1e5..1e6.
  for (double xm = -0.0245; xm < 0.025; xm += 1e-3) {
    EXPECT_NEAR(law.Evaluate(xm).force, Hardening(xm), 0.03) << xm;
    EXPECT_NEAR(law.Evaluate(xm).tangent, 1e5 + 1.5e8 * xm * xm, 200.0) << xm;
  }
  ExpectTangentMatches(law, kPoints);
  // Linear extrapolation with the end tangent: continuous force and tangent at the last knot.
  const LawForce end = law.Evaluate(0.025);
  EXPECT_DOUBLE_EQ(law.Evaluate(0.035).force, end.force + 0.01 * end.tangent);
  EXPECT_DOUBLE_EQ(law.Evaluate(0.035).tangent, end.tangent);
}

TEST(ForceLaw, TableStaysMonotoneAtAKnee) {
  // A bump stop: flat, then a sudden rise. An unlimited cubic spline overshoots below 0 and
  // above 1000 N here; Fritsch-Carlson limits keep the curve within the data and non-decreasing.
  const TabulatedForceLaw law({0.0, 0.01, 0.02, 0.021, 0.03}, {0.0, 0.0, 0.0, 1000.0, 1000.0},
                              "stop.csv");
  double previous = -1.0;
  for (double x = 0.0; x <= 0.03; x += 1e-5) {
    const LawForce f = law.Evaluate(x);
    EXPECT_GE(f.force, previous - 1e-9) << x;
    EXPECT_GE(f.force, -1e-9);
    EXPECT_LE(f.force, 1000.0 + 1e-9);
    EXPECT_GE(f.tangent, -1e-9);
    previous = f.force;
  }
}

TEST(ForceLaw, BadInputNamesWhere) {
  try {
    TabulatedForceLaw({0.0, 0.01, 0.01}, {0.0, 1.0, 2.0}, "mount.csv");
    FAIL() << "non-increasing deflections accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "mount.csv");
    EXPECT_NE(std::string(e.what()).find("strictly increasing"), std::string::npos) << e.what();
  }
  EXPECT_THROW(TabulatedForceLaw({0.0}, {0.0}, "t"), InputError);
  EXPECT_THROW(TabulatedForceLaw({0.0, 1.0}, {0.0}, "t"), InputError);
  EXPECT_THROW(TabulatedForceLaw({0.0, NAN}, {0.0, 1.0}, "t"), InputError);
  EXPECT_THROW(CubicLaw(0.0, 1.0, "c"), InputError);
  EXPECT_THROW(CubicLaw(1e5, INFINITY, "c"), InputError);
  EXPECT_THROW(PolynomialLaw({0.0, 1.0, NAN, 0.0}, "p"), InputError);
  EXPECT_THROW(ElasticDashpotElement(nullptr, 1.0, "e"), InputError);
  EXPECT_THROW(ElasticDashpotElement(std::make_shared<CubicLaw>(1e5, 0.0, "c"), -1.0, "e"),
               InputError);
}

TEST(ForceLaw, ElasticDashpotAddsViscousForce) {
  const ElasticDashpotElement e(std::make_shared<CubicLaw>(1e5, 500.0, "c"), 300.0, "e");
  const ElementForce f = e.Evaluate(0.02, -0.5, 1e-3);
  EXPECT_NEAR(f.force, 2400.0 - 150.0, 1e-9);
  EXPECT_NEAR(f.d_stretch, 1.6e5, 1e-6);
  EXPECT_EQ(f.d_rate, 300.0);
  const auto copy = e.Clone();
  EXPECT_EQ(copy->Evaluate(0.02, -0.5, 1e-3).force, f.force);
}

}  // namespace model_force_law_test
}  // namespace nvh
