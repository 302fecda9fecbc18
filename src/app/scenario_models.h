// The models of one scenario run: its loaded meshes with their snapped named points, the FE
// models built from them on first use (shared by the analyses that follow), the lumped models,
// and the stiffness laws that suspension analyses publish for the springs of later FE models.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "analysis/mode_source.h"
#include "app/scenario/fe_model_keys.h"
#include "core/progress.h"
#include "mesh/load.h"
#include "mesh/mesh.h"

namespace nvh {

struct Scenario;
struct MeshSettings;
struct BuiltModel;
struct LumpedModel;

struct LoadedModel {
  const MeshSettings* spec = nullptr;
  LoadedMesh loaded;
  std::vector<NamedPoint> points;  // the mesh's named points, snapped
};

// Loads a scenario mesh (refined `refine` times), checks its parts against [mesh.parts] and
// snaps its points (the sidecar file's and the scenario's). InputError names the file, part or
// point.
LoadedModel LoadScenarioMesh(const Scenario& sc, const MeshSettings& spec, ProgressSink& progress);

// The named points of a mesh (sidecar file and scenario) snapped to `mesh`.
std::vector<NamedPoint> SnapScenarioPoints(const Scenario& sc, const MeshSettings& spec,
                                           const Mesh& mesh);

// An FE model of a mesh refined further, for convergence studies (not cached, not shared).
struct RefinedModel {
  Mesh mesh;
  std::unique_ptr<BuiltModel> model;
};

class ScenarioModels {
 public:
  // cache: where eigen solves are looked up and kept between runs (null: none).
  ScenarioModels(const Scenario& sc, std::vector<LoadedModel> meshes,
                 ContentStore* cache = nullptr);
  ~ScenarioModels();

  const Scenario& scenario() const { return sc_; }
  const std::vector<LoadedModel>& meshes() const { return meshes_; }
  // The mesh named `mesh` (names are validated by the scenario parser).
  const LoadedModel& Loaded(const std::string& mesh) const;

  // The FE model of a mesh, built on first use with the laws published so far. shells_only:
  // the bare shell structure without the mesh's springs, beams, masses, spiders and fixed
  // points (free-free modes of the frame).
  const BuiltModel& Fe(const std::string& mesh, ProgressSink& progress, bool shells_only = false);
  // The same model on the mesh refined `levels` more times (1-to-4 subdivisions), points snapped
  // again; built on every call.
  RefinedModel BuildRefined(const std::string& mesh, ProgressSink& progress, bool shells_only,
                            int levels);

  // The modes of the FE models, one eigen solve per model: ExpectModes announces, before any
  // analysis runs, each solve an analysis will ask modes() for.
  void ExpectModes(const std::string& mesh, bool shells_only, const ModalOptions& options);
  ModeSource& modes() { return modes_; }
  int eigen_solves() const { return modes_.solves(); }
  int cached_eigen_solves() const { return modes_.cache_hits(); }

  // [[lumped_model]] by name.
  const std::map<std::string, LumpedModel>& Lumped() const;

  // Laws of suspension_element analyses by name and element model, for [[mesh.spring]]
  // entries that name one. Published before later FE models are built.
  SuspensionLawMap& laws() { return laws_; }

 private:
  std::unique_ptr<BuiltModel> Build(const LoadedModel& m, const Mesh& mesh,
                                    std::vector<NamedPoint> points, bool shells_only) const;

  const Scenario& sc_;
  std::vector<LoadedModel> meshes_;
  std::map<std::string, std::unique_ptr<BuiltModel>> built_;
  SuspensionLawMap laws_;
  SharedModes modes_;
};

}  // namespace nvh
