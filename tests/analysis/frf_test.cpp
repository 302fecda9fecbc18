// Tests of analysis `frf` on the folded plate held at one corner (all six DOFs of that node
// fixed): the direct FRF runs through with one curve per input/output pair and one support
// curve per fixed DOF, labelled as the report labels them; the reduced model agrees with it; an
// unknown point is an input error naming it.
#include "analysis/frf.h"

#include <gtest/gtest.h>

#include "analysis/mode_source.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "analysis/fe_plate_support.h"
#include "core/error.h"

namespace nvh {
namespace analysis_frf_test {

FrfSettings TipSettings() {
  FrfSettings s;
  s.where = "frf_test.toml:1:analysis[0]";
  s.name = "tip";
  s.mesh = "plate";
  s.f_lo_hz = 10;
  s.f_hi_hz = 100;
  s.df_hz = 10;
  s.direct = true;
  s.inputs = {{"corner_b", 2}};
  s.outputs = {{"corner_b", 2}};
  return s;
}

TEST(Frf, DirectFrfOfThePlateHeldAtOneCorner) {
  const Mesh mesh = test::FoldedPlateMesh();
  const std::vector<FixSpec> fixes = {{"corner_a", {true, true, true, true, true, true}}};
  const BuiltModel model = test::FoldedPlateModel(mesh, fixes);
  NullProgress progress;
  DirectModes modes;
  const FrfAnalysisResult r = RunFrf(TipSettings(), model, fixes, modes, progress);
  EXPECT_TRUE(r.direct);
  EXPECT_EQ(r.basis_size, 0);
  ASSERT_EQ(r.frequency_hz.size(), 10u);  // 10, 20, ..., 100 Hz
  EXPECT_EQ(r.frequency_hz.front(), 10.0);
  EXPECT_EQ(r.frequency_hz.back(), 100.0);
  ASSERT_EQ(r.inputs.size(), 1u);
  const FrfInputResponse& in = r.inputs.front();
  EXPECT_EQ(in.input, "corner_b:uz");
  ASSERT_EQ(in.outputs.size(), 1u);
  EXPECT_EQ(in.outputs.front().output, "corner_b:uz");
  EXPECT_EQ(in.outputs.front().receptance.size(), 10u);
  const std::vector<std::string> labels = {"corner_a:ux", "corner_a:uy", "corner_a:uz",
                                           "corner_a:rx", "corner_a:ry", "corner_a:rz"};
  ASSERT_EQ(in.supports.size(), labels.size());
  for (size_t s = 0; s < labels.size(); ++s) EXPECT_EQ(in.supports[s].support, labels[s]);
  // The peak is the largest level of the curve, at its frequency.
  const FrfOutputCurve& o = in.outputs.front();
  const auto peak = std::max_element(o.accelerance_db.begin(), o.accelerance_db.end());
  EXPECT_EQ(o.peak_accelerance_db, *peak);
  EXPECT_EQ(o.peak_frequency_hz,
            r.frequency_hz[static_cast<size_t>(peak - o.accelerance_db.begin())]);
}

// Second method: the reduced model (modes to 1.5 x the top frequency plus residual vectors) on
// this small model reproduces the direct solve.
TEST(Frf, ReducedModelAgreesWithDirectSolve) {
  const Mesh mesh = test::FoldedPlateMesh();
  const std::vector<FixSpec> fixes = {{"corner_a", {true, true, true, true, true, true}}};
  const BuiltModel model = test::FoldedPlateModel(mesh, fixes);
  NullProgress progress;
  DirectModes modes;
  FrfSettings s = TipSettings();
  const FrfAnalysisResult direct = RunFrf(s, model, fixes, modes, progress);
  s.direct = false;
  const FrfAnalysisResult reduced = RunFrf(s, model, fixes, modes, progress);
  EXPECT_FALSE(reduced.direct);
  EXPECT_GT(reduced.basis_size, 0);
  const FrfOutputCurve& a = direct.inputs.front().outputs.front();
  const FrfOutputCurve& b = reduced.inputs.front().outputs.front();
  for (size_t k = 0; k < a.receptance.size(); ++k)
    EXPECT_NEAR(std::abs(b.receptance[k] - a.receptance[k]), 0.0, 1e-3 * std::abs(a.receptance[k]))
        << k;
}

TEST(Frf, UnknownPointNamesIt) {
  const Mesh mesh = test::FoldedPlateMesh();
  const BuiltModel model = test::FoldedPlateModel(mesh);
  FrfSettings s = TipSettings();
  s.inputs = {{"nowhere", 2}};
  s.outputs = {{"nowhere", 2}};
  NullProgress progress;
  DirectModes modes;
  try {
    RunFrf(s, model, {}, modes, progress);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("frf_test.toml:1:analysis[0].input"), std::string::npos) << what;
    EXPECT_NE(what.find("no named point 'nowhere'"), std::string::npos) << what;
  }
}

}  // namespace analysis_frf_test
}  // namespace nvh
