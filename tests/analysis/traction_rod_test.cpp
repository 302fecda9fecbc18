// The traction rod model ([traction-rod], analysis/traction_rod.h) against closed forms: the free
// rod's mass line, the free-free beam's bending frequency, the joint law's tangent and inverse;
// and the shipped scenario's rod against the paper's statements about its modes and transfer.
#include "analysis/traction_rod.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/traction_rod_support.h"
#include "core/constants.h"
#include "core/error.h"

namespace nvh {
namespace analysis_traction_rod_test {

TractionRodSettings Rod() {
  TractionRodSettings s;
  s.where = "test";
  s.rod = ShippedTractionRod();
  s.rod.joint.a3 = {5.6e10, 1.0e11, 4.2e11, 0, 0, 0};
  s.cases = {{"unloaded", 0}, {"traction", 30000}};
  s.frequency_points = 200;
  return s;
}

// eq. 1 read with dx^3: the tangent is dF/dx (central difference, 1e-7 relative) and
// DeflectionUnder inverts Force (1e-12).
TEST(TractionRod, JointLawTangentAndInverse) {
  const RubberJoint j = Rod().rod.joint;
  for (double x : {-4e-3, 0.0, 2e-3, 6e-3}) {
    const double h = 1e-7;
    EXPECT_NEAR(j.Tangent(0, x), (j.Force(0, x + h) - j.Force(0, x - h)) / (2 * h),
                1e-7 * j.Tangent(0, x));
    const double f = j.Force(0, x);
    if (f != 0) {
      EXPECT_NEAR(j.DeflectionUnder(0, f, "test"), x, 1e-12);
    }
  }
  // The data's design: a3_x doubles the longitudinal tangent at the 30 kN traction load.
  const double d = j.DeflectionUnder(0, 30000, "test");
  EXPECT_NEAR(j.Tangent(0, d), 2 * j.a1[0], 0.01 * j.a1[0]);
}

// Below every mode the free rod is a rigid mass: |a / F| = 1 / (rod + eyes + pins), 10 Hz being
// far below the first flexible mode (63 Hz): the mass line within 0.5 % ((10 / 63)^2 of the pin
// modes' static share would be 2.5 %; their participation in the x transfer is the longitudinal
// pair at 190 and 222 Hz, (10 / 190)^2 = 0.3 %).
TEST(TractionRod, FreeRodFollowsItsMassLine) {
  TractionRodSettings s = Rod();
  s.f_lo_hz = 10;
  const TractionRodResult r = RunTractionRod(s);
  const double total = r.rod_mass + 2 * s.rod.pin_mass;
  EXPECT_NEAR(r.rod_mass, 7850 * 0.04 * 0.055 * 0.6 + 2 * 3.19, 1e-9);
  EXPECT_NEAR(std::abs(r.cases[0].accelerance[0]), 1 / total, 0.005 / total);
}

// The first free-free bending mode of the bare bar (no eyes, no pins) against Euler-Bernoulli's
// 4.7300^2 / (2 pi L^2) sqrt(EI / rho A): the Timoshenko elements' shear and rotary inertia lower
// it by about (1/2) (4.73 r / L)^2 (1 + E / k G) = 1.7 % in the lateral plane (r = 11.5 mm,
// L = 0.6 m, k = 5/6); tolerance 2 %, and the FE value must lie below Euler's.
TEST(TractionRod, BareBarBendsLikeAFreeFreeBeam) {
  TractionRodSettings s = Rod();
  s.rod.eye_mass = 0;
  s.rod.eye_inertia = {0, 0, 0};
  s.rod.pin_mass = 1e-3;  // pins too light to matter, on joints too soft to couple (pin
  s.rod.pin_inertia = {1e-7, 1e-7, 1e-7};  // modes below 2 Hz, taken as rigid-body modes)
  s.rod.joint.a1 = {0.1, 0.1, 0.1, 1e-5, 1e-5, 1e-5};
  s.rod.joint.a3 = {0, 0, 0, 0, 0, 0};
  s.modes_up_to_hz = 5000;
  const TractionRodResult r = RunTractionRod(s);
  const double ei = 2.1e11 * 0.055 * std::pow(0.04, 3) / 12, rho_a = 7850 * 0.04 * 0.055;
  const double euler = 4.7300 * 4.7300 / (2 * kPi * 0.36) * std::sqrt(ei / rho_a);
  double first_body = 0;
  for (const RodMode& m : r.cases[0].modes) {
    if (m.kind == "body") {
      first_body = m.frequency_hz;
      break;
    }
  }
  EXPECT_NEAR(first_body, euler, 0.02 * euler);
  EXPECT_LT(first_body, euler);
}

// The paper's statements on the free rod (sec. "The finite element model"): the pins' rigid-body
// modes lie below 295 Hz, the body's elastic modes from 343 Hz; the accelerance has its maximum
// near 200 Hz, from the pins' translation; under the traction load the stiffer joints move it up
// (the paper: "from 200 to 300 Hz").
TEST(TractionRod, ModesAndTransferAsThePaperDescribes) {
  const TractionRodResult r = RunTractionRod(Rod());
  const RodCaseResult& c = r.cases[0];
  int pins = 0, bodies = 0;
  for (const RodMode& m : c.modes) {
    if (m.kind == "pin") {
      ++pins;
      EXPECT_LT(m.frequency_hz, 295) << m.label;
    } else {
      ++bodies;
      EXPECT_GT(m.frequency_hz, 340) << m.label;
    }
  }
  EXPECT_EQ(pins, 12);  // six per pin
  EXPECT_GE(bodies, 2);
  EXPECT_GT(c.accelerance_peak_hz, 180);
  EXPECT_LT(c.accelerance_peak_hz, 220);
  EXPECT_GT(r.cases[1].accelerance_peak_hz, 1.2 * c.accelerance_peak_hz);
}

TEST(TractionRod, RejectsBadRods) {
  TractionRodSettings s = Rod();
  s.rod.joint.a1[2] = 0;
  EXPECT_THROW(RunTractionRod(s), InputError);
  s = Rod();
  s.rod.length = 0;
  EXPECT_THROW(RunTractionRod(s), InputError);
  // A softening law cannot carry more than its peak force.
  RubberJoint j = Rod().rod.joint;
  j.a3[0] = -1e11;
  EXPECT_THROW(j.DeflectionUnder(0, 1e6, "test"), InputError);
}

}  // namespace analysis_traction_rod_test
}  // namespace nvh
