// Issue 3: free-free eigenfrequencies of the bogie frame and rear subframe (shell model only,
// the scenarios' part thicknesses, steel) against CalculiX 2.20 on second-order meshes of the
// same geometry. The reference values are committed CSV files made by
// tools/ccx/run_reference.sh (S6) and run_reference_s8r.sh (S8R), tests/data/solve/ccx/README.md;
// ccx is not needed here.
//
// Two kinds of check. (1) The 1 %: the bogie with the shear-flexible Mindlin triangle
// on a mesh fine enough that our own discretisation error is well inside 1 % (size factor 0.7:
// at most 0.67 % from there to 0.5), against the interval between ccx S8R's finest level and its
// Richardson value (ccx converges from above; where its changes do not shrink, its finest level
// alone). (2) Regression guards on the shipped meshes with the default DKT (Kirchhoff) plates,
// against the S6 interval widened by kMargin = 2 %: the shipped-mesh discretisation error
// (shipped vs 4x the elements: at most 0.42 % bogie, 1.50 % subframe mode 2) plus the
// Kirchhoff plates' missing transverse shear, which puts the DKT 0.5-1.6 % above ccx on most of
// the bogie's thick-plate modes and 4 % on its mode 2 (docs/validation.md, "Shell junctions and
// transverse shear"). Measured: bogie 1.57 % (mode 11), subframe 1.00 % (mode 10).
//
// A study hook, skipped unless NVH_CCX_STUDY_OBJ is set, writes our frequencies for any mesh
// of the two generators (tools/ccx/run_ours.sh uses it for the convergence tables), with the
// shell variant from NVH_CCX_STUDY_BENDING (dkt, mindlin) and NVH_CCX_STUDY_JUNCTION (shared,
// released).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mesh/load.h"
#include "model/model_builder.h"
#include "solve/modes.h"

namespace nvh {
namespace solve_ccx_reference_test {

constexpr int kRigid = 6;
constexpr int kElastic = 30;

struct PartThickness {
  const char* part;
  double thickness;  // m
};

// Must match scenarios/metro_bogie.toml and scenarios/minivan_subframe.toml (which
// tools/ccx/ccx_modes.py reads for the CalculiX decks).
const std::vector<PartThickness> kBogieParts = {{"side_frame_flange", 0.018},
                                                {"side_frame_web", 0.012},
                                                {"transom_flange", 0.016},
                                                {"transom_web", 0.010},
                                                {"seat", 0.025},
                                                {"air_spring_seat", 0.020},
                                                {"damper_bracket", 0.016},
                                                {"traction_bracket", 0.020}};
const std::vector<PartThickness> kSubframeParts = {
    {"rail", 0.0025}, {"cross_member", 0.0020}, {"mount", 0.0035}, {"bracket", 0.0030}};

struct OurModes {
  size_t nodes = 0;
  std::vector<double> elastic_hz;  // every elastic mode up to the limit
};

// The free-free shell model of a mesh, all modes up to max_frequency_hz.
OurModes OurElasticModes(const std::string& obj, const std::vector<PartThickness>& parts,
                         double max_frequency_hz, ShellJunction junction = ShellJunction::kShared,
                         BendingKind bending = BendingKind::kDkt) {
  const LoadedMesh mesh = LoadMesh(obj, {});
  ModelDescription d;
  d.shell_junction = junction;
  d.shell_bending = bending;
  const Material steel{2.1e11, 0.3, 7850, 0.0};
  for (const PartThickness& p : parts) d.parts[p.part] = ShellProperty{steel, p.thickness};
  const BuiltModel model = BuildModel(mesh.mesh, d);
  ModalOptions o;
  o.max_frequency_hz = max_frequency_hz;
  const ModalResult r = ComputeModes(model.system, o);
  EXPECT_EQ(r.rigid_body_count, kRigid) << obj;
  return {mesh.mesh.nodes.size(),
          {r.frequencies_hz.begin() + r.rigid_body_count, r.frequencies_hz.end()}};
}

struct Reference {
  std::vector<double> finest_hz, extrapolated_hz;
};

// mode,finest_hz,extrapolated_hz rows (comment lines start with '#').
Reference ReadReference(const std::string& csv) {
  std::ifstream in(csv);
  Reference r;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'm') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream row(line);
    int mode = 0;
    double finest = 0, extrapolated = 0;
    if (row >> mode >> finest >> extrapolated) {
      r.finest_hz.push_back(finest);
      r.extrapolated_hz.push_back(extrapolated);
    }
  }
  return r;
}

constexpr double kMargin = 0.02;

struct KnownOutlier {
  int elastic_mode;
  double margin;
  const char* why;
};

// Our first 30 elastic modes of `obj` against the CalculiX interval [extrapolated, finest]
// widened by kMargin (or an outlier's own margin), paired by order: both lists are sorted, so a
// near-degenerate pair that swaps order compares each with the nearer value.
void ExpectWithinReference(const std::string& obj, const std::vector<PartThickness>& parts,
                           const std::string& reference_csv,
                           const std::vector<KnownOutlier>& outliers,
                           BendingKind bending = BendingKind::kDkt, double default_margin = kMargin,
                           ShellJunction junction = ShellJunction::kShared) {
  const Reference ref = ReadReference(reference_csv);
  ASSERT_GE(ref.finest_hz.size(), static_cast<size_t>(kElastic)) << reference_csv;
  const OurModes ours =
      OurElasticModes(obj, parts, 1.1 * ref.finest_hz[kElastic - 1], junction, bending);
  ASSERT_GE(ours.elastic_hz.size(), static_cast<size_t>(kElastic)) << obj;
  for (int k = 0; k < kElastic; ++k) {
    const double lo = std::min(ref.extrapolated_hz[k], ref.finest_hz[k]);
    const double hi = std::max(ref.extrapolated_hz[k], ref.finest_hz[k]);
    const double f = ours.elastic_hz[k];
    const double outside = f > hi ? (f - hi) / hi : (f < lo ? (f - lo) / lo : 0.0);
    double margin = default_margin;
    for (const KnownOutlier& o : outliers)
      if (o.elastic_mode == k + 1) margin = o.margin;
    std::printf(
        "  elastic mode %2d: ours %8.2f Hz, ccx %8.2f (finest) .. %8.2f (extrapolated), outside "
        "%+6.2f %%\n",
        k + 1, f, ref.finest_hz[k], ref.extrapolated_hz[k], 100 * outside);
    EXPECT_LE(std::abs(outside), margin) << "elastic mode " << k + 1 << " of " << obj;
  }
}

TEST(CcxReference, StudyMeshFromEnvironment) {
  const char* obj = std::getenv("NVH_CCX_STUDY_OBJ");
  if (obj == nullptr)
    GTEST_SKIP() << "set NVH_CCX_STUDY_OBJ, NVH_CCX_STUDY_CSV (tools/ccx/run_ours.sh)";
  const std::string name = obj;
  const bool bogie = name.find("bogie") != std::string::npos;
  const char* top = std::getenv("NVH_CCX_STUDY_MAX_HZ");
  const char* junction = std::getenv("NVH_CCX_STUDY_JUNCTION");  // "released": see model_builder.h
  const bool released = junction != nullptr && std::string(junction) == "released";
  const char* bending = std::getenv("NVH_CCX_STUDY_BENDING");  // "mindlin" or the default DKT
  const bool mindlin = bending != nullptr && std::string(bending) == "mindlin";
  const OurModes m = OurElasticModes(obj, bogie ? kBogieParts : kSubframeParts,
                                     top ? std::atof(top) : (bogie ? 650 : 1100),
                                     released ? ShellJunction::kReleased : ShellJunction::kShared,
                                     mindlin ? BendingKind::kMindlin : BendingKind::kDkt);
  const std::vector<double>& f = m.elastic_hz;
  const char* csv = std::getenv("NVH_CCX_STUDY_CSV");
  ASSERT_NE(csv, nullptr);
  std::ofstream out(csv);
  out << "# ours (OPT membrane + " << (mindlin ? "Mindlin" : "DKT") << " shell triangles"
      << (released ? ", drilling released at junctions" : "") << "), elastic modes only, " << obj
      << ": " << m.nodes << " corner nodes\nmode,frequency_hz\n";
  char buf[64];
  for (size_t i = 0; i < f.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%zu,%.6f\n", i + 1, f[i]);
    out << buf;
  }
}

TEST(CcxReference, BogieFrameShippedMesh) {
  // Elastic mode 2: ours 59.70 Hz (59.50 at 4x the elements), ccx S6 57.48 Hz at its finest
  // level. Explained (docs/validation.md, "Shell junctions and transverse shear"): mode 2 bends
  // the plates near the transom joints at wavelengths short enough for transverse shear to
  // matter, which the DKT (Kirchhoff) leaves out; the Mindlin test below meets ccx within 1 %.
  // The margin is the measured gap plus 0.6 %.
  ExpectWithinReference(std::string(NVH_SOURCE_DIR) + "/meshes/bogie_frame.obj", kBogieParts,
                        std::string(NVH_TEST_DATA_DIR) + "/solve/ccx/bogie_frame_s6_reference.csv",
                        {{2, 0.045, "H-frame mode 2: Kirchhoff plates, no transverse shear"}});
}

// Issue 3's 1 %: the bogie's first 30 elastic modes with the shear-flexible Mindlin triangle on
// the size-factor-0.7 mesh (2x the shipped elements; committed, made by tools/ccx/run_ours.sh)
// against CalculiX S8R, within 1 % of the interval between ccx's finest level (0.7) and its
// Richardson value (four levels, size factor 1.4 to 0.5). Both sides converged to well inside
// 1 %: ours changes by at most 0.67 % (mode 2, 0.29 % on the others) from this mesh to size
// factor 0.5, ccx by at most 0.41 % in its last refinement (docs/validation.md, tables there).
// Measured: worst 0.43 % (mode 26) and +0.41 % (mode 1).
TEST(CcxReference, BogieFrameMindlinWithinOnePercent) {
  ExpectWithinReference(std::string(NVH_TEST_DATA_DIR) + "/solve/ccx/bogie_frame_sf0.7.obj",
                        kBogieParts,
                        std::string(NVH_TEST_DATA_DIR) + "/solve/ccx/bogie_frame_s8r_reference.csv",
                        {}, BendingKind::kMindlin, 0.01);
}

// The subframe's thin (2-3.5 mm) plates: with the DKT and shared junction rotations its four
// local modes near 800 Hz (17-20) stay 1.3 % above ccx; with the junction drilling released as
// ccx's knots join plates, all 30 elastic modes on the size-factor-0.7 mesh (committed) lie within
// 1 % of the interval between ccx S8R's finest level (0.5, 841k equations) and its Richardson
// value. Our last refinement (0.7 -> 0.5) changes these modes by at most 0.6 %, ccx's by at most
// 1.0 % (mode 2, whose interval is therefore wide); docs/validation.md. Measured: worst -0.52 %
// (mode 10) and +0.14 % (mode 1).
TEST(CcxReference, RearSubframeReleasedJunctionsWithinOnePercent) {
  ExpectWithinReference(
      std::string(NVH_TEST_DATA_DIR) + "/solve/ccx/rear_subframe_sf0.7.obj", kSubframeParts,
      std::string(NVH_TEST_DATA_DIR) + "/solve/ccx/rear_subframe_s8r_reference.csv", {},
      BendingKind::kDkt, 0.01, ShellJunction::kReleased);
}

TEST(CcxReference, RearSubframeShippedMesh) {
  ExpectWithinReference(
      std::string(NVH_SOURCE_DIR) + "/meshes/rear_subframe.obj", kSubframeParts,
      std::string(NVH_TEST_DATA_DIR) + "/solve/ccx/rear_subframe_s6_reference.csv", {});
}

}  // namespace solve_ccx_reference_test
}  // namespace nvh
