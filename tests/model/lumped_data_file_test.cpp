// The shipped data files scenarios/data/seed002_half_vehicle*.toml must describe the same model
// as the builder Seed002HalfVehicle() (default set) and Seed002PrintedTable1() (printed set).
// This test reads them with toml++ directly (the app's scenario parser is separate) and compares
// the assembled matrices, so a drift between file and code fails here.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <toml++/toml.h>

#include "model/lumped_model.h"

namespace nvh {
namespace model_lumped_data_file_test {

SpringEnd ReadEnd(const toml::table& t) {
  SpringEnd e;
  e.dof = t["dof"].value_or(std::string());
  e.rotation = t["rotation"].value_or(std::string());
  e.lever_arm = t["lever_arm"].value_or(0.0);
  return e;
}

LumpedModel ReadModel(const std::filesystem::path& path) {
  const toml::table root = toml::parse_file(path.string());
  const toml::table& lm = *root["lumped_model"].as_table();
  LumpedModel m;
  m.where = path.filename().string();
  for (const toml::node& n : *lm["dof"].as_array()) {
    const toml::table& t = *n.as_table();
    const std::string kind = t["kind"].value_or(std::string());
    m.dofs.push_back({t["name"].value_or(std::string()),
                      kind == "rotation" ? DofKind::kRotation : DofKind::kTranslation,
                      t["mass"].value_or(0.0)});
  }
  for (const toml::node& n : *lm["spring"].as_array()) {
    const toml::table& t = *n.as_table();
    m.springs.push_back({t["name"].value_or(std::string()), ReadEnd(*t["a"].as_table()),
                         ReadEnd(*t["b"].as_table()), t["stiffness"].value_or(0.0),
                         t["loss_factor"].value_or(0.0)});
  }
  for (const toml::node& n : *lm["excitation"].as_array()) {
    const toml::table& t = *n.as_table();
    const std::string kind = t["kind"].value_or(std::string());
    m.excitations.push_back(
        {t["name"].value_or(std::string()), t["dof"].value_or(std::string()),
         kind == "force" ? ExcitationKind::kForce : ExcitationKind::kDisplacement});
  }
  return m;
}

void ExpectSameModel(const std::string& file, const HalfVehicleParameters& p) {
  const std::filesystem::path path =
      std::filesystem::path(NVH_SOURCE_DIR) / "scenarios" / "data" / file;
  const AssembledLumped from_file = AssembleLumped(ReadModel(path));
  const AssembledLumped from_code = AssembleLumped(Seed002HalfVehicle(p));
  EXPECT_EQ(from_file.dof_names, from_code.dof_names);
  EXPECT_EQ(from_file.excitation_names, from_code.excitation_names);
  // The file prints 4 significant digits of values that have at most 3: exact up to rounding.
  EXPECT_LT((from_file.stiffness - from_code.stiffness).cwiseAbs().maxCoeff(),
            1e-9 * from_code.stiffness.cwiseAbs().maxCoeff())
      << file;
  EXPECT_LT((from_file.loss - from_code.loss).cwiseAbs().maxCoeff(),
            1e-9 * from_code.loss.cwiseAbs().maxCoeff())
      << file;
  EXPECT_LT((from_file.mass - from_code.mass).cwiseAbs().maxCoeff(), 1e-12) << file;
}

TEST(LumpedDataFile, DefaultFileEqualsBuilder) {
  ExpectSameModel("seed002_half_vehicle.toml", HalfVehicleParameters{});
}

TEST(LumpedDataFile, PrintedTable1FileEqualsBuilder) {
  ExpectSameModel("seed002_half_vehicle_table1_printed.toml", Seed002PrintedTable1());
}

}  // namespace model_lumped_data_file_test
}  // namespace nvh
