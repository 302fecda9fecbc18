// Analysis `transient` in the app: its keys read through TableReader as the scenario parser reads
// them (settings, CSV samples, errors naming file:line:key), and a run of a small scenario through
// the real pipeline (the report section, tables and figures). The physics: tests/analysis/
// transient_test.cpp.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "app/analysis_rows.h"
#include "app/lumped_keys_support.h"
#include "app/scenario/lumped_model_keys.h"
#include "app/scenario_runner.h"
#include "config/toml_reader.h"
#include "core/error.h"
#include "core/paths.h"
#include "report/figures.h"

namespace nvh {
namespace app_transient_test {

namespace fs = std::filesystem;
const fs::path kData = fs::path(NVH_TEST_DATA_DIR) / "app";

using Parsed = test::ParsedLumpedFile;

Parsed ReadModels(const fs::path& file) {
  return test::ReadLumpedModels(file);
}

TransientSettings ReadAnalysis(const Parsed& p, const fs::path& file, size_t index) {
  return test::ReadAnalysisKeys(p, file, index, "transient", ParseTransientKeys);
}

// The message of the InputError that parsing (and, with `run`, running) analysis `index` throws.
std::string ErrorOf(size_t index, bool run) {
  const fs::path file = kData / "transient_bad.toml";
  try {
    const Parsed p = ReadModels(file);
    const TransientSettings s = ReadAnalysis(p, file, index);
    if (run) RunTransient(s, p.models);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(TransientKeys, ReadsTheSettingsAndTheInputs) {
  const fs::path file = kData / "transient_sdof.toml";
  const TransientSettings s = ReadAnalysis(ReadModels(file), file, 0);
  EXPECT_EQ(s.name, "bump");
  EXPECT_EQ(s.model, "sdof");
  EXPECT_EQ(s.alpha, -0.05);
  EXPECT_EQ(s.step_s, 5e-4);
  EXPECT_EQ(s.end_time_s, 0.3);
  EXPECT_EQ(s.hysteretic, HystereticStandIn::kMaxwell);
  EXPECT_EQ(s.band_lo_hz, 2.0);
  EXPECT_EQ(s.band_hi_hz, 50.0);
  EXPECT_EQ(s.output_dofs, (std::vector<std::string>{"x", "base"}));
  EXPECT_EQ(s.output_springs, (std::vector<std::string>{"k"}));
  ASSERT_EQ(s.inputs.size(), 2u);
  EXPECT_EQ(s.inputs[0].shape, InputShape::kRoundedStep);
  EXPECT_EQ(s.inputs[0].amplitude, 0.005);
  EXPECT_EQ(s.inputs[0].gamma, 2.0);
  EXPECT_EQ(s.inputs[0].reference_rad_per_s, 60.0);
  EXPECT_EQ(s.inputs[0].start_s, 0.01);
  EXPECT_EQ(s.inputs[0].note, "assumed test bump");
  EXPECT_EQ(s.inputs[1].shape, InputShape::kSampled);
  EXPECT_EQ(s.inputs[1].time_s, (std::vector<double>{0.0, 0.05, 0.06, 0.07, 0.3}));
  EXPECT_EQ(s.inputs[1].value, (std::vector<double>{0.0, 0.0, 10.0, 0.0, 0.0}));
  EXPECT_EQ(s.inputs[1].amplitude, 2.0);  // `scale`
  // The sampled force is the natural spline through the samples, times `scale`.
  EXPECT_DOUBLE_EQ(MakeInputHistory(s.inputs[1])->At(0.06).value, 20.0);
}

TEST(TransientKeys, BadKeysNameFileLineKey) {
  const std::string other_shape = ErrorOf(0, false);
  EXPECT_NE(other_shape.find("transient_bad.toml:34:analysis[0].input[0].gamma"), std::string::npos)
      << other_shape;
  EXPECT_NE(other_shape.find("unknown key"), std::string::npos) << other_shape;
  // ReadNumberTable names the CSV's line where the times stop increasing.
  const std::string csv = ErrorOf(1, false);
  EXPECT_NE(csv.find("transient_bad_time.csv:4"), std::string::npos) << csv;
  const std::string band = ErrorOf(2, false);
  EXPECT_NE(band.find("transient_bad.toml:54:analysis[2].hysteretic_band_hz"), std::string::npos)
      << band;
  const std::string excitation = ErrorOf(3, true);
  EXPECT_NE(excitation.find("transient_bad.toml:70:analysis[3].input[0].excitation"),
            std::string::npos)
      << excitation;
  EXPECT_NE(excitation.find("has no excitation 'left_spindle' (it has: road)"), std::string::npos)
      << excitation;
  const std::string refused = ErrorOf(4, true);
  EXPECT_NE(refused.find("analysis[4].hysteretic"), std::string::npos) << refused;
  EXPECT_NE(refused.find("no time-domain form: k."), std::string::npos) << refused;
  const std::string mixed = ErrorOf(5, false);
  EXPECT_NE(mixed.find("transient_bad.toml:95:analysis[5].hysteretic_band_hz"), std::string::npos)
      << mixed;
  const std::string segment = ErrorOf(6, false);
  EXPECT_NE(segment.find("transient_bad.toml:109:analysis[6].spectrogram_segment_s"),
            std::string::npos)
      << segment;
  EXPECT_NE(segment.find("between 4 steps"), std::string::npos) << segment;
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// As tests/app/run_test.cpp: the scenario through RunScenarioFile into the test output folder.
TEST(TransientRun, ReportSectionTablesAndFigures) {
  const fs::path out = fs::path(NVH_TEST_OUTPUT_DIR) / "TransientRun";
  fs::remove_all(out);
  FigureMaker figures;
  RunContext ctx{out, fs::path(NVH_SOURCE_DIR) / "templates", &figures};
  NullProgress progress;
  const ScenarioOutcome o = RunScenarioFile(kData / "transient_sdof.toml", ctx, progress);
  ASSERT_TRUE(o.entry.ok) << o.entry.error;
  const std::string json = Slurp(out / "transient_sdof" / "results.json");
  for (const char* key :
       {"\"transient\"", "\"bump\"", "\"settings\"", "\"inputs\"", "\"natural_frequencies_hz\"",
        "\"integrator\"", "\"stand_ins\"", "\"fit_error\"", "\"time_s\"", "\"dofs\"", "\"springs\"",
        "\"peaks\"", "\"force_n\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  const std::string html = Slurp(out / "transient_sdof" / "index.html");
  EXPECT_NE(html.find("Transient &apos;bump&apos;: HHT-alpha integration"), std::string::npos);
  EXPECT_NE(html.find("assumed test bump"), std::string::npos);
  // The fit over 2-50 Hz keeps no static stiffness and relaxes within 0.8 s: the report says so.
  EXPECT_NE(html.find("cannot hold a static load"), std::string::npos);
  for (const char* fig : {"transient_bump_displacement.png", "transient_bump_displacement.csv",
                          "transient_bump_acceleration.png", "transient_bump_spring_forces.png"})
    EXPECT_TRUE(fs::exists(out / "transient_sdof" / "figures" / fig)) << fig;
}

}  // namespace app_transient_test
}  // namespace nvh
