#include "app/scenario_models.h"

#include <set>

#include "app/scenario/scenario.h"
#include "core/error.h"
#include "core/format.h"
#include "mesh/points.h"
#include "mesh/refine.h"
#include "model/model_builder.h"

namespace nvh {
namespace {

// Every mesh part needs a thickness and material; every scenario part must exist in the mesh.
void CheckParts(const MeshSettings& spec, const Mesh& mesh) {
  std::set<std::string> mesh_parts(mesh.part_names.begin(), mesh.part_names.end());
  std::string list;
  for (const auto& p : mesh.part_names) list += (list.empty() ? "" : ", ") + p;
  for (const auto& [name, part] : spec.parts)
    if (name != "*" && !mesh_parts.count(name))
      throw InputError(
          spec.where + ":parts." + name,
          "mesh " + spec.file.string() + " has no part '" + name + "'; its parts are: " + list);
  if (spec.parts.empty()) return;  // geometry-only scenario: no FE properties needed
  for (const auto& p : mesh.part_names)
    if (!spec.parts.count(p) && !spec.parts.count("*"))
      throw InputError(spec.where + ":parts",
                       "mesh part '" + p + "' of " + spec.file.string() +
                           " has no material and thickness (add [mesh.parts." + p +
                           "] or a \"*\" default)");
}

}  // namespace

LoadedModel LoadScenarioMesh(const Scenario& sc, const MeshSettings& spec, ProgressSink& progress) {
  LoadedModel m;
  m.spec = &spec;
  progress.Stage("loading mesh " + spec.file.string());
  m.loaded = LoadMesh(spec.file, spec.load);
  if (spec.refine > 0) {
    m.loaded.mesh = RefineMesh(m.loaded.mesh, spec.refine, spec.where + ":refine");
    m.loaded.stats.vertices = m.loaded.mesh.nodes.size();
    m.loaded.stats.triangles = m.loaded.mesh.triangles.size();
  }
  const MeshStats& s = m.loaded.stats;
  const Vec3 size = s.bounds.Size();
  progress.Stage("mesh " + spec.name + ": " + std::to_string(s.vertices) + " vertices, " +
                 std::to_string(s.triangles) + " triangles, " + std::to_string(s.components) +
                 " component(s), box " + Fmt(size.x, "%.3f") + " x " + Fmt(size.y, "%.3f") + " x " +
                 Fmt(size.z, "%.3f") + " m");
  if (s.components > 1)
    progress.Warning("mesh " + spec.name + " has " + std::to_string(s.components) +
                     " unconnected components");
  CheckParts(spec, m.loaded.mesh);
  m.points = SnapScenarioPoints(sc, spec, m.loaded.mesh);
  return m;
}

std::vector<NamedPoint> SnapScenarioPoints(const Scenario& sc, const MeshSettings& spec,
                                           const Mesh& mesh) {
  std::vector<NamedPoint> snapped;
  std::vector<ScenarioPoint> pts;
  if (spec.points_file) pts = LoadPointsFile(*spec.points_file, spec);
  for (const auto& p : sc.points)
    if (p.mesh == spec.name) pts.push_back(p);
  std::set<std::string> names;
  for (const auto& p : pts) {
    if (!names.insert(p.point.name).second)
      throw InputError(p.where,
                       "point '" + p.point.name + "' is defined twice for mesh " + spec.name);
    std::vector<NamedPoint> one{p.point};
    SnapPoints(mesh, one, spec.max_snap_distance, p.where);
    snapped.push_back(one.front());
  }
  return snapped;
}

ScenarioModels::ScenarioModels(const Scenario& sc, std::vector<LoadedModel> meshes,
                               ContentStore* cache)
    : sc_(sc), meshes_(std::move(meshes)), modes_(cache) {}

ScenarioModels::~ScenarioModels() = default;

const LoadedModel& ScenarioModels::Loaded(const std::string& mesh) const {
  for (const auto& m : meshes_)
    if (m.spec->name == mesh) return m;
  NVH_CHECK(false, "mesh names are validated by the parser");
}

const std::map<std::string, LumpedModel>& ScenarioModels::Lumped() const {
  return sc_.lumped_models;
}

namespace {

std::string ModelKey(const std::string& mesh, bool shells_only) {
  return mesh + (shells_only ? "#shells" : "");
}

}  // namespace

void ScenarioModels::ExpectModes(const std::string& mesh, bool shells_only,
                                 const ModalOptions& options) {
  modes_.Expect(ModelKey(mesh, shells_only), options);
}

const BuiltModel& ScenarioModels::Fe(const std::string& mesh, ProgressSink& progress,
                                     bool shells_only) {
  const std::string key = ModelKey(mesh, shells_only);
  auto it = built_.find(key);
  if (it != built_.end()) return *it->second;
  const LoadedModel& m = Loaded(mesh);
  progress.Stage(std::string("building FE model of ") + mesh +
                 (shells_only ? " (shells only)" : ""));
  auto built = Build(m, m.loaded.mesh, m.points, shells_only);
  progress.Stage("FE model of " + mesh + ": " + std::to_string(built->system.dof_count) + " DOF");
  modes_.Bind(key, built->system);
  return *(built_[key] = std::move(built));
}

RefinedModel ScenarioModels::BuildRefined(const std::string& mesh, ProgressSink& progress,
                                          bool shells_only, int levels) {
  const LoadedModel& m = Loaded(mesh);
  RefinedModel r;
  r.mesh = RefineMesh(m.loaded.mesh, levels, m.spec->where + ":refine");
  progress.Stage("building FE model of " + mesh + " refined " + std::to_string(levels) +
                 " more time(s): " + std::to_string(r.mesh.triangles.size()) + " triangles");
  // Points snap again to the refined mesh; spiders keep their radius and gather more nodes.
  r.model = Build(m, r.mesh, SnapScenarioPoints(sc_, *m.spec, r.mesh), shells_only);
  return r;
}

std::unique_ptr<BuiltModel> ScenarioModels::Build(const LoadedModel& m, const Mesh& mesh,
                                                  std::vector<NamedPoint> points,
                                                  bool shells_only) const {
  if (m.spec->parts.empty())
    throw InputError(m.spec->where + ":parts", "an FE analysis of mesh '" + m.spec->name +
                                                   "' needs [mesh.parts] (thickness and material)");
  MeshSettings spec = *m.spec;
  if (shells_only) {
    spec.model = FeModelSettings{};
    std::erase_if(points, [](const NamedPoint& p) { return !p.on_mesh; });
  }
  const ModelDescription d = MakeModelDescription(spec, mesh, sc_.materials, points, laws_);
  return std::make_unique<BuiltModel>(BuildModel(mesh, d));
}

}  // namespace nvh
