// HHT-alpha / Newmark integration of linear SDOF and 2-DOF systems against closed forms: damped
// free vibration, forced steady state, energy conservation, the trapezoidal rule's exact phase,
// observed order of convergence, HHT's high-frequency spectral radius; step halving and bad
// input.
#include "solve/time_integration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "core/constants.h"
#include "core/error.h"
#include "core/format.h"
#include "model/force_law.h"

namespace nvh {
namespace solve_time_integration_test {

// One free DOF "x" on ground: m x'' + c x' + k x = f(t).
TimeDomainModel Sdof(double m, double c, double k) {
  TimeDomainModel model;
  model.where = "sdof";
  model.dof_names = {"x"};
  model.mass = Eigen::MatrixXd::Constant(1, 1, m);
  model.damping = Eigen::MatrixXd::Constant(1, 1, c);
  model.stiffness = Eigen::MatrixXd::Constant(1, 1, k);
  model.free = {0};
  return model;
}

HhtSettings RunSettings(double alpha, double step, double end, double x0 = 0.0, double v0 = 0.0) {
  HhtSettings s;
  s.where = "test";
  s.alpha = alpha;
  s.step = step;
  s.end_time = end;
  s.initial_displacement = Eigen::VectorXd::Constant(1, x0);
  s.initial_velocity = Eigen::VectorXd::Constant(1, v0);
  return s;
}

// Damped free vibration from x0 at rest (zeta < 1): the closed form of any vibrations text.
struct FreeDamped {
  double wn = 2 * kPi * 10.0, zeta = 0.05, x0 = 1e-3;
  double Exact(double t) const {
    const double wd = wn * std::sqrt(1 - zeta * zeta);
    return x0 * std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t));
  }
  double MaxError(double alpha, double step, double end) const {
    const TimeHistory h =
        IntegrateHht(Sdof(1.0, 2 * zeta * wn, wn * wn), RunSettings(alpha, step, end, x0));
    double e = 0.0;
    for (size_t i = 0; i < h.time.size(); ++i)
      e = std::max(e, std::abs(h.displacement(0, static_cast<Eigen::Index>(i)) - Exact(h.time[i])));
    return e;
  }
};

TEST(HhtIntegration, DampedFreeVibrationMatchesClosedForm) {
  // 1000 steps per period: the trapezoidal rule's relative frequency error (w dt)^2 / 12 = 3.3e-6
  // gives a phase error of 2 pi * 5 * 3.3e-6 = 1e-4 rad after 5 periods, i.e. 1e-4 of x0:
  // tolerance 3e-4 x0.
  const FreeDamped sys;
  const double e = sys.MaxError(0.0, 0.1 / 1000, 0.5);
  RecordProperty("max_error_over_x0", Fmt(e / sys.x0, "%.3e"));
  EXPECT_LT(e, 3e-4 * sys.x0);
}

TEST(HhtIntegration, ForcedHarmonicSteadyState) {
  // m = 2 kg, k = 2 (2 pi 10)^2 N/m, zeta = 0.1, F = 50 sin(w t) at w = 0.8 w_n. Steady state
  // X sin(w t - phi), X = (F/k) / sqrt((1 - r^2)^2 + (2 zeta r)^2), tan phi = 2 zeta r / (1 - r^2).
  // After 4 s the transient has decayed by e^(-zeta w_n 4) = e^(-25): compare over the last
  // period. 400 steps per forcing period shift the discrete natural frequency by 2e-5: the
  // amplitude moves by ~3 x that (the slope of X(r) at r = 0.8): tolerance 1e-3 X.
  const double m = 2.0, wn = 2 * kPi * 10.0, k = m * wn * wn, zeta = 0.1, f0 = 50.0;
  const double w = 0.8 * wn, r = 0.8;
  TimeDomainModel model = Sdof(m, 2 * zeta * wn * m, k);
  model.forces.push_back({0, std::make_shared<SineFunction>(f0, w / (2 * kPi), 0.0, 0.0, "f")});
  const double period = 2 * kPi / w;
  const TimeHistory h = IntegrateHht(model, RunSettings(0.0, period / 400, 4.0 + period));
  const double amp = f0 / k / std::hypot(1 - r * r, 2 * zeta * r);
  const double phi = std::atan2(2 * zeta * r, 1 - r * r);
  double e = 0.0;
  for (size_t i = 0; i < h.time.size(); ++i)
    if (h.time[i] >= 4.0)
      e = std::max(e, std::abs(h.displacement(0, static_cast<Eigen::Index>(i)) -
                               amp * std::sin(w * h.time[i] - phi)));
  RecordProperty("max_error_over_amplitude", Fmt(e / amp, "%.3e"));
  EXPECT_LT(e, 1e-3 * amp);
}

TEST(HhtIntegration, UndampedEnergyConservedOver1e4StepsAtAlphaZero) {
  // Two masses on three springs, one of them a ForceElement (a linear polynomial law), 20 steps
  // per period of the higher mode, 1e4 steps. The trapezoidal rule conserves the energy
  // (1/2) v^T M v + (1/2) u^T K u of a linear undamped system exactly; what remains is round-off,
  // ~1e-16 per step, growing like a random walk (1e-14 after 1e4 steps): tolerance 1e-12.
  TimeDomainModel model;
  model.where = "two_masses";
  model.dof_names = {"x1", "x2"};
  model.mass = Eigen::Vector2d(3.0, 1.0).asDiagonal();
  const double k1 = 4e4, k2 = 1e4, k3 = 2e4;
  model.stiffness = Eigen::MatrixXd(2, 2);
  model.stiffness << k1 + k2, -k2, -k2, k2;  // k1 to ground, k2 between; k3 as an element
  model.damping = Eigen::MatrixXd::Zero(2, 2);
  model.free = {0, 1};
  auto law = std::make_shared<PolynomialLaw>(std::array<double, 4>{0.0, k3, 0.0, 0.0}, "k3");
  model.elements.push_back(
      {"k3", Eigen::Vector2d(0.0, 1.0), std::make_shared<ElasticDashpotElement>(law, 0.0, "k3")});
  Eigen::MatrixXd k_all = model.stiffness;
  k_all(1, 1) += k3;
  HhtSettings s;
  s.where = "energy";
  // Modes: w^2 = eigenvalues of M^-1 K = 14514 and 32152 rad^2/s^2; 20 steps of the fast period.
  s.step = 2 * kPi / std::sqrt(32152.0) / 20;
  s.end_time = 1e4 * s.step;
  s.initial_displacement = Eigen::Vector2d(1e-3, -2e-3);
  s.initial_velocity = Eigen::Vector2d(0.05, 0.0);
  const TimeHistory h = IntegrateHht(model, s);
  ASSERT_EQ(h.steps, 10000);
  auto energy = [&](Eigen::Index j) {
    const Eigen::VectorXd u = h.displacement.col(j), v = h.velocity.col(j);
    return 0.5 * v.dot(model.mass * v) + 0.5 * u.dot(k_all * u);
  };
  const double e0 = energy(0);
  double worst = 0.0;
  for (Eigen::Index j = 0; j < h.displacement.cols(); ++j)
    worst = std::max(worst, std::abs(energy(j) - e0) / e0);
  RecordProperty("max_relative_energy_change", Fmt(worst, "%.3e"));
  EXPECT_LT(worst, 1e-12);
}

TEST(HhtIntegration, TrapezoidalPhaseIsExact) {
  // Undamped x'' + w^2 x = 0 from x0 = 1 at rest: the trapezoidal rule maps the state by a Cayley
  // transform, so x_n = cos(n W) exactly with tan(W / 2) = w dt / 2 (the period error of Newmark
  // average acceleration, T_num / T = (w dt / 2) / atan(w dt / 2)). At w dt = 1 over 500 steps.
  const double w = 50.0, dt = 1.0 / w;
  const TimeHistory h = IntegrateHht(Sdof(1.0, 0.0, w * w), RunSettings(0.0, dt, 500 * dt, 1.0));
  const double big_w = 2 * std::atan(0.5);
  for (Eigen::Index n = 0; n < h.displacement.cols(); ++n)
    ASSERT_NEAR(h.displacement(0, n), std::cos(static_cast<double>(n) * big_w), 1e-11) << n;
}

TEST(HhtIntegration, SecondOrderConvergence) {
  // Observed order log2(e(dt) / e(dt/2)) from 50, 100 and 200 steps per period over 5 periods of
  // the damped free vibration: ~2 for every alpha in [-1/3, 0] (Hilber, Hughes and Taylor 1977).
  // Tolerance 0.1 on the order: the next error term is two orders higher.
  const FreeDamped sys;
  for (double alpha : {0.0, -0.1}) {
    const double e1 = sys.MaxError(alpha, 0.1 / 50, 0.5), e2 = sys.MaxError(alpha, 0.1 / 100, 0.5),
                 e3 = sys.MaxError(alpha, 0.1 / 200, 0.5);
    const double p1 = std::log2(e1 / e2), p2 = std::log2(e2 / e3);
    RecordProperty("order_alpha_" + Fmt(alpha), Fmt(p1, "%.5f") + " " + Fmt(p2, "%.5f"));
    EXPECT_NEAR(p1, 2.0, 0.1) << "alpha " << alpha << " errors " << e1 << " " << e2;
    EXPECT_NEAR(p2, 2.0, 0.1) << "alpha " << alpha << " errors " << e2 << " " << e3;
  }
}

TEST(HhtIntegration, HighFrequencySpectralRadiusAtAlphaMinus03) {
  // As w dt -> infinity the principal roots of HHT-alpha have modulus (1 + alpha) / (1 - alpha)
  // (Hilber, Hughes and Taylor 1977; Chung and Hulbert 1993 give it as (1 - a_f) / (1 + a_f) with
  // a_f = -alpha): 0.7 / 1.3 = 0.53846 at alpha = -0.3. With w dt = 1e3 the modulus differs from
  // its limit by 3e-4 (relative): tolerance 1e-3. The radius rho of a complex pair shows in
  // D_n = x_n+1^2 - x_n x_n+2, which scales as rho^(2n); the spurious third root (0.43) has died
  // out by n = 40 (to (0.43/0.54)^40 = 1e-4).
  const double dt = 1e-3, w = 1e3 / dt;
  const TimeHistory h = IntegrateHht(Sdof(1.0, 0.0, w * w), RunSettings(-0.3, dt, 70 * dt, 1.0));
  auto d = [&](Eigen::Index n) {
    const auto& x = h.displacement;
    return x(0, n + 1) * x(0, n + 1) - x(0, n) * x(0, n + 2);
  };
  const double rho = std::pow(d(60) / d(40), 1.0 / 40.0);
  RecordProperty("spectral_radius", Fmt(rho, "%.6f"));
  EXPECT_NEAR(rho, 0.7 / 1.3, 1e-3 * 0.7 / 1.3);
}

// A linear spring that fails (non-finite force) for steps longer than `max_dt`: a fake at the
// seam that makes the integrator halve its step.
class StepLimitedSpring final : public ForceElement {
 public:
  StepLimitedSpring(double k, double max_dt) : k_(k), max_dt_(max_dt) {}
  ElementForce Evaluate(double x, double, double dt) const override {
    if (dt > max_dt_) return {NAN, k_, 0.0};
    return {k_ * x, k_, 0.0};
  }
  std::unique_ptr<ForceElement> Clone() const override {
    return std::make_unique<StepLimitedSpring>(*this);
  }

 private:
  double k_, max_dt_;
};

TEST(HhtIntegration, HalvesTheStepWhenNewtonFails) {
  // The spring refuses steps over dt/3: each nominal step is cut to dt/4, doubled after 4
  // accepted steps, rejected again. The motion is still the closed form (tolerance as in the
  // damped test, with 4000 accepted steps per period or more).
  const FreeDamped sys;
  const double dt = 0.1 / 1000;
  TimeDomainModel model = Sdof(1.0, 2 * sys.zeta * sys.wn, 0.0);
  model.elements.push_back({"k", Eigen::VectorXd::Ones(1),
                            std::make_shared<StepLimitedSpring>(sys.wn * sys.wn, dt / 3)});
  const TimeHistory h = IntegrateHht(model, RunSettings(0.0, dt, 0.05, sys.x0));
  EXPECT_GT(h.rejected_steps, 0);
  EXPECT_DOUBLE_EQ(h.smallest_step, dt / 4);
  EXPECT_NEAR(h.time.back(), 0.05, 1e-12);
  for (size_t i = 0; i < h.time.size(); ++i)
    ASSERT_NEAR(h.displacement(0, static_cast<Eigen::Index>(i)), sys.Exact(h.time[i]),
                3e-4 * sys.x0);
  ASSERT_EQ(h.element_force.cols(), static_cast<Eigen::Index>(h.time.size()));
  EXPECT_NEAR(h.element_force(0, 7), sys.wn * sys.wn * h.displacement(0, 7), 1e-9);
  // A spring that never converges ends in SolveError naming the model.
  model.elements[0].prototype = std::make_shared<StepLimitedSpring>(1.0, 0.0);
  try {
    IntegrateHht(model, RunSettings(0.0, dt, 0.05, sys.x0));
    FAIL() << "no SolveError";
  } catch (const SolveError& e) {
    EXPECT_NE(std::string(e.what()).find("sdof"), std::string::npos) << e.what();
  }
}

TEST(HhtIntegration, RejectsBadSettings) {
  const TimeDomainModel model = Sdof(1.0, 0.0, 1.0);
  for (double alpha : {0.1, -0.34, std::nan("")}) {
    try {
      IntegrateHht(model, RunSettings(alpha, 1e-3, 1.0));
      FAIL() << "alpha " << alpha << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), "test");
      EXPECT_NE(std::string(e.what()).find("[-1/3, 0]"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(IntegrateHht(model, RunSettings(-0.3333333333, 1e-2, 0.1)));
  for (double dt : {0.0, -1e-3, std::numeric_limits<double>::infinity()}) {
    try {
      IntegrateHht(model, RunSettings(0.0, dt, 1.0));
      FAIL() << "dt " << dt << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("time step"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(IntegrateHht(model, RunSettings(0.0, 1e-3, 0.0)), InputError);  // end before start
  TimeDomainModel massless = Sdof(0.0, 0.0, 1.0);
  EXPECT_THROW(IntegrateHht(massless, RunSettings(0.0, 1e-3, 1.0)), InputError);
  TimeDomainModel wrong = model;
  wrong.forces.push_back({3, std::make_shared<StepFunction>(1.0, 0.0, 0.0, "f")});
  EXPECT_THROW(IntegrateHht(wrong, RunSettings(0.0, 1e-3, 1.0)), InputError);
}

}  // namespace solve_time_integration_test
}  // namespace nvh
