// Lumped models in the time domain: the undamped free Duffing oscillator's period against the
// exact elliptic-integral value (and harmonic balance where the nonlinearity is mild), a
// base-excited 2-DOF model's steady state against the frequency-domain direct solve, and the
// builder's rules (laws become elements, hysteresis needs a stand-in).
#include "solve/lumped_time_model.h"
#include "solve/test_lumped_models.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "core/constants.h"
#include "core/error.h"
#include "core/format.h"
#include "model/force_law.h"
#include "solve/lumped_modes.h"

namespace nvh {
namespace solve_lumped_time_model_test {

// K(m) = pi / (2 AGM(1, sqrt(1 - m))), m the parameter (K(m) = int_0^pi/2 (1 - m sin^2)^-1/2).
double EllipticK(double m) {
  double a = 1.0, b = std::sqrt(1.0 - m);
  for (int i = 0; i < 40 && std::abs(a - b) > 1e-16 * a; ++i) {
    const double next = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = next;
  }
  return kPi / (2.0 * a);
}

// x'' + w0^2 (x + eps x^3) = 0 from x = A at rest. Energy: x'^2 = w0^2 (A^2 - x^2)
// [1 + eps (A^2 + x^2) / 2]; with x = A cos(theta), T = 4/w0 int_0^pi/2 dtheta /
// sqrt(1 + eps A^2 - (eps A^2 / 2) sin^2 theta) = 4 K(m) / (w0 sqrt(1 + eps A^2)),
// m = eps A^2 / (2 (1 + eps A^2)).
double DuffingPeriod(double w0, double eps_a2) {
  return 4.0 * EllipticK(eps_a2 / (2.0 * (1.0 + eps_a2))) / (w0 * std::sqrt(1.0 + eps_a2));
}

LumpedModel DuffingModel(double mass, double k, double eps) {
  LumpedModel m;
  m.where = "duffing";
  m.dofs = {{"x", DofKind::kTranslation, mass}};
  LumpedSpring s;
  s.name = "cubic";
  s.a = {"x", "", 0.0};
  s.stiffness = k;
  s.law = std::make_shared<CubicLaw>(k, eps, "cubic");
  m.springs = {s};
  return m;
}

// Mean period from upward zero crossings, each located by the cubic Hermite through the step's
// end displacements and velocities (error O(dt^4), far below the integrator's O(dt^2)).
double MeasuredPeriod(const TimeHistory& h) {
  std::vector<double> crossings;
  for (Eigen::Index j = 0; j + 1 < h.displacement.cols(); ++j) {
    const double x0 = h.displacement(0, j), x1 = h.displacement(0, j + 1);
    if (!(x0 < 0.0 && x1 >= 0.0)) continue;
    const double t0 = h.time[static_cast<size_t>(j)], dt = h.time[static_cast<size_t>(j) + 1] - t0;
    const double v0 = h.velocity(0, j) * dt, v1 = h.velocity(0, j + 1) * dt;
    double s = x0 / (x0 - x1);  // Newton on the Hermite cubic from the linear guess
    for (int it = 0; it < 8; ++it) {
      const double s2 = s * s, s3 = s2 * s;
      const double p = (2 * s3 - 3 * s2 + 1) * x0 + (s3 - 2 * s2 + s) * v0 +
                       (3 * s2 - 2 * s3) * x1 + (s3 - s2) * v1;
      const double dp =
          (6 * s2 - 6 * s) * (x0 - x1) + (3 * s2 - 4 * s + 1) * v0 + (3 * s2 - 2 * s) * v1;
      s -= p / dp;
    }
    crossings.push_back(t0 + s * dt);
  }
  EXPECT_GE(crossings.size(), 3u);
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

double IntegratedDuffingPeriod(double eps_a2, double* exact) {
  const double mass = 2.0, w0 = 2 * kPi * 5.0, amplitude = 0.01;
  const double eps = eps_a2 / (amplitude * amplitude);
  *exact = DuffingPeriod(w0, eps_a2);
  const AssembledLumped a = AssembleLumped(DuffingModel(mass, mass * w0 * w0, eps));
  const TimeDomainModel model = BuildLumpedTimeModel(a, "duffing", {});
  EXPECT_EQ(model.elements.size(), 1u);
  HhtSettings s;
  s.where = "duffing";
  s.step = *exact / 4000;
  s.end_time = 10.3 * *exact;
  s.initial_displacement = Eigen::VectorXd::Constant(1, amplitude);
  return MeasuredPeriod(IntegrateHht(model, s));
}

TEST(LumpedTimeModel, DuffingPeriodAgainstEllipticIntegral) {
  // 4000 steps per period: the trapezoidal rule's phase error (w dt)^2 / 12 is below 1e-6 even
  // for the largest tangent frequency w0 sqrt(1 + 3 eps A^2) at eps A^2 = 10 (dt w = 3e-3):
  // tolerance 1e-5 relative.
  for (double eps_a2 : {0.01, 10.0}) {
    double exact = 0.0;
    const double measured = IntegratedDuffingPeriod(eps_a2, &exact);
    RecordProperty("period_error_eps_a2_" + Fmt(eps_a2), Fmt(measured / exact - 1.0, "%.3e"));
    EXPECT_NEAR(measured / exact, 1.0, 1e-5) << "eps A^2 = " << eps_a2;
    // Harmonic balance, w^2 = w0^2 (1 + 3/4 eps A^2), is good to O((eps A^2)^2): its period
    // differs from the exact one by (3/256)(eps A^2)^2 = 1.2e-6 at eps A^2 = 0.01 (tolerance
    // 1e-5 as above), by about 1% at eps A^2 = 10, where it does not apply.
    const double w0 = 2 * kPi * 5.0, hb = 2 * kPi / (w0 * std::sqrt(1.0 + 0.75 * eps_a2));
    if (eps_a2 < 0.1) {
      EXPECT_NEAR(measured / hb, 1.0, 1e-5);
    } else {
      EXPECT_GT(std::abs(exact / hb - 1.0), 5e-3);
    }
  }
}

// base (enforced) --k1, c1-- x1 (m1) --k2, c2-- x2 (m2), the base moving Y sin(w t).
LumpedModel BaseExcited() {
  LumpedModel m = test::BaseExcitedTwoDof();
  m.where = "quarter_car";
  return m;
}

TEST(LumpedTimeModel, BaseExcitedSteadyStateMatchesDirectResponse) {
  // The base motion's velocity enters through the dashpot c1 and its displacement through k1.
  // C = 1.5e-3 K: modes at 8.9 and 18.1 Hz (w^2 = 3101 and 12899 rad^2/s^2 from M^-1 K) with
  // damping ratios 1.5e-3 w / 2 = 0.042 and 0.085. After 10 s the slower transient has decayed
  // by e^(-0.042 * 55.7 * 10) = 1e-10. 400 steps per period of the 11 Hz excitation shift the
  // discrete frequencies by (w dt)^2 / 12 = 2e-5; near the modes the amplitude moves by a few
  // times that: tolerance 1e-3 of |U| on each free DOF's complex amplitude, fitted over the last
  // 10 periods.
  const AssembledLumped a = AssembleLumped(BaseExcited());
  const double f = 11.0, w = 2 * kPi * f, y = 1e-3;
  const TimeDomainModel model = BuildLumpedTimeModel(
      a, "quarter_car", {{"road", std::make_shared<SineFunction>(y, f, 0.0, 0.0, "road")}});
  ASSERT_TRUE(model.elements.empty());
  HhtSettings s;
  s.where = "quarter_car";
  s.step = 1.0 / f / 400;
  s.end_time = 10.0;
  const TimeHistory h = IntegrateHht(model, s);
  // Y sin(w t) = Re(-i Y e^(i w t)): the frequency-domain amplitude of the base is -i Y.
  ExcitationAmplitudes amps(1);
  amps[0] = std::complex<double>(0.0, -y);
  const Eigen::VectorXcd u = LumpedDirectResponse(a, amps, w);
  for (Eigen::Index d = 0; d < 2; ++d) {
    // Least squares of x(t) = p cos(w t) + q sin(w t) over the last 10 periods: U = p - i q.
    double cc = 0, ss = 0, cs = 0, xc = 0, xs = 0;
    for (size_t j = 0; j < h.time.size(); ++j) {
      if (h.time[j] < 10.0 - 10.0 / f) continue;
      const double c = std::cos(w * h.time[j]), sn = std::sin(w * h.time[j]);
      const double x = h.displacement(d, static_cast<Eigen::Index>(j));
      cc += c * c, ss += sn * sn, cs += c * sn, xc += x * c, xs += x * sn;
    }
    const double det = cc * ss - cs * cs;
    const double p = (xc * ss - xs * cs) / det, q = (xs * cc - xc * cs) / det;
    const std::complex<double> fitted(p, -q);
    RecordProperty(
        "relative_error_" + a.dof_names[static_cast<size_t>(a.free[static_cast<size_t>(d)])],
        Fmt(std::abs(fitted - u[d]) / std::abs(u[d]), "%.3e"));
    EXPECT_LT(std::abs(fitted - u[d]), 1e-3 * std::abs(u[d]))
        << "DOF " << d << " fitted " << fitted << " direct " << u[d];
  }
}

TEST(LumpedTimeModel, HystereticSpringNeedsAStandIn) {
  LumpedModel m = BaseExcited();
  m.springs[1].loss_factor = 0.1;
  const AssembledLumped a = AssembleLumped(m);
  try {
    BuildLumpedTimeModel(a, "quarter_car", {});
    FAIL() << "hysteretic spring accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "quarter_car:springs.k2");
    EXPECT_NE(std::string(e.what()).find("stand-in"), std::string::npos) << e.what();
  }
  int calls = 0;
  const TimeDomainStandIn stand_in = [&](const AssembledSpring& s) -> ForceElementPtr {
    ++calls;
    if (s.loss_factor == 0.0) return nullptr;
    return std::make_unique<ElasticDashpotElement>(
        std::make_shared<CubicLaw>(s.stiffness, 0.0, "k"), 50.0, s.name);
  };
  const TimeDomainModel model = BuildLumpedTimeModel(a, "quarter_car", {}, stand_in);
  EXPECT_EQ(calls, 2);
  ASSERT_EQ(model.elements.size(), 1u);
  EXPECT_EQ(model.elements[0].name, "k2");
  EXPECT_DOUBLE_EQ(model.stiffness(1, 1), 4e4);  // k1 only; k2 is the element
  EXPECT_THROW(BuildLumpedTimeModel(a, "quarter_car", {{"nowhere", nullptr}}, stand_in),
               InputError);
}

TEST(LumpedTimeModel, LawMustMatchTheLinearStiffness) {
  LumpedModel m = DuffingModel(1.0, 1e4, 100.0);
  m.springs[0].stiffness = 2e4;  // the law's tangent at 0 is 1e4
  EXPECT_THROW(AssembleLumped(m), InputError);
}

}  // namespace solve_lumped_time_model_test
}  // namespace nvh
