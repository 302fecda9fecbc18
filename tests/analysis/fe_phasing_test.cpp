// The FE phase sweep (analysis `phasing` with `mesh`) on the shipped subframe meshed coarsely:
// mirror symmetry of the responses, reduced (Craig-Bampton) vs direct, the frequency pick rule.
// The scenario file is read by the scenario layer (the fixture); its parse errors and the
// report section are tested in tests/app/fe_phasing_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>

#include "analysis/fe_phasing.h"
#include "app/scenario/scenario.h"
#include "core/error.h"
#include "mesh/load.h"
#include "mesh/points.h"
#include "model/model_builder.h"
#include "solve/enforced_motion.h"
#include "solve/modes.h"

namespace nvh {
namespace analysis_fe_phasing_test {

namespace fs = std::filesystem;
const fs::path kScenario = fs::path(NVH_TEST_DATA_DIR) / "app" / "fe_phasing_coarse.toml";

struct Loaded {
  Scenario sc;
  LoadedMesh mesh;
  std::vector<NamedPoint> points;
  BuiltModel model;
  FePhasingSettings analysis;
};

// What the scenario runner does for one mesh: load, snap the points, build the FE model.
const Loaded& Coarse() {
  static const Loaded* l = [] {
    auto* x = new Loaded;
    x->sc = LoadScenario(kScenario);
    const MeshSettings& spec = x->sc.meshes.at(0);
    x->mesh = LoadMesh(spec.file, spec.load);
    for (const ScenarioPoint& p : LoadPointsFile(*spec.points_file, spec))
      x->points.push_back(p.point);
    SnapPoints(x->mesh.mesh, x->points, spec.max_snap_distance, spec.where);
    x->model = BuildModel(x->mesh.mesh,
                          MakeModelDescription(spec, x->mesh.mesh, x->sc.materials, x->points, {}));
    x->analysis = std::any_cast<const FePhasingSettings&>(x->sc.analyses.at(0).settings);
    return x;
  }();
  return *l;
}

int Dof(const Loaded& l, const std::string& point, int dir) {
  return 6 * l.model.point_node.at(point) + dir;
}

// Left and right halves are mirror images (y -> -y): under in-phase drive the response at a
// left point equals its mirror point's with uy negated; out-of-phase, ux and uz change sign.
TEST(FePhasing, SymmetricSubframeGivesMirroredResponses) {
  const Loaded& l = Coarse();
  const std::vector<std::pair<std::string, std::string>> mirror{
      {"location_1", "location_2"}, {"location_3", "location_4"}, {"location_5", "location_6"}};
  std::vector<int> p{Dof(l, "spindle_left_front", 2), Dof(l, "spindle_left_rear", 2),
                     Dof(l, "spindle_right_front", 2), Dof(l, "spindle_right_rear", 2)};
  Eigen::MatrixXcd u(4, 2);
  u << 1, 1, 1, 1, 1, -1, 1, -1;  // in-phase, out-of-phase
  std::vector<int> out;
  for (const auto& [a, b] : mirror)
    for (int c = 0; c < 3; ++c) {
      out.push_back(Dof(l, a, c));
      out.push_back(Dof(l, b, c));
    }
  EnforcedMotionOptions o;
  o.modes.max_frequency_hz = 900;
  o.modes.reference_frequency_hz = 30;
  const ReducedEnforcedMotion solver(l.model.system, p, o);
  for (double f = 30; f <= 600; f += 7) {
    const EnforcedMotionResult r = solver.Solve(f, u, out);
    const double scale = r.response.cwiseAbs().maxCoeff();
    for (Eigen::Index k = 0; k < r.response.rows(); k += 2) {
      const int c = static_cast<int>((k / 2) % 3);
      const double in_sign = c == 1 ? -1 : 1, out_sign = c == 1 ? 1 : -1;
      EXPECT_LT(std::abs(r.response(k, 0) - in_sign * r.response(k + 1, 0)), 1e-7 * scale)
          << f << " Hz row " << k;
      EXPECT_LT(std::abs(r.response(k, 1) - out_sign * r.response(k + 1, 1)), 1e-7 * scale)
          << f << " Hz row " << k;
    }
  }
}

const std::vector<std::vector<double>>& PointLevels(const FePhasingResult& r,
                                                    const std::string& point) {
  for (const PointPhasing& p : r.sweep.points)
    if (p.dof == point) return p.level_db;
  ADD_FAILURE() << "no response point " << point;
  static const std::vector<std::vector<double>> none;
  return none;
}

TEST(FePhasing, ReducedMatchesDirectAndLevelsAreMirrored) {
  const Loaded& l = Coarse();
  FePhasingSettings a = l.analysis;
  NullProgress progress;
  const FePhasingResult red = RunFePhasing(a, l.model, l.mesh.mesh, l.points, progress);
  a.direct = true;
  const FePhasingResult dir = RunFePhasing(a, l.model, l.mesh.mesh, l.points, progress);
  // Default response points: the six locations (role "response" in the points file).
  ASSERT_EQ(red.sweep.points.size(), 6u);
  EXPECT_EQ(red.sweep.frequency_hz.size(), 58u);
  // Constrained natural frequencies are reported by the reduced method.
  ASSERT_TRUE(red.reduced);
  EXPECT_GT(red.natural_frequencies_hz.size(), 3u);
  double worst = 0;
  for (const char* pt :
       {"location_1", "location_2", "location_3", "location_4", "location_5", "location_6"}) {
    const std::vector<std::vector<double>>& lr = PointLevels(red, pt);
    const std::vector<std::vector<double>>& ld = PointLevels(dir, pt);
    for (size_t c = 0; c < lr.size(); ++c) {
      const size_t n = lr[c].size();
      auto direct_db = [&](size_t i) { return ld[c][i]; };
      for (size_t i = 0; i < n; ++i) {
        // Away from anti-resonances, as the FRF validation: skip +-1 line around a local minimum.
        bool near_min = false;
        for (size_t k = std::max<size_t>(i, 2) - 1; k <= std::min(i + 1, n - 2); ++k)
          near_min =
              near_min || (direct_db(k) < direct_db(k - 1) && direct_db(k) < direct_db(k + 1));
        const double e = std::fabs(lr[c][i] - direct_db(i));
        if (near_min) continue;
        worst = std::max(worst, e);
        // The FRF acceptance limit of the reduced model (0.5 dB).
        EXPECT_LT(e, 0.5) << pt << " case " << c << " line " << i;
      }
    }
  }
  RecordProperty("worst_reduced_vs_direct_db", std::to_string(worst));
  // The discrete phase cases lie inside the closed-form envelope over every phase, and the
  // reduced and direct envelopes agree as their cases do (0.5 dB, away from anti-resonances the
  // minimum is not compared).
  for (size_t p = 0; p < red.sweep.points.size(); ++p) {
    const PointPhasing& pt = red.sweep.points[p];
    for (size_t i = 0; i < red.sweep.frequency_hz.size(); ++i) {
      EXPECT_LE(pt.all_cases.max_db[i], pt.every_phase.max_db[i] + 1e-9);
      EXPECT_GE(pt.all_cases.min_db[i], pt.every_phase.min_db[i] - 1e-9);
      EXPECT_NEAR(pt.every_phase.max_db[i], dir.sweep.points[p].every_phase.max_db[i], 0.5);
    }
  }
  // Levels (|uz|) of mirror points are equal for every phase case: |u_L + e^{i phi} u_R| at a
  // left point equals |u_R + e^{i phi} u_L| at its mirror, which has the same modulus only for
  // phi = 0 and 180 degrees; check those (cases 0 and 4).
  for (const auto& [a1, b1] :
       {std::pair{"location_1", "location_2"}, std::pair{"location_3", "location_4"}})
    for (size_t c : {size_t{0}, size_t{4}})
      for (size_t i = 0; i < 58; ++i)
        EXPECT_NEAR(PointLevels(red, a1)[c][i], PointLevels(red, b1)[c][i], 1e-5);
  // The picks lie inside the band without the 5 % edges (28.5 Hz each).
  for (const size_t i : {red.pick.largest, red.pick.smallest}) {
    EXPECT_GE(red.sweep.frequency_hz[i], 30 + 28.5) << i;
    EXPECT_LE(red.sweep.frequency_hz[i], 600 - 28.5) << i;
  }
  EXPECT_GT(red.pick.mean_delta_db[red.pick.largest], red.pick.mean_delta_db[red.pick.smallest]);
  // Responses and ODS (0 and 180 degrees) at both picks; the orbit and ODS figures drawn from
  // them are counted in tests/app/fe_phasing_test.cpp.
  for (const FePickedResponse& p : red.picked) {
    EXPECT_EQ(p.response.rows(), 18);
    for (const auto& shape : p.ods) EXPECT_EQ(shape.size(), 3 * l.mesh.mesh.nodes.size());
  }
}

// The coarse sweep (10 Hz lines) on the uniform grid of the test scenario and on the adaptive one.
const FePhasingResult& CoarseSweep(FrequencyGridKind grid) {
  static std::map<FrequencyGridKind, FePhasingResult> runs;
  auto it = runs.find(grid);
  if (it == runs.end()) {
    const Loaded& l = Coarse();
    FePhasingSettings a = l.analysis;
    a.sweep.grid = grid;
    NullProgress progress;
    it = runs.emplace(grid, RunFePhasing(a, l.model, l.mesh.mesh, l.points, progress)).first;
  }
  return it->second;
}

// On 10 Hz lines the lightly damped modes (steel, eta 0.001, and the mounts' 0.1 mixed by strain
// energy) are under-resolved peaks and a pick jumps by more than 3 dB to its neighbours; the
// adaptive grid resolves both, and puts at least 4 lines in every half-power band of the sweep.
TEST(FePhasing, AdaptiveGridResolvesThePeaksAndPicksThatUniformLinesMiss) {
  const FePhasingResult& u = CoarseSweep(FrequencyGridKind::kUniform);
  EXPECT_EQ(u.sweep.frequency_hz.size(), 58u);
  EXPECT_FALSE(u.sweep.resolution.peaks.empty());
  EXPECT_GT(std::max(u.pick.largest_step_db, u.pick.smallest_step_db), kPickStepLimitDb);
  const FePhasingResult& a = CoarseSweep(FrequencyGridKind::kAdaptive);
  EXPECT_EQ(a.sweep.resolution.base_lines, 58u);
  EXPECT_GT(a.sweep.frequency_hz.size(), 58u);
  EXPECT_TRUE(a.sweep.resolution.peaks.empty());
  EXPECT_LE(a.pick.largest_step_db, kPickStepLimitDb);
  EXPECT_LE(a.pick.smallest_step_db, kPickStepLimitDb);
  ASSERT_FALSE(a.sweep.resolution.modes.empty());
  for (const ModeLines& m : a.sweep.resolution.modes)
    EXPECT_GE(m.lines_in_half_power_band, 4) << m.frequency_hz << " Hz";
  // The modal strain energy loss factor is a strain-energy-weighted mean of the element loss
  // factors: between steel's 0.001 and the mounts' 0.1 for every mode.
  ASSERT_EQ(a.modal_loss_factors.size(), a.natural_frequencies_hz.size());
  for (double eta : a.modal_loss_factors) {
    EXPECT_GE(eta, 0.001 * (1 - 1e-6));
    EXPECT_LE(eta, 0.1 * (1 + 1e-6));
  }
}

// The loss factors the grid is built from take each mode's shape from the reduced solver's
// responses (Rayleigh-Ritz on their differences). Second method: the eigenvectors of the held
// system (ComputeModes), same Rayleigh quotient phi^T K_eta phi / phi^T K phi (the coarse model has
// no frequency-dependent springs). The Ritz pairs are exact up to rounding (the differences span
// the modes and correction vectors exactly): 1e-6 relative.
TEST(FePhasing, ModalLossFactorsFromResponsesMatchTheEigenvectors) {
  const FePhasingResult& a = CoarseSweep(FrequencyGridKind::kAdaptive);
  const Loaded& l = Coarse();
  std::vector<int> p;
  for (const char* e :
       {"spindle_left_front", "spindle_left_rear", "spindle_right_front", "spindle_right_rear"})
    p.push_back(Dof(l, e, 2));
  ModalOptions o;
  o.max_frequency_hz = 900;
  o.reference_frequency_hz = 30;
  const StructuralSystem& sys = l.model.system;
  const ModalResult m = ComputeModes(HoldDofs(sys, p), o);
  ASSERT_EQ(m.rigid_body_count, 0);
  ASSERT_EQ(static_cast<size_t>(m.shapes.cols()), a.modal_loss_factors.size());
  for (Eigen::Index j = 0; j < m.shapes.cols(); ++j) {
    const Eigen::VectorXd phi = m.shapes.col(j);
    const double eta = phi.dot(sys.damping_stiffness * phi) / phi.dot(sys.stiffness * phi);
    const size_t k = static_cast<size_t>(j);
    EXPECT_NEAR(a.natural_frequencies_hz[k], m.frequencies_hz[k], 1e-6 * m.frequencies_hz[k]);
    EXPECT_NEAR(a.modal_loss_factors[k] / eta, 1.0, 1e-6) << m.frequencies_hz[k] << " Hz";
  }
}

// The adaptive grid's largest level at a lightly damped mode against a dense sweep of its own
// (B/400 over f_n +- 2B, the same window): within 0.5 dB (the grid's spacing B/4 puts a line
// within B/8 of the top: 0.26 dB). The mode at 517 Hz (eta 0.0011, B = 0.57 Hz) shows in the
// locations' vertical response; its neighbour at 519 Hz lies outside the window.
TEST(FePhasing, AdaptiveGridSamplesAPeakWithinHalfADecibelOfADenseSweep) {
  const FePhasingResult& a = CoarseSweep(FrequencyGridKind::kAdaptive);
  size_t n = a.natural_frequencies_hz.size();
  for (size_t j = 0; j < a.natural_frequencies_hz.size(); ++j)
    if (n == a.natural_frequencies_hz.size() && std::fabs(a.natural_frequencies_hz[j] - 517) < 2)
      n = j;
  ASSERT_LT(n, a.natural_frequencies_hz.size()) << "no mode near 517 Hz";
  const double fn = a.natural_frequencies_hz[n], b = fn * a.modal_loss_factors[n];
  ASSERT_LT(b, 1.0);
  const Loaded& l = Coarse();
  std::vector<int> p, out;
  for (const char* e :
       {"spindle_left_front", "spindle_left_rear", "spindle_right_front", "spindle_right_rear"})
    p.push_back(Dof(l, e, 2));
  for (int k = 1; k <= 6; ++k) out.push_back(Dof(l, "location_" + std::to_string(k), 2));
  Eigen::MatrixXcd amp = Eigen::MatrixXcd::Zero(4, 2);
  amp(0, 0) = amp(1, 0) = amp(2, 1) = amp(3, 1) = l.analysis.sweep.amplitude;
  EnforcedMotionOptions o;
  o.modes.max_frequency_hz = 900;
  o.modes.reference_frequency_hz = 30;
  const ReducedEnforcedMotion solver(l.model.system, p, o);
  // Levels of the in-phase and out-of-phase cases, as the sweep's (cases 0 and 4).
  const LevelAmplitude kind = l.analysis.sweep.level_amplitude;
  double dense = -1e300;
  for (int i = -800; i <= 800; ++i) {
    const double f = fn + b * i / 400.0;
    const Eigen::MatrixXcd r = solver.Solve(f, amp, out).response;
    for (Eigen::Index k = 0; k < r.rows(); ++k)
      for (const double sgn : {1.0, -1.0})
        dense = std::max(
            dense, AccelerationLevelDb(r(k, 0) + sgn * r(k, 1), 2 * std::numbers::pi * f, kind));
  }
  double sampled = -1e300;
  for (size_t i = 0; i < a.sweep.frequency_hz.size(); ++i) {
    if (std::fabs(a.sweep.frequency_hz[i] - fn) > 2 * b) continue;
    for (const PointPhasing& pt : a.sweep.points)
      for (size_t c : {size_t{0}, size_t{4}}) sampled = std::max(sampled, pt.level_db[c][i]);
  }
  EXPECT_NEAR(sampled, dense, 0.5);
  EXPECT_LE(sampled, dense + 1e-9);
}

// At 30-300 Hz the largest mean delta-L of the coarse sweep sits beside the 264 Hz pair where one
// case's level dips (an anti-resonance), which the modal refinement does not target: the adaptive
// sweep adds lines half-way to the pick's neighbours until they agree with it within 3 dB.
TEST(FePhasing, PickBesideAnAntiResonanceIsRefinedUntilResolved) {
  const Loaded& l = Coarse();
  FePhasingSettings a = l.analysis;
  a.sweep.grid = FrequencyGridKind::kAdaptive;
  a.sweep.f_max_hz = 300;
  a.pick_edge_hz = 0.05 * (a.sweep.f_max_hz - a.sweep.f_min_hz);
  NullProgress progress;
  const FePhasingResult r = RunFePhasing(a, l.model, l.mesh.mesh, l.points, progress);
  EXPECT_GT(r.pick_refinement_lines, 0);
  EXPECT_LE(r.pick.largest_step_db, kPickStepLimitDb);
  EXPECT_LE(r.pick.smallest_step_db, kPickStepLimitDb);
  EXPECT_TRUE(r.sweep.resolution.peaks.empty());
}

TEST(FePhasing, PickRuleUsesTheMeanDeltaInsideTheEdges) {
  PhaseSweepResult sw;
  for (int i = 0; i <= 100; ++i) sw.frequency_hz.push_back(100 + i);
  for (int p = 0; p < 2; ++p) {
    PointPhasing pt;
    pt.all_cases.delta_db.assign(101, 10.0);
    sw.points.push_back(pt);
  }
  sw.points[0].all_cases.delta_db[1] = 90;   // at 101 Hz: inside the excluded edge
  sw.points[0].all_cases.delta_db[40] = 30;  // mean 20 at 140 Hz
  sw.points[1].all_cases.delta_db[60] = 2;   // mean 6 at 160 Hz
  sw.points[1].all_cases.delta_db[99] = 0;   // at 199 Hz: excluded
  const PhasingPick pick = PickPhasingFrequencies(sw, {}, 5.0, "test");
  EXPECT_DOUBLE_EQ(sw.frequency_hz[pick.largest], 140);
  EXPECT_DOUBLE_EQ(sw.frequency_hz[pick.smallest], 160);
  EXPECT_DOUBLE_EQ(pick.mean_delta_db[40], 20);
  // A skipped (floor-limited) point is left out of the mean.
  const PhasingPick only1 = PickPhasingFrequencies(sw, {true, false}, 5.0, "test");
  EXPECT_DOUBLE_EQ(sw.frequency_hz[only1.smallest], 160);
  EXPECT_DOUBLE_EQ(only1.mean_delta_db[60], 2);
  EXPECT_THROW(PickPhasingFrequencies(sw, {true, true}, 5.0, "test"), InputError);
  EXPECT_THROW(PickPhasingFrequencies(sw, {}, 60.0, "test"), InputError);
}

}  // namespace analysis_fe_phasing_test
}  // namespace nvh
