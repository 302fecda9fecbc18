// Viscous dampers (StructuralSystem::viscous_damping, i w C in the dynamic stiffness) beside
// hysteretic damping, through the direct and reduced FRF and both enforced-motion solvers, against
// the single-DOF closed forms; and dashpots on model-layer springs.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.h"
#include "core/error.h"
#include "mesh/mesh.h"
#include "model/model_builder.h"
#include "solve/direct_response.h"
#include "solve/enforced_motion.h"
#include "solve/modes.h"
#include "solve/reduced_model.h"
#include "solve/test_systems.h"

namespace nvh {
namespace solve_viscous_test {

using cd = std::complex<double>;

constexpr double kM = 2.0, kK = 8e5, kC = 120.0, kEta = 0.02;  // kg, N/m, N s/m, -

// Ground (DOF 0, fixed or prescribed) -k(1 + i eta), c- mass (DOF 1).
StructuralSystem Oscillator(bool base_fixed) {
  test::SystemBuilder b(2);
  b.Mass(0, 5.0);
  b.Mass(1, kM);
  b.Spring(0, 1, kK, kEta);
  StructuralSystem s = b.Build(base_fixed ? std::vector<int>{0} : std::vector<int>{});
  std::vector<Eigen::Triplet<double>> t = {{0, 0, kC}, {1, 1, kC}, {0, 1, -kC}, {1, 0, -kC}};
  s.viscous_damping.resize(2, 2);
  s.viscous_damping.setFromTriplets(t.begin(), t.end());
  return s;
}

TEST(ViscousDamping, ForcedOscillatorMatchesClosedFormDirectAndReduced) {
  const StructuralSystem s = Oscillator(true);
  FrfRequest req;
  req.input_dofs = {1};
  req.output_dofs = {1};
  req.support_dofs = {0};
  ModalOptions mo;
  mo.max_frequency_hz = 1e4;
  const ModalResult modes = ComputeModes(s, mo);
  const ReducedModel reduced(s, modes, ReductionOptions{{1}});
  const DirectResponse direct(s);
  const double fn = std::sqrt(kK / kM) / kTwoPi;  // 100.7 Hz
  for (double f : {0.0, 0.5 * fn, fn, 3.0 * fn}) {
    const double w = kTwoPi * f;
    const cd spring = kK * cd(1, kEta) + cd(0, w * kC);
    const cd h = 1.0 / (spring - w * w * kM);
    // Direct: one complex LU of a 1 x 1 system; reduced: one mode, complete for this system.
    for (const FrequencyResponseSolver* solver :
         {static_cast<const FrequencyResponseSolver*>(&direct),
          static_cast<const FrequencyResponseSolver*>(&reduced)}) {
      const FrfResult r = solver->Solve(f, req);
      EXPECT_LT(std::abs(r.receptance(0, 0) - h), 1e-10 * std::abs(h)) << f;
      // The support carries the spring and dashpot force (i w c u included).
      EXPECT_LT(std::abs(r.support_force(0, 0) - spring * h), 1e-10 * std::abs(spring * h)) << f;
    }
  }
}

TEST(ViscousDamping, BaseExcitedTransmissibilityMatchesClosedForm) {
  // |X / Y| = |k + i w c| / |k - w^2 m + i w c| for a base-driven oscillator (eta = 0 here).
  StructuralSystem s = Oscillator(false);
  s.damping_stiffness = SparseMatrixR(2, 2);
  const DirectEnforcedMotion direct(s, {0});
  EnforcedMotionOptions options;
  options.modes.max_frequency_hz = 1e4;
  const ReducedEnforcedMotion reduced(s, {0}, options);
  const Eigen::MatrixXcd up = Eigen::MatrixXcd::Constant(1, 1, cd(1e-3, 0));
  for (double f : {10.0, 100.0, 300.0}) {
    const double w = kTwoPi * f;
    const cd t = cd(kK, w * kC) / cd(kK - w * w * kM, w * kC);
    for (const EnforcedMotionSolver* solver :
         {static_cast<const EnforcedMotionSolver*>(&direct),
          static_cast<const EnforcedMotionSolver*>(&reduced)}) {
      const EnforcedMotionResult r = solver->Solve(f, up, {1});
      EXPECT_LT(std::abs(r.response(0, 0) / up(0, 0) - t), 1e-10 * std::abs(t)) << f;
      // Drive force: the mass's inertia through the spring and dashpot, plus the base's own.
      const cd drive = cd(kK, w * kC) * (up(0, 0) - r.response(0, 0)) - w * w * 5.0 * up(0, 0);
      EXPECT_LT(std::abs(r.prescribed_force(0, 0) - drive), 1e-9 * std::abs(drive)) << f;
    }
  }
}

TEST(ViscousDamping, SpringDashpotOfTheModelLayer) {
  // A 3 kg point on a grounded spring with a dashpot in uz, the other DOFs held by stiff springs.
  ModelDescription d;
  d.points = {{"p", {0, 0, 0}, true, 0}};
  SpringSpec k{"mount", "p", "", {}, {}, {}, {}, {}};
  k.stiffness = {1e7, 1e7, 3e5, 1e3, 1e3, 1e3};
  k.damping = {0, 0, 90.0, 0, 0, 0};
  d.springs = {k};
  d.masses = {{"m", "p", 3.0, {1e-3, 1e-3, 1e-3}}};
  const BuiltModel model = BuildModel(Mesh{}, d);
  ASSERT_EQ(model.system.viscous_damping.nonZeros(), 1);
  FrfRequest req;
  req.input_dofs = req.output_dofs = {2};
  const double f = 40.0, w = kTwoPi * f;
  const cd h = 1.0 / cd(3e5 - w * w * 3.0, w * 90.0);
  const FrfResult r = DirectResponse(model.system).Solve(f, req);
  EXPECT_LT(std::abs(r.receptance(0, 0) - h), 1e-10 * std::abs(h));
  k.damping[2] = -1;
  d.springs = {k};
  EXPECT_THROW(BuildModel(Mesh{}, d), InputError);
}

}  // namespace solve_viscous_test
}  // namespace nvh
