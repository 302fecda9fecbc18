// Validation of analysis `quarter_vehicle` ([rail-suspension-2dof], seed 004) three ways: the
// paper's printed numbers (with its own rounding as the tolerance), the closed forms of the 2-DOF
// system (the quadratic in w^2, a 2x2 complex solve by Cramer's rule), and limits (low and high
// frequency, the undamped high-frequency asymptote).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "analysis/quarter_vehicle.h"
#include "core/constants.h"
#include "core/error.h"

namespace nvh {
namespace analysis_quarter_vehicle_test {

using cd = std::complex<double>;

// Table 1 assembled as docs/quarter_vehicle.md argues (and scenarios/quarter_vehicle.toml).
QuarterVehicleSettings Seed004() {
  QuarterVehicleSettings s;
  s.where = "test";
  s.bogie_mass = 10000;
  s.body_mass = 15000;
  s.primary_stiffness = 4 * 868e3 + 2 * (470e3 + 144e3);
  s.secondary_stiffness = 2 * 612e3;
  s.primary_damping = 2 * 50000;
  s.secondary_damping = 110000;
  return s;
}

// x / y of bogie and body: [[k1 + k2 + iw(c1 + c2) - w^2 m1, -(k2 + iw c2)], [-(k2 + iw c2),
// k2 + iw c2 - w^2 m2]] x = [k1 + iw c1, 0] y, solved by Cramer's rule.
std::pair<cd, cd> ClosedForm(const QuarterVehicleSettings& s, double f) {
  const double w = 2 * kPi * f;
  const cd z1(s.primary_stiffness, w * s.primary_damping);
  const cd z2(s.secondary_stiffness, w * s.secondary_damping);
  const cd a11 = z1 + z2 - w * w * s.bogie_mass, a12 = -z2, a22 = z2 - w * w * s.body_mass;
  const cd det = a11 * a22 - a12 * a12;
  return {z1 * a22 / det, -a12 * z1 / det};
}

TEST(QuarterVehicle, AssemblyFromTable1ReproducesThePapersModesAndDampingRatios) {
  const QuarterVehicleResult r = RunQuarterVehicle(Seed004());
  ASSERT_EQ(r.modes.size(), 2u);
  // Sec. II a prints w_n1 = 7.92 and w_n2 = 24.72 rad/s, (q1/q2) = 0.231 and -6.49, sec. II c
  // zeta1 = 0.2306 and zeta2 = 0.406: tolerances are half a unit of the last printed digit.
  EXPECT_NEAR(2 * kPi * r.modes[0].frequency_hz, 7.92, 0.005);
  EXPECT_NEAR(2 * kPi * r.modes[1].frequency_hz, 24.72, 0.005);
  EXPECT_NEAR(r.modes[0].mode_ratio, 0.231, 0.0005);
  EXPECT_NEAR(r.modes[1].mode_ratio, -6.49, 0.005);
  EXPECT_NEAR(r.stage_damping_ratio[0], 0.2306, 0.00005);
  EXPECT_NEAR(r.stage_damping_ratio[1], 0.406, 0.0005);
  // Table 3 (the paper's FE model): 1.26 and 3.91 Hz vertical. The second differs from the
  // analytical 3.934 Hz by 0.6 %: a half-digit tolerance on 1.26, 1 % on 3.91.
  EXPECT_NEAR(r.modes[0].frequency_hz, 1.26, 0.005);
  EXPECT_NEAR(r.modes[1].frequency_hz, 3.91, 0.01 * 3.91);
}

TEST(QuarterVehicle, NaturalFrequenciesAndModeRatiosMatchTheClosedForm) {
  const QuarterVehicleSettings s = Seed004();
  const QuarterVehicleResult r = RunQuarterVehicle(s);
  const double m1 = s.bogie_mass, m2 = s.body_mass, k1 = s.primary_stiffness,
               k2 = s.secondary_stiffness;
  // m1 m2 w^4 - (m2 (k1 + k2) + m1 k2) w^2 + k1 k2 = 0.
  const double a = m1 * m2, b = -(m2 * (k1 + k2) + m1 * k2), c = k1 * k2;
  const double disc = std::sqrt(b * b - 4 * a * c);
  const double w2[2] = {(-b - disc) / (2 * a), (-b + disc) / (2 * a)};
  for (int n = 0; n < 2; ++n) {
    // Eigen's dense symmetric solver against the quadratic: round-off only.
    EXPECT_NEAR(r.modes[n].frequency_hz, std::sqrt(w2[n]) / (2 * kPi), 1e-10);
    EXPECT_NEAR(r.modes[n].mode_ratio, 1 - m2 * w2[n] / k2, 1e-9);
  }
}

TEST(QuarterVehicle, DampedRootsSatisfyTheCharacteristicEquation) {
  const QuarterVehicleSettings s = Seed004();
  const QuarterVehicleResult r = RunQuarterVehicle(s);
  for (const QuarterVehicleMode& m : r.modes) {
    // s = -zeta w_n + i w_d must make det(K + s C + s^2 M) vanish; relative to the size of its
    // terms (k1 k2 ~ 6e12), the state-space eigen solve leaves round-off only.
    const double wn = 2 * kPi * m.undamped_frequency_hz;
    const cd root(-m.damping_ratio * wn, 2 * kPi * m.damped_frequency_hz);
    const cd z1 = s.primary_stiffness + root * s.primary_damping;
    const cd z2 = s.secondary_stiffness + root * s.secondary_damping;
    const cd det =
        (z1 + z2 + root * root * s.bogie_mass) * (z2 + root * root * s.body_mass) - z2 * z2;
    EXPECT_LT(std::abs(det) / (s.primary_stiffness * s.secondary_stiffness), 1e-9);
    EXPECT_NEAR(std::abs(root), wn, 1e-9 * wn);
  }
  // Damping ratios between the stage values: each mode is a mix of both stages.
  EXPECT_GT(r.modes[0].damping_ratio, 0.1);
  EXPECT_LT(r.modes[1].damping_ratio, 1.0);
}

TEST(QuarterVehicle, ExactTransmissibilityMatchesCramersRuleWithTheTrueLag) {
  const QuarterVehicleSettings s = Seed004();
  const QuarterVehicleResult r = RunQuarterVehicle(s);
  double prev_lag[2] = {0, 0};
  for (size_t i = 0; i < r.frequency_hz.size(); ++i) {
    const auto [x1, x2] = ClosedForm(s, r.frequency_hz[i]);
    const cd x[2] = {x1, x2};
    for (int k = 0; k < 2; ++k) {
      // Dense LU against Cramer's rule on a 2x2: round-off.
      EXPECT_NEAR(r.exact[k].magnitude[i], std::abs(x[k]), 1e-10 * std::abs(x[k]));
      // The lag is continuous (no 2 pi jumps between neighbouring lines) and equals -arg x
      // modulo 2 pi.
      const double lag = r.exact[k].lag_rad[i];
      EXPECT_NEAR(std::remainder(lag + std::arg(x[k]), 2 * kPi), 0.0, 1e-9);
      if (i > 0) {
        EXPECT_LT(std::abs(lag - prev_lag[k]), 0.5);
      }
      prev_lag[k] = lag;
    }
  }
  // At 0.1 Hz both masses follow the track (|X/Y| within 1 % of 1, lag small); at 20 Hz the
  // body, behind two damped stages, lags by more than pi/2 and less than 3 pi/2 (-> pi).
  EXPECT_NEAR(r.exact[1].magnitude.front(), 1.0, 0.01);
  EXPECT_LT(std::abs(r.exact[1].lag_rad.front()), 0.05);
  EXPECT_GT(r.exact[1].lag_rad.back(), kPi / 2);
  EXPECT_LT(r.exact[1].lag_rad.back(), 1.5 * kPi);
}

TEST(QuarterVehicle, UndampedBodyTransmissibilityFallsAsTheTwoStageAsymptote) {
  QuarterVehicleSettings s = Seed004();
  s.primary_damping = s.secondary_damping = 0;
  s.f_lo_hz = 10;
  s.f_hi_hz = 200;
  const QuarterVehicleResult r = RunQuarterVehicle(s);
  // Far above both modes |x2/y| -> k1 k2 / (m1 m2 w^4); at 200 Hz the next terms are of relative
  // size (w_n2 / w)^2 ~ 4e-4: 0.2 % tolerance.
  const double w = 2 * kPi * r.frequency_hz.back();
  const double asymptote =
      s.primary_stiffness * s.secondary_stiffness / (s.bogie_mass * s.body_mass * w * w * w * w);
  EXPECT_NEAR(r.exact[1].magnitude.back(), asymptote, 0.002 * asymptote);
  // Undamped, above both resonances the body moves in phase with the track again (after two
  // half turns): the lag is a multiple of 2 pi.
  EXPECT_NEAR(std::remainder(r.exact[1].lag_rad.back(), 2 * kPi), 0.0, 1e-9);
}

TEST(QuarterVehicle, Eq12ReproducesThePapersOperatingCase) {
  // Sec. II c: r = 2.20, zeta1 = 0.2306 -> X1/Y = 0.357, phi = 1.050 rad; zeta2 = 0.406 ->
  // X2/Y = 0.483, phi = 1.50 rad. The paper evaluates eq. 12 at the printed r = 2.20. Ratio
  // 0.357 is reproduced to 0.002 (0.3587 at r = 2.20: the paper's third digit is off by ~1.5
  // units; it is 0.357 at r = 2.205, within the rounding of r): tolerance 0.002; 0.483 to half
  // a digit; the printed phases are atan's principal values, to half a digit.
  EXPECT_NEAR(StageRatio(2.20, 0.2306), 0.357, 0.002);
  EXPECT_NEAR(StageRatio(2.20, 0.406), 0.483, 0.0005);
  EXPECT_NEAR(StagePrintedPhase(2.20, 0.2306), 1.050, 0.0015);
  EXPECT_NEAR(StagePrintedPhase(2.20, 0.406), 1.50, 0.005);
  // Above r = 1/sqrt(1 - 4 zeta^2) the printed value is pi minus the true lag.
  EXPECT_NEAR(StageLag(2.20, 0.2306), kPi - StagePrintedPhase(2.20, 0.2306), 1e-12);
  // The true lag against the SDOF closed form -arg((1 + 2 i zeta r) / (1 - r^2 + 2 i zeta r)).
  for (double rr : {0.3, 0.9, 1.0, 1.7, 5.0}) {
    const cd t = cd(1, 2 * 0.3 * rr) / cd(1 - rr * rr, 2 * 0.3 * rr);
    EXPECT_NEAR(StageLag(rr, 0.3), -std::arg(t), 1e-12);
    EXPECT_NEAR(StageRatio(rr, 0.3), std::abs(t), 1e-12);
  }

  const QuarterVehicleResult r = RunQuarterVehicle(Seed004());
  const OperatingCase& c = r.operating_case;
  // 80 km/h over 8 m: f = 2.778 Hz (the paper prints 17.44 rad/s = 2.77 Hz, from v = 22.2 m/s),
  // r = 2.20 to its printed digits; X = ratio x 2 cm: 7.15 and 9.66 mm printed.
  EXPECT_NEAR(c.frequency_hz, 80 / 3.6 / 8, 1e-12);
  EXPECT_NEAR(c.frequency_ratio, 2.20, 0.005);
  EXPECT_NEAR(c.stage_amplitude[0], 0.00715, 0.00005);
  EXPECT_NEAR(c.stage_amplitude[1], 0.00966, 0.00005);
  const auto [x1, x2] = ClosedForm(Seed004(), c.frequency_hz);
  EXPECT_NEAR(c.exact_ratio[0], std::abs(x1), 1e-10);
  EXPECT_NEAR(c.exact_ratio[1], std::abs(x2), 1e-10);
}

TEST(QuarterVehicle, ResonantSpeedOfThePaperAt12MetresIsTheFirstMode) {
  // Sec. II c and the conclusion: at 55 km/h over a 12 m wavelength w / w_n = 1. With the
  // printed speed rounded to 5 km/h the ratio is 1 within 2 %.
  const QuarterVehicleResult r = RunQuarterVehicle(Seed004());
  EXPECT_NEAR(55 / 3.6 / 12 / r.modes[0].frequency_hz, 1.0, 0.02);
  // The map holds the exact body response at f = v / L.
  const QuarterVehicleSettings s = Seed004();
  const size_t iv = 10, il = 20;
  const auto [x1, x2] = ClosedForm(s, r.map_speed[iv] / r.map_wavelength[il]);
  EXPECT_NEAR(r.map_body_ratio[iv][il], std::abs(x2), 1e-10 * std::abs(x2));
}

// The corrected relative-coordinate equations of docs/quarter_vehicle.md, integrated here by RK4
// with the rounded step written out (a second method for the HHT-alpha runs):
//   m1 u1'' + c1 u1' + c2 (u1' - u2') - dF1(-u1) + dF2(u1 - u2) = -m1 y''
//   m2 u2'' - c2 (u1' - u2') - dF2(u1 - u2) = -m2 y''
// dF(e) = F(delta + e) - F(delta), F(s) = k0 s + alpha k0 s^3 in compression s. Returns x1, x2
// (absolute, from equilibrium) at the times asked for.
struct Stage {
  double k0, alpha, delta;
  double dF(double e) const {
    const double s = delta + e;
    return k0 * (s + alpha * s * s * s) - k0 * (delta + alpha * delta * delta * delta);
  }
};

std::vector<std::array<double, 2>> Rk4(const QuarterVehicleSettings& s, const Stage st[2],
                                       double omega, double gamma, const std::vector<double>& at) {
  const double m1 = s.bogie_mass, m2 = s.body_mass, c1 = s.primary_damping,
               c2 = s.secondary_damping, Y = s.step_amplitude;
  auto y = [&](double t) {
    const double g = gamma * omega * t;
    return Y * (1 - (1 + g) * std::exp(-g));
  };
  auto ydd = [&](double t) {
    const double g = gamma * omega * t;
    return Y * gamma * gamma * omega * omega * (1 - g) * std::exp(-g);
  };
  using State = std::array<double, 4>;  // u1, u2, u1', u2'
  auto f = [&](double t, const State& z) {
    const double rel = z[0] - z[1], rel_v = z[2] - z[3];
    const double a1 = (-c1 * z[2] - c2 * rel_v + st[0].dF(-z[0]) - st[1].dF(rel)) / m1 - ydd(t);
    const double a2 = (c2 * rel_v + st[1].dF(rel)) / m2 - ydd(t);
    return State{z[2], z[3], a1, a2};
  };
  State z{0, 0, 0, 0};
  const double h = 2e-5;
  double t = 0;
  std::vector<std::array<double, 2>> out;
  for (double target : at) {
    while (t < target - h / 2) {
      auto add = [](const State& a, const State& b, double w) {
        State r;
        for (int i = 0; i < 4; ++i) r[i] = a[i] + w * b[i];
        return r;
      };
      const State k1 = f(t, z), k2 = f(t + h / 2, add(z, k1, h / 2)),
                  k3 = f(t + h / 2, add(z, k2, h / 2)), k4 = f(t + h, add(z, k3, h));
      for (int i = 0; i < 4; ++i) z[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
      t += h;
    }
    out.push_back({z[0] + y(t), z[1] + y(t)});
  }
  return out;
}

TEST(QuarterVehicle, PreloadedCubicSpringsCarryTheStaticLoadAtTheGivenTangent) {
  QuarterVehicleSettings s = Seed004();
  s.step_gammas = {2.0};
  s.primary_alpha = 10;
  s.secondary_alpha = 25;
  s.step_duration = 0.1;
  s.time_step = 0.001;
  const QuarterVehicleResult r = RunQuarterVehicle(s);
  const double loads[2] = {(s.bogie_mass + s.body_mass) * 9.81, s.body_mass * 9.81};
  const double tangents[2] = {s.primary_stiffness, s.secondary_stiffness};
  for (int k = 0; k < 2; ++k) {
    const PreloadedSpring& p = r.preload[k];
    const double d = p.static_deflection, k0 = p.law_stiffness;
    // Closed forms: F(delta) = k0 (delta + alpha delta^3) = W, F'(delta) = k0 (1 + 3 alpha
    // delta^2) = the given stiffness; bisection to 1e-15 relative.
    EXPECT_NEAR(k0 * (d + p.alpha * d * d * d), loads[k], 1e-9 * loads[k]);
    EXPECT_NEAR(k0 * (1 + 3 * p.alpha * d * d), tangents[k], 1e-9 * tangents[k]);
    EXPECT_GT(d, loads[k] / tangents[k]);  // a hardening spring sits deeper than its tangent says
  }
}

TEST(QuarterVehicle, RoundedStepResponseMatchesAnIndependentRungeKutta) {
  // HHT-alpha (alpha = 0) at dt = 0.5 ms against RK4 at 20 us on the equations derived in the
  // docs. Newmark's period error is (w dt)^2 / 12 per radian: at w = 24.7 rad/s (mode 2) and
  // 2 s that is 2.5e-5 x 49 rad = 1.2e-3 rad of phase, so 2e-3 of the peak bounds the
  // difference; RK4's own error is ~(w h)^4, negligible.
  QuarterVehicleSettings s = Seed004();
  s.step_gammas = {1.0, 4.0};
  s.primary_alpha = 10;
  s.secondary_alpha = 10;
  s.step_duration = 2.0;
  s.time_step = 5e-4;
  const QuarterVehicleResult r = RunQuarterVehicle(s);
  ASSERT_EQ(r.steps.size(), 2u);
  const double omega = 2 * kPi * r.modes[0].frequency_hz;
  for (const StepCase& c : r.steps) {
    for (bool nonlinear : {false, true}) {
      const StepRun& run = nonlinear ? c.nonlinear : c.linear;
      Stage st[2];
      for (int k = 0; k < 2; ++k) {
        const PreloadedSpring& p = r.preload[k];
        st[k] = nonlinear ? Stage{p.law_stiffness, p.alpha, p.static_deflection}
                          : Stage{p.tangent_stiffness, 0.0, 0.0};
      }
      std::vector<double> at;
      std::vector<size_t> index;
      for (size_t i = 0; i < run.time.size(); i += 100) {
        at.push_back(run.time[i]);
        index.push_back(i);
      }
      const auto ref = Rk4(s, st, omega, c.gamma, at);
      const double tol = 2e-3 * std::max(run.peak[0], run.peak[1]);
      for (size_t j = 0; j < at.size(); ++j) {
        EXPECT_NEAR(run.bogie[index[j]], ref[j][0], tol)
            << c.gamma << " " << nonlinear << " t=" << at[j];
        EXPECT_NEAR(run.body[index[j]], ref[j][1], tol)
            << c.gamma << " " << nonlinear << " t=" << at[j];
      }
    }
  }
}

TEST(QuarterVehicle, CubicAndLinearModelsAgreeForSmallSteps) {
  // A 10 um step: the quadratic term of the preloaded law is 3 alpha k0 delta x^2, relative to
  // k_t x about 3 alpha delta x ~ 5e-5: the two responses within 1e-3 of the peak.
  QuarterVehicleSettings s = Seed004();
  s.step_gammas = {4.0};
  s.step_amplitude = 1e-5;
  s.primary_alpha = s.secondary_alpha = 10;
  s.step_duration = 4.0;
  s.time_step = 0.002;
  const QuarterVehicleResult r = RunQuarterVehicle(s);
  const StepCase& c = r.steps[0];
  ASSERT_EQ(c.linear.time.size(), c.nonlinear.time.size());
  for (size_t i = 0; i < c.linear.time.size(); ++i)
    EXPECT_NEAR(c.nonlinear.body[i], c.linear.body[i], 1e-3 * c.linear.peak[1]);
  // And both settle on the track: the step's final value (static equilibrium moved by Y). The
  // slowest decay is mode 1's, e^(-zeta w t) = e^(-0.286 x 8.2 x 4 s) ~ 1e-4 of an overshoot of
  // about Y / 2: within 1e-8 m.
  EXPECT_NEAR(c.linear.body.back(), 1e-5, 1e-8);
  EXPECT_NEAR(c.nonlinear.body.back(), 1e-5, 1e-8);
}

TEST(QuarterVehicle, RideOverTheIndianTrackIsTheTransmissibilityTimesTheInputPsd) {
  // S_a(f) = (2 pi f)^4 |x/y|^2 G(f) with x/y by Cramer's rule and G = S(f / v) / v of the
  // power law ([coach-ride] eq. 1): round-off on each line. The body's acceleration PSD peaks
  // just above its mode (the input falls as f^-2.14, the acceleration weighting rises as f^4):
  // within 15 % of f_n1, where [rail-suspension-2dof] Fig. 6 measured 1.3 Hz; the 12 Hz peak it
  // also measured has no counterpart in a 2-DOF model (its modes are 1.26 and 3.93 Hz).
  QuarterVehicleSettings s = Seed004();
  QuarterVehicleRide ride;
  ride.irregularity = IndianVerticalIrregularity();
  ride.frequency_points = 300;
  s.ride = ride;
  const QuarterVehicleResult r = RunQuarterVehicle(s);
  ASSERT_TRUE(r.ride.has_value());
  const RideResponse& q = *r.ride;
  for (size_t i = 0; i < q.frequency_hz.size(); i += 7) {
    const double f = q.frequency_hz[i];
    const double g = 0.0958e-6 * std::pow(f / ride.speed, -2.1382) / ride.speed;
    EXPECT_NEAR(q.input_psd[i], g, 1e-12 * g);
    const auto [x1, x2] = ClosedForm(s, f);
    const double w4 = std::pow(2 * kPi * f, 4);
    EXPECT_NEAR(q.acceleration_psd[0][i], w4 * std::norm(x1) * g, 1e-9 * w4 * std::norm(x1) * g);
    EXPECT_NEAR(q.acceleration_psd[1][i], w4 * std::norm(x2) * g, 1e-9 * w4 * std::norm(x2) * g);
  }
  EXPECT_NEAR(q.peak_frequency_hz[1], r.modes[0].frequency_hz, 0.15 * r.modes[0].frequency_hz);
  EXPECT_GT(q.rms_acceleration[0], q.rms_acceleration[1]);  // the body is isolated
}

TEST(QuarterVehicle, BadInputNamesTheAnalysis) {
  QuarterVehicleSettings s = Seed004();
  s.where = "q.toml:3:analysis[0]";
  s.body_mass = 0;
  try {
    RunQuarterVehicle(s);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("q.toml:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("masses"), std::string::npos) << e.what();
  }
  s = Seed004();
  s.secondary_damping = -1;
  EXPECT_THROW(RunQuarterVehicle(s), InputError);
  s = Seed004();
  s.step_gammas = {1.0, -2.0};
  EXPECT_THROW(RunQuarterVehicle(s), InputError);
}

}  // namespace analysis_quarter_vehicle_test
}  // namespace nvh
