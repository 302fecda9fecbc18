// The scenario file's content as plain structs (the parser is separate from everything that
// builds or runs models: analyses never read TOML). Schema and units: docs/scenarios.md.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "app/fe_model_spec.h"
#include "app/fe_phasing_analysis.h"
#include "app/frf_analysis.h"
#include "app/modes_analysis.h"
#include "app/phasing_analysis.h"
#include "app/rolling_noise_analysis.h"
#include "app/suspension_analysis.h"
#include "mesh/load.h"
#include "mesh/mesh.h"

namespace nvh {

struct MaterialSpec {
  std::string name;
  double youngs_modulus = 0;  // Pa
  double poisson_ratio = 0;
  double density = 0;         // kg/m^3
  double loss_factor = 0;     // hysteretic, dimensionless
};

struct PartSpec {
  std::string material;   // key into Scenario::materials
  double thickness = 0;   // m
};

struct MeshSpec {
  std::string name;
  std::filesystem::path file;            // resolved against the scenario file's folder
  MeshLoadOptions load;
  std::optional<std::filesystem::path> points_file;
  double max_snap_distance = 0.01;       // m
  std::map<std::string, PartSpec> parts; // part name -> material and thickness; "*" = default
  FeModelInput model;                    // springs, beams, masses, spiders, fixed points
  std::string shell_bending = "kirchhoff";  // "kirchhoff" (DKT) or "mindlin" (shear-flexible)
  std::string shell_junctions = "shared";   // "shared" or "released" drilling at plate junctions
  std::string where;                     // file:line of the [[mesh]] table
};

struct ScenarioPoint {
  NamedPoint point;
  std::string mesh;    // which mesh it snaps to
  std::string where;   // file:line:key for messages
};

// One figure request: rendered views of a mesh.
struct MeshViewFigure {
  std::string mesh;
  std::vector<std::string> cameras;  // iso, top, front, left, right
  int width = 1280;
  int height = 720;
  std::string title;
  bool show_points = true;
  std::string where;
};

using FigureSpec = std::variant<MeshViewFigure>;

// Mesh statistics, part table and point snapping: the report of every mesh-based scenario.
struct MeshSummaryAnalysis {
  std::string where;
};

using AnalysisSpec =
    std::variant<MeshSummaryAnalysis, SuspensionElementAnalysis, ModesAnalysis, FrfAnalysis, PhasingAnalysis,
                 RollingNoiseAnalysis, FePhasingAnalysis>;

struct Scenario {
  std::filesystem::path file;
  std::string stem;          // report folder name: out/<stem>/
  std::string title;
  std::string description;
  bool synthetic = false;    // inputs are synthetic sample data (labelled in the report)
  std::map<std::string, MaterialSpec> materials;
  std::vector<MeshSpec> meshes;
  std::vector<ScenarioPoint> points;   // from the scenario itself (sidecar points are added at load)
  std::map<std::string, LumpedModel> lumped_models;  // [[lumped_model]] by name
  std::vector<AnalysisSpec> analyses;
  std::vector<FigureSpec> figures;
  // Every setting actually used, flattened to "key = value" rows in file order (defaults
  // included), for the report's inputs table.
  std::vector<std::pair<std::string, std::string>> settings;
};

// Parses and validates a scenario file. Unknown keys, wrong types, out-of-range values and
// missing required keys throw InputError naming file:line:key and what was expected.
Scenario LoadScenario(const std::filesystem::path& file);

// Parses a named-point sidecar file (meshes/*.points.toml). Positions are in the file's
// length_unit and are converted to metres then transformed like the mesh.
std::vector<ScenarioPoint> LoadPointsFile(const std::filesystem::path& file, const MeshSpec& mesh);

}  // namespace nvh
