// `coach_ride` keys: the shipped coach data file reads into the same parameters as the analysis
// layer's LhbCoachParameters() (the two are kept equal), and bad input names file:line:key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/analysis_rows.h"
#include "config/toml_reader.h"
#include "core/error.h"

namespace nvh {
namespace app_scenario_coach_ride_keys_test {

namespace fs = std::filesystem;
const fs::path kScenarios = fs::path(NVH_SOURCE_DIR) / "scenarios";
const fs::path kOut = fs::path(NVH_TEST_OUTPUT_DIR) / "coach_ride_keys";

CoachRideSettings ParseFile(const fs::path& file) {
  const TomlDocument root = ParseTomlFile(file.string());
  TableReader t(root, file.string(), "");
  auto analyses = t.Tables("analysis");
  analyses.at(0).String("type");
  return ParseCoachRideKeys(analyses.at(0), KeyContext{"", file.parent_path()});
}

std::string ErrorOf(const fs::path& file) {
  try {
    ParseFile(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string Read(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes the shipped scenario and data file into kOut with `from` replaced by `to` in one of
// them; returns the scenario's path.
fs::path Variant(const std::string& name, bool in_data, const std::string& from,
                 const std::string& to) {
  const fs::path dir = kOut / name;
  fs::create_directories(dir / "data");
  std::string scenario = Read(kScenarios / "lhb_coach_ride.toml");
  std::string data = Read(kScenarios / "data" / "lhb_coach.toml");
  std::string& text = in_data ? data : scenario;
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  std::ofstream(dir / "lhb_coach_ride.toml") << scenario;
  std::ofstream(dir / "data" / "lhb_coach.toml") << data;
  return dir / "lhb_coach_ride.toml";
}

TEST(CoachRideKeys, ShippedDataFileIsTheAnalysisLayersCoach) {
  const CoachRideSettings s = ParseFile(kScenarios / "lhb_coach_ride.toml");
  const CoachParameters a = s.coach, b = LhbCoachParameters();
  EXPECT_EQ(a.youngs_modulus, b.youngs_modulus);
  EXPECT_EQ(a.shear_modulus, b.shear_modulus);
  EXPECT_EQ(a.loss_factor, b.loss_factor);
  EXPECT_EQ(a.lateral_half_span, b.lateral_half_span);
  EXPECT_EQ(a.body.area, b.body.area);
  EXPECT_EQ(a.body.i_vertical, b.body.i_vertical);
  EXPECT_EQ(a.body.i_lateral, b.body.i_lateral);
  EXPECT_EQ(a.body.density, b.body.density);
  EXPECT_EQ(a.bogie.area, b.bogie.area);
  EXPECT_EQ(a.bogie.i_vertical, b.bogie.i_vertical);
  EXPECT_EQ(a.bogie.i_lateral, b.bogie.i_lateral);
  EXPECT_EQ(a.bogie.density, b.bogie.density);
  ASSERT_EQ(a.stations.size(), b.stations.size());
  for (size_t i = 0; i < a.stations.size(); ++i) {
    EXPECT_EQ(a.stations[i].name, b.stations[i].name);
    EXPECT_NEAR(a.stations[i].x, b.stations[i].x, 1e-12) << a.stations[i].name;
    EXPECT_EQ(a.stations[i].segment, b.stations[i].segment);
  }
  ASSERT_EQ(a.equipment.size(), b.equipment.size());
  for (size_t i = 0; i < a.equipment.size(); ++i) {
    EXPECT_EQ(a.equipment[i].name, b.equipment[i].name);
    EXPECT_EQ(a.equipment[i].parameter, b.equipment[i].parameter);
    EXPECT_EQ(a.equipment[i].mass, b.equipment[i].mass);
    EXPECT_EQ(a.equipment[i].station, b.equipment[i].station);
  }
  EXPECT_EQ(a.pivot_stations[0], b.pivot_stations[0]);
  EXPECT_EQ(a.pivot_stations[1], b.pivot_stations[1]);
  EXPECT_EQ(a.bolster_mass, b.bolster_mass);
  EXPECT_EQ(a.wheelset_mass, b.wheelset_mass);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(a.bogie_half[i], b.bogie_half[i]);
    EXPECT_EQ(a.primary_vertical[i], b.primary_vertical[i]);
    EXPECT_NEAR(a.contact_vertical[i], b.contact_vertical[i], 1e-9 * b.contact_vertical[i]);
  }
  EXPECT_EQ(a.secondary_vertical[0], b.secondary_vertical[0]);
  EXPECT_EQ(a.secondary_vertical[1], b.secondary_vertical[1]);
  EXPECT_EQ(a.primary_damper, b.primary_damper);
  EXPECT_EQ(a.secondary_damper, b.secondary_damper);
  EXPECT_EQ(a.primary_lateral, b.primary_lateral);
  EXPECT_EQ(a.secondary_lateral, b.secondary_lateral);
  EXPECT_EQ(a.contact_lateral, b.contact_lateral);
  // The scenario's own keys.
  EXPECT_NEAR(s.speed, 25.0, 1e-12);
  EXPECT_EQ(s.sensitivity_wheels, (std::vector<int>{0, 3}));
  ASSERT_TRUE(s.study.has_value());
  EXPECT_EQ(s.study->equipment, "tu_bb");
}

TEST(CoachRideKeys, BadInputNamesFileLineKey) {
  const std::string typo = ErrorOf(Variant("typo", true, "wheelset_mass_kg = 1600",
                                           "wheelset_mass_kg = 1600\nwheelset_mas_kg = 1"));
  EXPECT_NE(typo.find("lhb_coach.toml:"), std::string::npos) << typo;
  EXPECT_NE(typo.find("coach.wheelset_mas_kg"), std::string::npos) << typo;
  const std::string point =
      ErrorOf(Variant("point", false, "\"tu_bb\", \"bio_tank_2\"", "\"tu_bx\", \"bio_tank_2\""));
  EXPECT_NE(point.find("body_points"), std::string::npos) << point;
  EXPECT_NE(point.find("tu_bx"), std::string::npos) << point;
  const std::string station =
      ErrorOf(Variant("station", true, "station = \"ust_3\"", "station = \"ust_9\""));
  EXPECT_NE(station.find("ust_9"), std::string::npos) << station;
  const std::string parameter = ErrorOf(
      Variant("parameter", false, "wheels = [1, 4]", "wheels = [1, 4]\nparameters = [\"h99\"]"));
  EXPECT_NE(parameter.find("sensitivity.parameters"), std::string::npos) << parameter;
  EXPECT_NE(parameter.find("h99"), std::string::npos) << parameter;
  const std::string file = ErrorOf(Variant("file", false, "coach_file = \"data/lhb_coach.toml\"",
                                           "coach_file = \"data/none.toml\""));
  EXPECT_NE(file.find("coach_file"), std::string::npos) << file;
}

}  // namespace app_scenario_coach_ride_keys_test
}  // namespace nvh
