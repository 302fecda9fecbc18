// `nvhreport-bench fe`: speed and memory of the structural engine on the shipped bogie. Assembly,
// eigen solve to --max-frequency, and a --step sweep of 30-1000 Hz with 16 frequency-dependent
// springs and 20 response DOFs, at two mesh densities (the shipped mesh and the coarse one in
// tests/data/solve when present); the DOF exponent of the eigen solve and the sweep/eigen ratio;
// then the independent solver on the same mesh and modes: our free-free shell solve of the coarse
// mesh against CalculiX S6 on its midpoint-inserted second-order version (when ccx is on PATH),
// time ratio printed. Meshes are read from the source tree (NVH_SOURCE_DIR, set for this target
// only).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "bench/benchmarks.h"
#include "mesh/load.h"
#include "mesh/points.h"
#include "model/model_builder.h"
#include "solve/frequency_response.h"
#include "solve/modes.h"
#include "solve/reduced_model.h"

namespace nvh::bench {
namespace {

namespace fs = std::filesystem;

struct FeTimes {
  int dofs = 0;
  int modes = 0;
  double assembly_s = 0, eigen_s = 0, reduction_s = 0, sweep_s = 0, rss_mb = 0;
  ModalStatistics stats;  // the eigen solve's split (factorisations, Lanczos)
};

// A spring whose stiffness rises with frequency, with k11 != k12 (an element with mass).
class BenchLaw final : public StiffnessLaw {
 public:
  explicit BenchLaw(double k) : k_(k) {}
  TwoPortStiffness At(double f) const override {
    const std::complex<double> k =
        k_ * (1.0 + std::pow(f / 400.0, 2)) * std::complex<double>(1, 0.12);
    const std::complex<double> inertia = std::pow(2 * M_PI * f, 2) * 2.0;  // 2 kg internal mass
    return {k - 0.5 * inertia, k - 0.5 * inertia, k};
  }

 private:
  double k_;
};

// The shipped bogie's part thicknesses (scenarios/metro_bogie.toml), steel.
PartProperties BogieParts() {
  PartProperties p;
  const std::pair<const char*, double> parts[] = {{"side_frame_flange", 0.018},
                                                  {"side_frame_web", 0.012},
                                                  {"transom_flange", 0.016},
                                                  {"transom_web", 0.010},
                                                  {"seat", 0.025},
                                                  {"air_spring_seat", 0.020},
                                                  {"damper_bracket", 0.016},
                                                  {"traction_bracket", 0.020}};
  for (const auto& [name, thickness] : parts) p[name] = {{2.1e11, 0.3, 7850, 0.08}, thickness};
  return p;
}

FeTimes BenchFe(const fs::path& mesh_file, double max_frequency_hz, double step_hz) {
  FeTimes t;
  const LoadedMesh m = LoadMesh(mesh_file, {});
  ModelDescription d;
  d.parts = BogieParts();
  // 16 frequency-dependent springs: x, y, z at four axlebox points plus y at four bracket points,
  // all to ground; 20 response DOFs over the frame.
  const Box3 box = m.mesh.Bounds();
  const Vec3 c = box.Center(), s = box.Size();
  std::vector<Vec3> spring_points, response_points;
  for (int i = 0; i < 8; ++i)
    spring_points.push_back({c.x + (i % 2 ? 0.4 : -0.4) * s.x,
                             c.y + ((i / 2) % 2 ? 0.4 : -0.4) * s.y,
                             box.lo.z + (i < 4 ? 0.0 : 0.5) * s.z});
  for (int i = 0; i < 20; ++i)
    response_points.push_back(
        {box.lo.x + (i + 0.5) / 20.0 * s.x, c.y + (i % 2 ? 0.45 : -0.45) * s.y, c.z});
  int n = 0;
  for (const Vec3& p : spring_points)
    d.points.push_back({"s" + std::to_string(n++), p, false, 1.0});
  n = 0;
  for (const Vec3& p : response_points)
    d.points.push_back({"r" + std::to_string(n++), p, false, 1.0});
  for (int i = 0; i < 8; ++i) {
    SpringSpec sp;
    sp.name = "fd" + std::to_string(i);
    sp.point1 = "s" + std::to_string(i);
    for (int dir = (i < 4 ? 0 : 1); dir < (i < 4 ? 3 : 2); ++dir)
      sp.laws[dir] = std::make_shared<BenchLaw>(1e6);
    d.springs.push_back(sp);
  }
  auto t0 = Clock::now();
  const BuiltModel model = BuildModel(m.mesh, d);
  t.assembly_s = SecondsSince(t0);
  t.dofs = model.system.dof_count;
  ModalOptions mo;
  mo.max_frequency_hz = max_frequency_hz;
  mo.reference_frequency_hz = 30;
  t0 = Clock::now();
  const ModalResult modes = ComputeModes(model.system, mo);
  t.eigen_s = SecondsSince(t0);
  t.modes = static_cast<int>(modes.frequencies_hz.size());
  t.stats = modes.stats;
  FrfRequest req;
  for (int i = 0; i < 20; ++i)
    req.output_dofs.push_back(6 * model.point_node.at("r" + std::to_string(i)) + 2);
  req.input_dofs = {req.output_dofs.front()};
  ReductionOptions ro;
  ro.load_dofs = req.input_dofs;
  t0 = Clock::now();
  const ReducedModel reduced(model.system, modes, ro);
  t.reduction_s = SecondsSince(t0);
  t0 = Clock::now();
  Sweep(reduced, FrequencyGrid(30, 1000, step_hz), req);
  t.sweep_s = SecondsSince(t0);
  t.rss_mb = PeakRssMb();
  return t;
}

// --- Independent solver: CalculiX (ccx) on the same mesh and modes, launched from here only. ---

// Full path of an executable on PATH, empty when there is none.
fs::path FindOnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path f = fs::path(dir.empty() ? "." : dir) / name;
    if (::access(f.c_str(), X_OK) == 0 && fs::is_regular_file(f)) return f;
  }
  return {};
}

// Free-free *FREQUENCY deck of the mesh as S6 shells: every edge gets its midpoint node (the
// plates are flat, so this is the second-order mesh of the same geometry), the parts' thickness
// and material, no offset (mid-surface, like our shells), no supports. See tools/ccx/.
size_t WriteCcxDeck(const Mesh& mesh, const PartProperties& parts, int modes, const fs::path& inp) {
  std::vector<Vec3> nodes = mesh.nodes;
  std::map<std::pair<int, int>, int> mid;
  auto midpoint = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    auto [it, added] = mid.try_emplace({key.first, key.second}, static_cast<int>(nodes.size()));
    if (added) nodes.push_back(0.5 * (mesh.nodes[a] + mesh.nodes[b]));
    return it->second + 1;
  };
  std::vector<std::vector<std::array<int, 6>>> elements(mesh.part_names.size());
  for (size_t e = 0; e < mesh.triangles.size(); ++e) {
    const auto [a, b, c] = mesh.triangles[e];
    elements[mesh.triangle_part[e]].push_back(
        {a + 1, b + 1, c + 1, midpoint(a, b), midpoint(b, c), midpoint(c, a)});
  }
  std::ofstream out(inp);
  out << "*NODE, NSET=NALL\n";
  char line[160];
  for (size_t i = 0; i < nodes.size(); ++i) {
    std::snprintf(line, sizeof line, "%zu, %.9g, %.9g, %.9g\n", i + 1, nodes[i].x, nodes[i].y,
                  nodes[i].z);
    out << line;
  }
  int id = 0;
  for (size_t p = 0; p < elements.size(); ++p) {
    out << "*ELEMENT, TYPE=S6, ELSET=P" << p << "\n";
    for (const auto& n : elements[p])
      out << ++id << ", " << n[0] << ", " << n[1] << ", " << n[2] << ", " << n[3] << ", " << n[4]
          << ", " << n[5] << "\n";
  }
  for (size_t p = 0; p < elements.size(); ++p) {
    const ShellProperty& sp = parts.at(mesh.part_names[p]);
    std::snprintf(line, sizeof line, "*MATERIAL, NAME=M%zu\n*ELASTIC\n%.9g, %.9g\n*DENSITY\n%.9g\n",
                  p, sp.material.youngs_modulus, sp.material.poisson_ratio, sp.material.density);
    out << line << "*SHELL SECTION, ELSET=P" << p << ", MATERIAL=M" << p << "\n"
        << sp.thickness << "\n";
  }
  out << "*STEP\n*FREQUENCY\n" << modes << "\n*END STEP\n";
  if (!out) throw std::runtime_error("cannot write " + inp.string());
  return nodes.size();
}

// Eigenfrequencies (Hz, ascending; round-off negative eigenvalues give negative values) of the
// first eigenvalue table in a ccx .dat file.
std::vector<double> ReadCcxFrequencies(const fs::path& dat) {
  std::ifstream in(dat);
  std::vector<double> f;
  bool table = false;
  for (std::string line; std::getline(in, line);) {
    if (line.find("E I G E N V A L U E   O U T P U T") != std::string::npos) {
      if (table) break;
      table = true;
    } else if (table && line.find("P A R T I C I P") != std::string::npos) {
      break;
    } else if (table) {
      std::istringstream row(line);
      int mode = 0;
      double lambda = 0, omega = 0, freq = 0, imag = 0;
      if (row >> mode >> lambda >> omega >> freq >> imag)
        f.push_back(std::copysign(std::sqrt(std::abs(lambda)), lambda) / (2 * M_PI));
    }
  }
  return f;
}

// Our free-free shell solve of the coarse bogie to kTopHz and ccx S6 for the same number of
// modes on the same mesh, each timed in this run.
void RunCcxComparison(const fs::path& mesh_file) {
  constexpr double kTopHz = 650;  // above the 30th elastic mode of the coarse frame (~570 Hz)
  const LoadedMesh m = LoadMesh(mesh_file, {});
  ModelDescription d;
  d.parts = BogieParts();
  const BuiltModel model = BuildModel(m.mesh, d);
  ModalOptions mo;
  mo.max_frequency_hz = kTopHz;
  auto t0 = Clock::now();
  const ModalResult ours = ComputeModes(model.system, mo);
  const double ours_s = SecondsSince(t0);
  const int modes = static_cast<int>(ours.frequencies_hz.size());
  const fs::path ccx = FindOnPath("ccx");
  if (ccx.empty()) {
    std::printf(
        "independent solver (CalculiX ccx): not installed (no ccx on PATH); ours: free-free shells "
        "of %s, "
        "%d modes to %.0f Hz in %.3f s\n",
        mesh_file.filename().c_str(), modes, kTopHz, ours_s);
    return;
  }
  const fs::path dir =
      fs::temp_directory_path() / ("nvhreport_bench_ccx_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const size_t ccx_nodes = WriteCcxDeck(m.mesh, d.parts, modes, dir / "bench.inp");
  const std::string cmd = "cd '" + dir.string() + "' && OMP_NUM_THREADS=1 '" + ccx.string() +
                          "' -i bench > ccx.log 2>&1";
  t0 = Clock::now();
  const int rc = std::system(cmd.c_str());
  const double ccx_s = SecondsSince(t0);
  const std::vector<double> theirs = ReadCcxFrequencies(dir / "bench.dat");
  std::error_code ignored;
  if (rc != 0 || static_cast<int>(theirs.size()) < modes) {
    std::printf(
        "independent solver (CalculiX ccx): failed (exit %d, %zu of %d modes); deck and log in "
        "%s\n",
        rc, theirs.size(), modes, dir.c_str());
    return;
  }
  double worst = 0;
  int worst_mode = 0;
  for (int j = ours.rigid_body_count; j < modes; ++j) {
    const double diff = 100 * (ours.frequencies_hz[j] - theirs[j]) / theirs[j];
    if (std::abs(diff) > std::abs(worst)) worst = diff, worst_mode = j - ours.rigid_body_count + 1;
  }
  fs::remove_all(dir, ignored);
  std::printf(
      "solver,mesh,nodes,modes,eigen_s\nours_shells,%s,%zu,%d,%.3f\nccx_s6_midpoint,%s,%zu,%d,%."
      "3f\n",
      mesh_file.filename().c_str(), m.mesh.nodes.size(), modes, ours_s,
      mesh_file.filename().c_str(), ccx_nodes, modes, ccx_s);
  std::printf(
      "independent solver (CalculiX %s, S6, 1 thread) ratio: our eigen time / ccx time = %.3f; "
      "elastic "
      "modes 1-%d differ by at most %+.2f %% (mode %d; neither is converged on this coarse mesh, "
      "see docs/validation.md)\n",
      ccx.c_str(), ours_s / ccx_s, modes - ours.rigid_body_count, worst, worst_mode);
}

}  // namespace

int RunFeBench(const BenchOptions& options) {
  std::vector<fs::path> meshes = {fs::path(NVH_SOURCE_DIR) / "meshes" / "bogie_frame.obj"};
  const fs::path coarse =
      fs::path(NVH_SOURCE_DIR) / "tests" / "data" / "solve" / "bogie_frame_coarse.obj";
  if (fs::exists(coarse)) meshes.insert(meshes.begin(), coarse);
  std::vector<FeTimes> runs;
  std::printf(
      "mesh,dof,modes,assembly_s,eigen_s,reduction_s,sweep_s,sweep_over_eigen,peak_rss_mb\n");
  for (const auto& f : meshes) {
    const FeTimes t = BenchFe(f, options.max_frequency_hz, options.step_hz);
    std::printf("%s,%d,%d,%.3f,%.3f,%.3f,%.3f,%.3f,%.0f\n", f.filename().c_str(), t.dofs, t.modes,
                t.assembly_s, t.eigen_s, t.reduction_s, t.sweep_s, t.sweep_s / t.eigen_s, t.rss_mb);
    std::fflush(stdout);
    std::printf(
        "%s eigen split: %d slices, %d factorisations (%.3f s), %d operator "
        "applications in Lanczos (%.3f s)\n",
        f.filename().c_str(), t.stats.slices, t.stats.factorisations, t.stats.factor_seconds,
        t.stats.operator_applications, t.stats.lanczos_seconds);
    runs.push_back(t);
  }
  if (runs.size() == 2 && runs[1].dofs > runs[0].dofs) {
    // Mode counts differ little between densities at a fixed frequency limit, so the exponent
    // measures the cost per DOF.
    const double e =
        std::log(runs[1].eigen_s / runs[0].eigen_s) / std::log(double(runs[1].dofs) / runs[0].dofs);
    std::printf("eigen solve time grows as DOF^%.2f between the two densities (target <= 1.5)\n",
                e);
  }
  if (fs::exists(coarse)) RunCcxComparison(coarse);
  return kExitOk;
}

}  // namespace nvh::bench
