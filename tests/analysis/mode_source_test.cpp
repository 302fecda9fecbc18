// SharedModes: the analyses of one model share one eigen solve; a lower range is the prefix of
// the shared one and agrees with a solve of its own.
#include "analysis/mode_source.h"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/fe_plate_support.h"

namespace nvh {
namespace analysis_mode_source_test {

ModalOptions UpTo(double max_hz, double reference_hz = 0) {
  ModalOptions o;
  o.max_frequency_hz = max_hz;
  o.reference_frequency_hz = reference_hz;
  return o;
}

// The free folded plate: 6 rigid and a few tens of elastic modes below 1 kHz.
class SharedModesTest : public ::testing::Test {
 protected:
  Mesh mesh = test::FoldedPlateMesh();
  BuiltModel model = test::FoldedPlateModel(mesh);
};

TEST_F(SharedModesTest, OneSolveServesTheLowerRangeAsItsPrefix) {
  SharedModes shared;
  shared.Expect("plate", UpTo(400, 30));
  shared.Expect("plate", UpTo(1000, 44.75));
  shared.Bind("plate", model.system);
  const auto low = shared.Modes(model.system, UpTo(400, 30));
  const auto high = shared.Modes(model.system, UpTo(1000, 44.75));
  EXPECT_EQ(shared.solves(), 1);
  // The union's reference frequency is the lowest one asked for.
  EXPECT_EQ(high->reference_frequency_hz, 30);
  EXPECT_EQ(low->reference_frequency_hz, 30);
  ASSERT_GT(high->frequencies_hz.size(), low->frequencies_hz.size());
  EXPECT_LE(low->frequencies_hz.back(), 400);
  EXPECT_GT(high->frequencies_hz[low->frequencies_hz.size()], 400);
  for (size_t j = 0; j < low->frequencies_hz.size(); ++j) {
    EXPECT_EQ(low->frequencies_hz[j], high->frequencies_hz[j]);
    EXPECT_EQ(low->shapes.col(static_cast<Eigen::Index>(j)),
              high->shapes.col(static_cast<Eigen::Index>(j)));
  }
  EXPECT_EQ(low->rigid_body_count, 6);
  EXPECT_EQ(low->effective_mass_fraction.rows(),
            static_cast<Eigen::Index>(low->frequencies_hz.size()));

  // A solve of its own (other shifts and slices) finds the same modes: frequencies to 1e-8
  // relative, far inside what a Lanczos tolerance of 1e-10 on the transformed eigenvalues allows
  // and far below any physical difference.
  const ModalResult own = ComputeModes(model.system, UpTo(400, 30));
  ASSERT_EQ(own.frequencies_hz.size(), low->frequencies_hz.size());
  for (size_t j = 6; j < own.frequencies_hz.size(); ++j)
    EXPECT_NEAR(low->frequencies_hz[j], own.frequencies_hz[j], 1e-8 * own.frequencies_hz[j]);
}

TEST_F(SharedModesTest, AnUnannouncedLargerRequestIsSolvedAgainAndKept) {
  SharedModes shared;
  shared.Expect("plate", UpTo(400));
  shared.Bind("plate", model.system);
  const size_t n400 = shared.Modes(model.system, UpTo(400))->frequencies_hz.size();
  EXPECT_EQ(shared.solves(), 1);
  const size_t n1000 = shared.Modes(model.system, UpTo(1000))->frequencies_hz.size();
  EXPECT_EQ(shared.solves(), 2);
  EXPECT_GT(n1000, n400);
  EXPECT_EQ(shared.Modes(model.system, UpTo(400))->frequencies_hz.size(), n400);
  EXPECT_EQ(shared.solves(), 2);
}

TEST_F(SharedModesTest, OtherSolverSettingsAreNotShared) {
  SharedModes shared;
  shared.Expect("plate", UpTo(1000));
  shared.Bind("plate", model.system);
  shared.Modes(model.system, UpTo(1000));
  ModalOptions coarse = UpTo(400);
  coarse.tolerance = 1e-6;
  shared.Modes(model.system, coarse);
  EXPECT_EQ(shared.solves(), 2);
}

TEST_F(SharedModesTest, AModelNobodyAnnouncedIsSolvedEachTime) {
  SharedModes shared;
  shared.Modes(model.system, UpTo(400));
  shared.Modes(model.system, UpTo(400));
  EXPECT_EQ(shared.solves(), 2);
}

}  // namespace analysis_mode_source_test
}  // namespace nvh
