// The traction rod in the vehicle, in time (analysis/traction_rod_time.h), against the same model
// solved a second way: the steady state under a harmonic frame motion against the frequency-
// domain solution of its linearised equations, and the settled state under a constant
// longitudinal load against the static solution.
#include "analysis/traction_rod_time.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "analysis/traction_rod_support.h"
#include "core/constants.h"

namespace nvh {
namespace analysis_traction_rod_time_test {

using cd = std::complex<double>;

// The shipped scenario's rod and vehicle (scenarios/traction_rod.toml), linear (a3 = 0), with a
// quiet track: the excitation is one sleeper-passing line.
RodTimeSettings Linear(double sleeper_amplitude, double force, double duration) {
  RodTimeSettings s;
  s.where = "test";
  s.rod = ShippedTractionRod(8);
  RodVehicle& v = s.vehicle;
  v.body_mass = 20000;
  v.body_inertia = {4.0e4, 5.0e5, 5.0e5};
  v.body_cg = {0, 0, 1.6};
  v.pin1 = {-0.3, 0, -0.1};
  v.centre_pin.a1 = {8.0e6, 2.0e6, 6.0e6, 2.0e4, 2.0e4, 5.0e3};
  v.centre_pin.loss_factor = 0.1;
  for (double y : {1.0, -1.0}) {
    v.paths.push_back({"air",
                       "air spring",
                       {0, y, 0.3},
                       {0, y, 0.3},
                       {{0, RodPathLaw::kSpring, 1.8e5, 0},
                        {1, RodPathLaw::kSpring, 1.8e5, 0},
                        {2, RodPathLaw::kSpring, 3.5e5, 2e3}}});
    v.paths.push_back({"yaw",
                       "yaw damper",
                       {-1.2, 1.35 * y, 0.25},
                       {1.2, 1.35 * y, 0.25},
                       {{0, RodPathLaw::kMaxwellDamper, 8e6, 2.5e5}}});
  }
  // The rest of the car body on the other bogie holds its pitch and yaw (not a path here).
  v.paths.push_back(
      {"other bogie",
       "",
       {0, 0, 0},
       {0, 0, 0},
       {{4, RodPathLaw::kSpring, 5.4e7, 3.0e6}, {5, RodPathLaw::kSpring, 5.5e7, 3.0e6}}});
  v.frame_mass = 2800;
  v.frame_pitch_inertia = 1800;
  v.frame_yaw_inertia = 2200;
  v.primary_vertical = 1.8e6;
  v.primary_vertical_damping = 3e4;
  v.primary_lateral = 1.6e7;
  v.wheelbase = 2.5;
  v.vertical = IndianVerticalIrregularity();
  v.lateral = IndianLateralIrregularity();
  v.vertical.coefficient = v.lateral.coefficient = 1e-40;  // a quiet track
  v.roughness = RoughnessSpectrum({0.01}, {-300});
  v.sleeper_spacing = 0.6;
  v.sleeper_amplitude = sleeper_amplitude;
  s.stages = {{"only", 72.0, force, duration}};  // 72 m/s over 0.6 m: a 120 Hz line
  s.rod_modes_up_to_hz = 1500;
  s.excitation_up_to_hz = 10;
  s.time_step = 1e-4;
  s.settle = 0.2;
  s.segment_length = 512;
  return s;
}

// Complex amplitude X of x(t) = Re(X e^{i w t}) over samples from index i0 (least squares).
cd Fit(const std::vector<double>& t, const std::vector<double>& x, size_t i0, double w) {
  double cc = 0, ss = 0, cs = 0, xc = 0, xs = 0;
  for (size_t i = i0; i < x.size(); ++i) {
    const double c = std::cos(w * t[i]), s = std::sin(w * t[i]);
    cc += c * c, ss += s * s, cs += c * s, xc += x[i] * c, xs += x[i] * s;
  }
  const double det = cc * ss - cs * cs;
  const double a = (xc * ss - xs * cs) / det, b = (xs * cc - xc * cs) / det;
  return {a, -b};
}

// Steady state under the harmonic frame motion (bounce and pitch from the sleeper line): the
// rod forces on both sides against the frequency-domain solution of the same linear model.
// 1 % tolerance: the HHT step (83 steps per period at 120 Hz; alpha = -0.05 damps 0.1 % per
// period there), the equivalent-dashpot joints being exactly linear, and the fit over whole
// periods of a response whose start-up transient has decayed (the slowest mode in the rod
// forces, the car body's surge, is damped by the yaw dampers).
TEST(TractionRodTime, HarmonicResponseMatchesTheFrequencyDomain) {
  const RodTimeSettings s = Linear(1e-4, 0, 1.2);
  const RodVehicleModel built = BuildRodVehicle(s);
  const RodTimeResult r = RunTractionRodTime(s);
  const double f = 72.0 / 0.6, w = 2 * kPi * f;
  const size_t i0 = r.time.size() / 2;
  // The enforced frame motion, as integrated.
  Eigen::VectorXcd u = Eigen::VectorXcd::Zero(built.model.dof_names.size());
  for (int d = 0; d < 6; ++d) u(d) = Fit(r.time, r.frame[d], i0, w);
  ASSERT_GT(std::abs(u(2)), 1e-6);
  const Eigen::MatrixXcd z = built.DynamicStiffness(f);
  const auto& fr = built.model.free;
  Eigen::MatrixXcd zff(fr.size(), fr.size());
  Eigen::VectorXcd rhs(fr.size());
  for (size_t i = 0; i < fr.size(); ++i) {
    rhs(i) = 0;
    for (int e = 0; e < 6; ++e) rhs(i) -= z(fr[i], e) * u(e);
    for (size_t j = 0; j < fr.size(); ++j) zff(i, j) = z(fr[i], fr[j]);
  }
  const Eigen::VectorXcd uf = zff.partialPivLu().solve(rhs);
  for (size_t i = 0; i < fr.size(); ++i) u(fr[i]) = uf(i);
  for (int d : {0, 2}) {  // x (through the pitch at the bracket's height) and z
    for (int side = 0; side < 2; ++side) {
      const int e = side == 0 ? d : 12 + d;  // joint 1, centre pin
      const auto& l = built.linear[static_cast<size_t>(e)];
      const Eigen::VectorXd& c = built.model.elements[static_cast<size_t>(e)].connection;
      const cd expected = cd(l.stiffness, w * l.damping) * c.cast<cd>().dot(u);
      const cd simulated = Fit(r.time, side == 0 ? r.bogie_force[d] : r.body_force[d], i0, w);
      EXPECT_NEAR(std::abs(simulated), std::abs(expected), 0.01 * std::abs(expected))
          << "direction " << d << " side " << side;
    }
  }
}

// A constant longitudinal load on the car body, ramped in and settled: the rod carries what the
// static solution of the linearised stiffness gives (the rest goes through the air springs'
// shear; the yaw dampers carry none in the static limit). 0.5 %: the residual of the
// overdamped surge after 2.8 s.
TEST(TractionRodTime, ConstantLoadSettlesToTheStaticSplit) {
  const double force = 20000;
  const RodTimeSettings s = Linear(0, force, 3.0);
  const RodVehicleModel built = BuildRodVehicle(s);
  const RodTimeResult r = RunTractionRodTime(s);
  const Eigen::MatrixXd k = built.DynamicStiffness(0).real();
  const auto& fr = built.model.free;
  Eigen::MatrixXd kff(fr.size(), fr.size());
  Eigen::VectorXd load = Eigen::VectorXd::Zero(fr.size());
  for (size_t i = 0; i < fr.size(); ++i) {
    for (size_t j = 0; j < fr.size(); ++j) kff(i, j) = k(fr[i], fr[j]);
    if (fr[i] == 6) load(i) = force;  // body x
  }
  // The free rod's rigid modal coordinates are restrained by the joints: kff is regular.
  const Eigen::VectorXd uf = kff.ldlt().solve(load);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(k.rows());
  for (size_t i = 0; i < fr.size(); ++i) u(fr[i]) = uf(i);
  const double expected = built.linear[12].stiffness * built.model.elements[12].connection.dot(u);
  ASSERT_EQ(built.linear.size(), built.model.elements.size());
  ASSERT_GT(std::abs(expected), 0.5 * force);
  EXPECT_NEAR(r.body_force[0].back(), expected, 0.005 * std::abs(expected));
}

}  // namespace analysis_traction_rod_time_test
}  // namespace nvh
