// Mesh-convergence study of natural frequencies: Richardson's extrapolation and observed order
// on sequences of known form, the flags, pairing by shape through a mode swap; then the study on
// a simply supported plate against Kirchhoff's closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/mode_convergence.h"
#include "core/progress.h"
#include "mesh/refine.h"
#include "model/model_builder.h"
#include "model/model_test_support.h"

namespace nvh {
namespace analysis_mode_convergence_test {

// One level with modes of the given frequencies and shapes (translations at two base nodes).
LevelModes Level(int level, std::vector<double> f, std::vector<std::vector<double>> shapes) {
  LevelModes l;
  l.level = level;
  l.dof_count = 100 * (level + 1);
  l.mesh_nodes = 10 * (level + 1);
  l.frequencies_hz = std::move(f);
  l.translations = std::move(shapes);
  return l;
}

const std::vector<double> kShapeA{1, 0, 0, 0, 0, 1}, kShapeB{0, 1, 0, 1, 0, 0};

TEST(ModeConvergence, SecondOrderSequenceExtrapolatesExactly) {
  // f(h) = 100 + 8 h^2 at h = 1, 1/2, 1/4: order 2, limit 100 (both exact in the formula).
  const std::vector<LevelModes> levels = {
      Level(0, {108.0}, {kShapeA}), Level(1, {102.0}, {kShapeA}), Level(2, {100.5}, {kShapeA})};
  const ModeConvergenceResult r = CompareLevels(levels, 0.01);
  ASSERT_EQ(r.modes.size(), 1u);
  const ModeConvergenceRow& m = r.modes[0];
  EXPECT_NEAR(m.observed_order, 2.0, 1e-12);
  EXPECT_NEAR(m.extrapolated_hz, 100.0, 1e-12);
  EXPECT_NEAR(m.estimated_error, 0.005, 1e-12);  // |100 - 100.5| / 100
  EXPECT_NEAR(m.change[2], -1.5 / 102.0, 1e-15);
  EXPECT_TRUE(m.paired && m.monotonic && m.converging && m.settled);
  EXPECT_EQ(r.dof_counts, (std::vector<int>{100, 200, 300}));
  // The same mode against a tighter tolerance is not settled.
  EXPECT_FALSE(CompareLevels(levels, 0.001).modes[0].settled);
}

TEST(ModeConvergence, NonMonotonicAndDivergingModesAreFlagged) {
  const ModeConvergenceRow wobble =
      CompareLevels(
          {Level(0, {108.0}, {kShapeA}), Level(1, {99.0}, {kShapeA}), Level(2, {100.5}, {kShapeA})},
          0.5)
          .modes[0];
  EXPECT_FALSE(wobble.monotonic);
  EXPECT_FALSE(wobble.settled);  // even within the loose tolerance
  EXPECT_TRUE(std::isnan(wobble.extrapolated_hz));
  const ModeConvergenceRow diverging =
      CompareLevels({Level(0, {100.0}, {kShapeA}), Level(1, {101.0}, {kShapeA}),
                     Level(2, {103.0}, {kShapeA})},
                    0.5)
          .modes[0];
  EXPECT_FALSE(diverging.converging);
  EXPECT_FALSE(diverging.settled);
}

TEST(ModeConvergence, ModesArePairedByShapeThroughASwap) {
  // On the finer level mode B drops below mode A: the pairing follows the shapes, not the order.
  const ModeConvergenceResult r = CompareLevels(
      {Level(0, {50.0, 52.0}, {kShapeA, kShapeB}), Level(1, {49.0, 49.5}, {kShapeB, kShapeA})},
      0.05);
  ASSERT_EQ(r.modes.size(), 2u);
  EXPECT_EQ(r.modes[0].frequency_hz[1], 49.5);
  EXPECT_EQ(r.modes[1].frequency_hz[1], 49.0);
  EXPECT_EQ(r.modes[0].mac[1], 1.0);
  // A base mode whose shape no finer mode resembles is unpaired, with no estimate.
  const ModeConvergenceRow lost =
      CompareLevels({Level(0, {50.0}, {kShapeA}), Level(1, {49.0}, {kShapeB})}, 0.05).modes[0];
  EXPECT_FALSE(lost.paired);
  EXPECT_TRUE(std::isnan(lost.frequency_hz[1]));
  EXPECT_FALSE(lost.settled);
}

// Simply supported 1 x 0.75 m steel plate, 10 mm, bending DOFs only; the base mesh 4 x 3 cells.
const Material kSteel{210e9, 0.3, 7850, 0.0};

std::unique_ptr<BuiltModel> SimplySupportedPlate(int levels) {
  ModelDescription d;
  d.parts["plate"] = {kSteel, 0.01};
  const Mesh mesh = RefineMesh(test::RectangleMesh(1.0, 0.75, 4, 3), levels, "plate");
  auto model = std::make_unique<BuiltModel>(BuildModel(mesh, d));
  StructuralSystem& s = model->system;
  auto all = [](const Vec3&) { return true; };
  auto edge = [](const Vec3& p) {
    return p.x < 1e-9 || p.x > 1 - 1e-9 || p.y < 1e-9 || p.y > 0.75 - 1e-9;
  };
  for (int dof : {0, 1, 5}) test::AddFixed(s, test::DofsWhere(s, dof, all));
  test::AddFixed(s, test::DofsWhere(s, 2, edge));
  return model;
}

TEST(ModeConvergence, SimplySupportedPlateExtrapolatesTowardsKirchhoff) {
  const std::unique_ptr<BuiltModel> base = SimplySupportedPlate(0);
  // Kirchhoff: f_mn = pi / 2 (m^2/a^2 + n^2/b^2) sqrt(D / (rho t)); the first mode is (1, 1).
  const double d = kSteel.youngs_modulus * 1e-6 / (12 * (1 - 0.09));
  const double exact = M_PI / 2 * (1.0 + 1 / 0.5625) * std::sqrt(d / (kSteel.density * 0.01));
  ModalOptions options;
  options.max_frequency_hz = 1.5 * exact;  // the first mode only
  const ModalResult base_modes = ComputeModes(base->system, options);
  NullProgress progress;
  const ModeConvergenceResult r = RunModeConvergence({0, 1, 2}, 0.01, options, *base, base_modes,
                                                     SimplySupportedPlate, progress);
  ASSERT_GE(r.modes.size(), 1u);
  const ModeConvergenceRow& m = r.modes[0];
  ASSERT_TRUE(m.paired);
  EXPECT_GT(m.mac[2], 0.99);  // the (1, 1) mode on the base nodes at every level
  // The DKT's frequencies converge at second order in the element size (Batoz et al. 1980):
  // the observed order of the 4x3 / 8x6 / 16x12 sequence lies near 2.
  EXPECT_GT(m.observed_order, 1.5);
  EXPECT_LT(m.observed_order, 2.5);
  // Removing the leading error term brings the estimate closer to the exact value than the
  // finest level, and the error estimate bounds the finest level's true error within 2x.
  const double finest_error = std::abs(m.frequency_hz[2] / exact - 1);
  EXPECT_LT(std::abs(m.extrapolated_hz / exact - 1), finest_error);
  EXPECT_GT(m.estimated_error, 0.5 * finest_error);
  EXPECT_LT(m.estimated_error, 2.0 * finest_error);
}

}  // namespace analysis_mode_convergence_test
}  // namespace nvh
