// Analysis `phasing` on a mesh (`mesh = "..."` instead of `model`): the [subframe-phasing]
// left/right phase sweep on a mesh's FE model with the structural dynamics engine. Enforced
// harmonic displacement at the excitation points (left amplitude A, right A e^{i phi}), the body
// mounts through the mesh's springs k(1 + i gamma) to ground, the material loss factors of the
// parts; reduced (Craig-Bampton, solve/enforced_motion.h) or direct. Levels, envelopes and delta-L
// per response point as for the lumped models (analysis/phasing.h); the frequencies of largest and
// smallest mean delta-L picked automatically, with the responses (orbits) and operational
// deflection shapes there. On the adaptive grid (the default) the lines are refined around the
// fixed-interface modes by their modal loss factors (analysis/frequency_grid.h), and around a
// pick until its neighbours agree with it within kPickStepLimitDb; a pick or a level peak the
// lines still do not resolve is flagged. Units: SI (m, rad, Hz), levels
// in dB re 1 g. Physics, grid and pick rule: docs/phasing.md.
#pragma once

#include <array>
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "analysis/phasing.h"
#include "core/progress.h"
#include "core/vec3.h"
#include "mesh/mesh.h"

namespace nvh {

class ContentStore;

struct BuiltModel;

struct FeExcitationSettings {
  std::string where;  // file:line of the entry
  std::string point;
  int direction = 2;   // 0..5 = ux..rz
  bool right = false;  // side = "right": phase-shifted
};

struct FePhasingSettings {
  std::string where;
  std::string name;  // results key and figure names; default "<mesh>_phasing"
  std::string mesh;
  std::vector<FeExcitationSettings> excitation;
  PhaseSweepSettings sweep;  // amplitude (m or rad), phases, range, level, cover tolerance
  std::vector<std::string> response_points;  // empty: every point of the mesh with role "response"
  int response_direction = 2;                // level direction (uz); orbits use ux, uy, uz
  double max_mode_frequency_hz = 0;          // 0: 1.5 x f_max
  bool direct = false;                       // method = "direct"
  double pick_edge_hz = 0;  // Hz left out at each end (key default: 5 % of the range)
  int orbit_samples = 48;   // per period
  bool animate = true;      // ODS animations at the picked frequencies
  std::vector<MeasuredRun> measured_runs;
};

// A pick is resolved when neither its mean delta-L nor any response level (of a point that is not
// skipped, any phase case) changes by more than this to an adjacent line.
inline constexpr double kPickStepLimitDb = 3.0;

// Mean delta-L over the points per frequency, and the grid indices of its maximum and minimum
// inside [f_min + edge, f_max - edge] (the first one on ties). Points flagged in `skip` are left
// out of the mean and of the steps. Throws InputError(where) when no line lies inside.
struct PhasingPick {
  std::vector<double> mean_delta_db;
  size_t largest = 0, smallest = 0;
  double lo_hz = 0, hi_hz = 0;  // the pick band
  // Largest change from the pick's line to an adjacent line, of the mean delta-L or of a level
  // (dB); above kPickStepLimitDb the pick is under-resolved.
  double largest_step_db = 0, smallest_step_db = 0;
};
PhasingPick PickPhasingFrequencies(const PhaseSweepResult& sweep, const std::vector<bool>& skip,
                                   double edge_hz, const std::string& where);

// u at output row `row` for phase phi: u_left + e^{i phi} u_right (columns: left driven alone,
// right driven alone).
std::complex<double> CombinedResponse(const Eigen::MatrixXcd& response, Eigen::Index row,
                                      double phase_deg);

// The responses at one picked frequency.
struct FePickedResponse {
  std::string which;  // "largest" or "smallest" (phase variation)
  double frequency_hz = 0;
  Eigen::MatrixXcd response;  // 3 translations per response point x (left, right driven alone), m
  // Operational deflection shapes u_left + e^{i phi} u_right, 3 translations per mesh node, m:
  // [0] in-phase (0 deg), [1] out-of-phase (180 deg).
  std::array<std::vector<std::complex<double>>, 2> ods;
};

struct FePhasingResult {
  std::vector<std::string> response_points;
  std::vector<Vec3> rest_positions;  // m, of the response points' nodes
  size_t prescribed_dofs = 0;
  bool reduced = false;  // !settings.direct
  int basis_size = 0;    // reduced only
  // Fixed-interface modes (excitation DOFs held), elastic ones: always with the reduced method,
  // with the direct one when the adaptive grid needs them. Loss factors: the modal strain energy
  // estimate eta_n = phi_n^T (K_eta + Im S(f_n)) phi_n / phi_n^T (K + Re S(f_n)) phi_n; 0 for a
  // mode that neither side's drive excites (reduced method: its shape is not in the responses).
  std::vector<double> natural_frequencies_hz;
  std::vector<double> modal_loss_factors;
  // Adaptive grid: lines added half-way to a pick's neighbours until it is resolved.
  int pick_refinement_lines = 0;
  PhaseSweepResult sweep;
  PhasingPick pick;
  std::array<FePickedResponse, 2> picked;      // largest, smallest variation
  std::optional<MeasuredRunsResult> measured;  // with measured runs only
};

// points: the mesh's named points (roles pick the default response points). Throws InputError
// naming the entry for unknown points, a DOF excited twice, no response points, no line to pick.
// cache (may be null): where the fixed-interface eigen solve is looked up and kept.
FePhasingResult RunFePhasing(const FePhasingSettings& s, const BuiltModel& model, const Mesh& mesh,
                             const std::vector<NamedPoint>& points, ProgressSink& progress,
                             ContentStore* cache = nullptr);

}  // namespace nvh
