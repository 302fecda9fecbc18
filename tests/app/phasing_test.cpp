// The [[lumped_model]] scenario objects and analysis `phasing` on a lumped model in the app,
// driven through TableReader exactly as the scenario parser drives them: the keys (errors name
// file:line:key), and the report section of a run on the parsed models. The physics on the same
// file: tests/analysis/phasing_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "app/analysis_output.h"
#include "app/analysis_rows.h"
#include "app/lumped_keys_support.h"
#include "app/present/phasing_common.h"
#include "app/scenario/lumped_model_keys.h"
#include "app/scenario/scenario.h"
#include "app/scenario_models.h"
#include "config/toml_reader.h"
#include "core/error.h"
#include "model/lumped_model.h"

namespace nvh {
namespace app_phasing_test {

namespace fs = std::filesystem;
const fs::path kData = fs::path(NVH_TEST_DATA_DIR) / "app";

using ParsedFile = test::ParsedLumpedFile;
using test::ReadLumpedModels;

ParsedFile ReadModels(const fs::path& file) {
  return ReadLumpedModels(file);
}

PhasingSettings ReadAnalysis(const ParsedFile& p, const fs::path& file, size_t index) {
  return test::ReadAnalysisKeys(p, file, index, "phasing", ParsePhasingKeys);
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

// Every number in the tree is finite (results.json refuses non-finite numbers).
void ExpectAllFinite(const ResultValue& v, const std::string& path, int& count) {
  if (v.kind() == ResultValue::Kind::kNumber) {
    ++count;
    ASSERT_TRUE(std::isfinite(v.AsNumber())) << path;
  }
  for (size_t i = 0; i < v.Size(); ++i)
    ExpectAllFinite(
        v.At(i),
        path + "/" + (v.kind() == ResultValue::Kind::kObject ? v.KeyAt(i) : std::to_string(i)),
        count);
}

// Second method: the same model built in code (Seed002HalfVehicle(), analysis layer) must give
// the same assembled M, K and H as the data file read through TableReader.
TEST(PhasingAnalysis, DataFileThroughTableReaderEqualsBuilder) {
  const ParsedFile p = ReadModels(kData / "phasing_seed002.toml");
  ASSERT_EQ(p.models.count("seed002_half_vehicle"), 1u);
  const AssembledLumped file = AssembleLumped(p.models.at("seed002_half_vehicle"));
  const AssembledLumped code = AssembleLumped(Seed002HalfVehicle());
  EXPECT_EQ(file.dof_names, code.dof_names);
  EXPECT_EQ(file.excitation_names, code.excitation_names);
  EXPECT_EQ(file.free, code.free);
  // The file and the builder hold the same decimal values (3 significant digits): equal up to
  // the rounding of summing the same terms, hence 1e-12 relative.
  EXPECT_LT((file.mass - code.mass).cwiseAbs().maxCoeff(), 1e-12 * code.mass.cwiseAbs().maxCoeff());
  EXPECT_LT((file.stiffness - code.stiffness).cwiseAbs().maxCoeff(),
            1e-12 * code.stiffness.cwiseAbs().maxCoeff());
  EXPECT_LT((file.loss - code.loss).cwiseAbs().maxCoeff(), 1e-12 * code.loss.cwiseAbs().maxCoeff());
}

// The report section of the seed 002 run: every key, finite numbers, the tables and charts. The
// numbers themselves (Table 2, spindle DOFs, flags, measured runs) are checked on the result in
// tests/analysis/phasing_test.cpp.
TEST(PhasingAnalysis, Seed002ReportSection) {
  const fs::path file = kData / "phasing_seed002.toml";
  const ParsedFile p = ReadModels(file);
  const PhasingSettings a = ReadAnalysis(p, file, 0);
  const Scenario sc;
  ScenarioModels models(sc, {});
  ResultValue results = ResultValue::Object();
  AnalysisOutput out;
  Presentation present{models, results, out};
  PresentPhasing(a, RunPhasing(a, p.models), present);
  const ResultValue* r = results["phasing"].Find("seed002_half_vehicle");
  ASSERT_NE(r, nullptr);
  for (const char* key : {"natural_frequencies_hz", "modal_loss_factors", "frequency_hz",
                          "phases_deg", "spindle_modes", "modal_forces", "points", "measured_runs"})
    EXPECT_NE(r->Find(key), nullptr) << key;
  // 30..600 Hz at 1 Hz: 571 base lines, and the adaptive grid's lines around the lightly damped
  // 82 Hz pair (eta 0.03: f eta / 4 = 0.6 Hz < 1 Hz); 5 cases per point.
  const size_t lines = r->Find("frequency_hz")->Size();
  EXPECT_GT(lines, 571u);
  ASSERT_NE(r->Find("grid"), nullptr);
  EXPECT_EQ(r->Find("grid")->Find("base_lines")->AsNumber(), 571);
  EXPECT_EQ(r->Find("grid")->Find("under_resolved_peaks")->Size(), 0u);
  EXPECT_EQ(r->Find("resolution_warnings")->Size(), 0u);
  const ResultValue& pts = *r->Find("points");
  ASSERT_EQ(pts.Size(), 5u);
  for (size_t i = 0; i < pts.Size(); ++i) {
    const ResultValue& pt = pts.At(i);
    ASSERT_EQ(pt.Find("levels_db")->Size(), 5u) << pts.KeyAt(i);
    EXPECT_EQ(pt.Find("levels_db")->At(0).Size(), lines) << pts.KeyAt(i);
    for (const char* key : {"envelope", "largest_delta_db", "largest_delta_frequency_hz",
                            "floor_reached", "floor_limited", "uncovered_bands_hz"})
      EXPECT_NE(pt.Find(key), nullptr) << pts.KeyAt(i) << "." << key;
  }

  int count = 0;
  ExpectAllFinite(results, "", count);
  EXPECT_GT(count, 5 * 5 * 571);

  // Tables 2 and 3, the point table, the measured table; a levels chart per point, a hatch plot
  // per non-flagged point (3), one for the measured runs; every chart with its data.
  EXPECT_EQ(out.tables.size(), 4u);
  EXPECT_EQ(out.charts.size(), 5u + 3u + 1u);
  for (const ChartRequest& c : out.charts) EXPECT_FALSE(c.data_csv.empty()) << c.name;
  EXPECT_EQ(out.notices.size(), 1u);
  // Every level chart of the model says its input (seed 002's unit amplitude, 1 m at z_1 and
  // z_2) in its title and caption; the measured runs' levels are as in their files.
  for (const ChartRequest& c : out.charts) {
    if (c.name.find("measured") != std::string::npos) continue;
    const std::string title = std::holds_alternative<LineChart>(c.chart)
                                  ? std::get<LineChart>(c.chart).title
                                  : std::get<HatchPlot>(c.chart).title;
    EXPECT_NE(title.find("(A = 1 m each side)"), std::string::npos) << c.name << ": " << title;
    EXPECT_NE(c.caption.find("enforced displacement of amplitude A = 1 m at each side"),
              std::string::npos)
        << c.name;
  }
  EXPECT_NE(out.tables.at(2).caption.find("A = 1 m"), std::string::npos);
}

TEST(PhasingAnalysis, AmplitudesReadWithAnSiPrefix) {
  EXPECT_EQ(AmplitudeText(1e-5, "m"), "10 µm");
  EXPECT_EQ(AmplitudeText(1.0, "m"), "1 m");
  EXPECT_EQ(AmplitudeText(2.5e-3, "m"), "2.5 mm");
  EXPECT_EQ(AmplitudeText(3e-9, "m"), "3 nm");
  EXPECT_EQ(AmplitudeText(2.0, "m"), "2 m");
  EXPECT_EQ(AmplitudeText(500, "N"), "500 N");
  EXPECT_EQ(AmplitudeText(0.01, "rad"), "0.01 rad");
}

TEST(PhasingAnalysis, UnknownDofInSpringNamesFileLineKey) {
  const std::string e = ErrorOf([] { ReadModels(kData / "phasing_bad_model.toml"); });
  EXPECT_NE(e.find("phasing_bad_model.toml:22:lumped_model[0].spring[1].b.dof"), std::string::npos)
      << e;
  EXPECT_NE(e.find("x3"), std::string::npos) << e;
}

TEST(PhasingAnalysis, UnknownModelNameNamesModelKey) {
  const fs::path file = kData / "phasing_bad_analysis.toml";
  const ParsedFile p = ReadModels(file);
  const PhasingSettings a = ReadAnalysis(p, file, 0);
  const std::string e = ErrorOf([&] { RunPhasing(a, p.models); });
  EXPECT_NE(e.find("phasing_bad_analysis.toml:23:analysis[0].model"), std::string::npos) << e;
  EXPECT_NE(e.find("three_mass"), std::string::npos) << e;
}

TEST(PhasingAnalysis, EmptyPhaseListNamesKey) {
  const fs::path file = kData / "phasing_bad_analysis.toml";
  const ParsedFile p = ReadModels(file);
  const std::string e = ErrorOf([&] { ReadAnalysis(p, file, 1); });
  EXPECT_NE(e.find("phasing_bad_analysis.toml:28:analysis[1].phases_deg"), std::string::npos) << e;
}

TEST(PhasingAnalysis, InvertedFrequencyRangeNamesKey) {
  const fs::path file = kData / "phasing_bad_analysis.toml";
  const ParsedFile p = ReadModels(file);
  const std::string e = ErrorOf([&] { ReadAnalysis(p, file, 2); });
  EXPECT_NE(e.find("phasing_bad_analysis.toml:34:analysis[2].f_max_hz"), std::string::npos) << e;
}

}  // namespace app_phasing_test
}  // namespace nvh
