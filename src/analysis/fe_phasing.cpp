// The FE phase sweep: enforced-motion solves per frequency (reduced or direct), levels and
// envelopes per response point, the pick of the frequencies of largest and smallest variation,
// and the responses and deflection shapes there.
#include "analysis/fe_phasing.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "core/error.h"
#include "core/format.h"
#include "model/dof.h"
#include "model/model_builder.h"
#include "model/stiffness_law.h"
#include "solve/enforced_motion.h"
#include "solve/modal_cache.h"
#include "solve/modes.h"

namespace nvh {
namespace {

// A Ritz value within this relative distance of a mode's eigenvalue is that mode (a shape error
// e moves the Ritz value by ~e^2 and the loss factor by ~e: 1e-3 is a 3 % shape, ~1 % loss factor).
constexpr double kRitzMatch = 1e-3;

// Rounds of pick refinement (each halves the gaps around an unresolved pick: 1 Hz -> 1 mHz).
constexpr int kPickRefinements = 10;

// Prescribed DOFs and their amplitudes: the left ones driven with A (case 0), the right ones with
// A (case 1).
struct Drive {
  std::vector<int> prescribed;
  Eigen::MatrixXcd amplitudes;
};

// The response points: names, their output DOFs (ux, uy, uz each) and rest positions.
struct Outputs {
  std::vector<std::string> names;
  std::vector<int> dofs;
  std::vector<Vec3> rest;
};

// The responses of one sweep: per frequency, outputs x 2 cases (left driven alone, right driven
// alone), m.
struct FeSweep {
  std::vector<double> frequency_hz;
  std::vector<Eigen::MatrixXcd> response;
};

int NodeOf(const FePhasingSettings& s, const BuiltModel& model, const std::string& point,
           const std::string& where) {
  const auto it = model.point_node.find(point);
  if (it == model.point_node.end())
    throw InputError(where, "no named point '" + point + "' on mesh " + s.mesh);
  return it->second;
}

Drive Excitation(const FePhasingSettings& s, const BuiltModel& model) {
  Drive d;
  d.amplitudes = Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(s.excitation.size()), 2);
  for (size_t k = 0; k < s.excitation.size(); ++k) {
    const FeExcitationSettings& e = s.excitation[k];
    const int dof = DofIndex(NodeOf(s, model, e.point, e.where + ":point"), e.direction);
    if (std::find(d.prescribed.begin(), d.prescribed.end(), dof) != d.prescribed.end())
      throw InputError(e.where,
                       "point '" + e.point + "' " + kDofNames[e.direction] + " is excited twice");
    d.prescribed.push_back(dof);
    d.amplitudes(static_cast<Eigen::Index>(k), e.right ? 1 : 0) = s.sweep.amplitude;
  }
  return d;
}

Outputs ResponseOutputs(const FePhasingSettings& s, const BuiltModel& model,
                        const std::vector<NamedPoint>& points) {
  Outputs o;
  o.names = s.response_points;
  if (o.names.empty())
    for (const NamedPoint& p : points)
      if (p.role == PointRole::kResponse) o.names.push_back(p.name);
  if (o.names.empty())
    throw InputError(s.where + ":response_points",
                     "no response points (none given, none with role \"response\")");
  for (const std::string& n : o.names) {
    const int node = NodeOf(s, model, n, s.where + ":response_points");
    for (int c = 0; c < 3; ++c) o.dofs.push_back(DofIndex(node, c));
    o.rest.push_back(model.system.node_positions[static_cast<size_t>(node)]);
  }
  return o;
}

// The solver of the settings' method; `reduced` points at it when it is the reduced one.
std::unique_ptr<EnforcedMotionSolver> MakeSolver(const FePhasingSettings& s,
                                                 const BuiltModel& model, const Drive& drive,
                                                 const ReducedEnforcedMotion*& reduced,
                                                 ProgressSink& progress, ContentStore* cache) {
  reduced = nullptr;
  if (s.direct) return std::make_unique<DirectEnforcedMotion>(model.system, drive.prescribed);
  EnforcedMotionOptions o;
  o.modes.max_frequency_hz =
      s.max_mode_frequency_hz > 0 ? s.max_mode_frequency_hz : 1.5 * s.sweep.f_max_hz;
  o.modes.reference_frequency_hz = s.sweep.f_min_hz;
  progress.Stage("phasing '" + s.name + "': fixed-interface modes up to " +
                 Fmt(o.modes.max_frequency_hz, "%g") + " Hz");
  auto r = std::make_unique<ReducedEnforcedMotion>(model.system, drive.prescribed, o, cache);
  reduced = r.get();
  return r;
}

// eta = phi^T (K_eta + Im S(f)) phi / phi^T (K + Re S(f)) phi for a real shape phi (any scale):
// the modal strain energy loss factor, first-order exact for light non-proportional damping.
double StrainEnergyLossFactor(const StructuralSystem& sys, const Eigen::VectorXd& phi,
                              double f_hz) {
  double loss = sys.damping_stiffness.size() ? phi.dot(sys.damping_stiffness * phi) : 0.0;
  double stiff = phi.dot(sys.stiffness * phi);
  for (const FrequencyDependentSpring& sp : sys.fd_springs) {
    const TwoPortStiffness k = sp.law->At(f_hz);
    const double a = phi[sp.dof1], b = sp.dof2 >= 0 ? phi[sp.dof2] : 0.0;
    const std::complex<double> e =
        k.k11 * a * a + (sp.dof2 >= 0 ? k.k22 * b * b - 2.0 * k.k12 * a * b : 0.0);
    loss += e.imag();
    stiff += e.real();
  }
  return stiff > 0 ? loss / stiff : 0.0;
}

// w^T (K + Re S(f)) w for the columns of w: the stiffness the modes were computed with.
Eigen::MatrixXd ProjectedStiffness(const StructuralSystem& sys, const Eigen::MatrixXd& w,
                                   double f_hz) {
  Eigen::MatrixXd a = w.transpose() * (sys.stiffness * w);
  for (const FrequencyDependentSpring& sp : sys.fd_springs) {
    const TwoPortStiffness k = sp.law->At(f_hz);
    const Eigen::RowVectorXd w1 = w.row(sp.dof1);
    a += k.k11.real() * w1.transpose() * w1;
    if (sp.dof2 >= 0) {
      const Eigen::RowVectorXd w2 = w.row(sp.dof2);
      a += k.k22.real() * w2.transpose() * w2 -
           k.k12.real() * (w1.transpose() * w2 + w2.transpose() * w1);
    }
  }
  return 0.5 * (a + a.transpose());
}

// The reduced solver keeps its fixed-interface modes' frequencies, not their shapes. The shapes
// of the modes the drive excites are recovered exactly from its responses: u(f) - u(f_ref) has
// no constraint-mode part (the prescribed motion is the same at every f), so it lies in the span
// of the modes Phi and the correction vectors X, which are M- and K-orthogonal to Phi (hence
// Ritz values of X lie above the mode limit). Rayleigh-Ritz of (K, M) on the span of these
// differences at every modal frequency, both cases, real and imaginary parts, then returns each
// excited mode as a Ritz pair with the mode's eigenvalue. A mode no case excites has no Ritz
// value at its eigenvalue: its loss factor is left at 0 (it makes no peak to resolve).
std::vector<GridResonance> ReducedResonances(const StructuralSystem& sys,
                                             const ReducedEnforcedMotion& solver,
                                             const Drive& drive) {
  const ModalResult& m = solver.fixed_interface_modes();
  std::vector<GridResonance> out;
  std::vector<double> lambda;
  for (size_t j = static_cast<size_t>(m.rigid_body_count); j < m.frequencies_hz.size(); ++j)
    if (m.eigenvalues[j] > 0) {
      out.push_back({m.frequencies_hz[j], 0.0});
      lambda.push_back(m.eigenvalues[j]);
    }
  if (out.empty()) return out;
  const Eigen::MatrixXcd u0 = solver.FullResponse(0.5 * out.front().frequency_hz, drive.amplitudes);
  const Eigen::Index cases = u0.cols();
  Eigen::MatrixXd v(sys.dof_count, static_cast<Eigen::Index>(out.size()) * 2 * cases);
  Eigen::Index col = 0;
  for (const GridResonance& r : out) {
    const Eigen::MatrixXcd d = solver.FullResponse(r.frequency_hz, drive.amplitudes) - u0;
    for (Eigen::Index c = 0; c < cases; ++c) {
      v.col(col++) = d.col(c).real();
      v.col(col++) = d.col(c).imag();
    }
  }
  // M-orthonormal basis of span(v), dropping directions at rounding level. The columns differ in
  // size by the modes' amplification (1/eta): scaled to unit M-norm first, so that a broad mode's
  // direction is not lost in a lightly damped one's rounding.
  for (Eigen::Index k = 0; k < v.cols(); ++k) {
    const double norm = std::sqrt(v.col(k).dot(sys.mass * v.col(k)));
    if (norm > 0) v.col(k) /= norm;
  }
  const Eigen::MatrixXd g = v.transpose() * (sys.mass * v);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ge(0.5 * (g + g.transpose()));
  // The differences span at most the q block (modes and correction vectors): its size of the
  // leading directions, those above rounding (1e-15 of the largest).
  const double g_max = ge.eigenvalues().maxCoeff();
  const Eigen::Index q_block =
      solver.basis_size() - static_cast<Eigen::Index>(drive.prescribed.size());
  std::vector<Eigen::Index> keep;
  for (Eigen::Index k = ge.eigenvalues().size() - 1; k >= 0; --k)
    if (ge.eigenvalues()[k] > 1e-15 * g_max && static_cast<Eigen::Index>(keep.size()) < q_block)
      keep.push_back(k);
  Eigen::MatrixXd q(g.rows(), static_cast<Eigen::Index>(keep.size()));
  for (size_t k = 0; k < keep.size(); ++k)
    q.col(static_cast<Eigen::Index>(k)) =
        ge.eigenvectors().col(keep[k]) / std::sqrt(ge.eigenvalues()[keep[k]]);
  const Eigen::MatrixXd w = v * q;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ritz(
      ProjectedStiffness(sys, w, m.reference_frequency_hz));
  const Eigen::VectorXd& theta = ritz.eigenvalues();
  for (size_t n = 0; n < out.size(); ++n) {
    Eigen::Index best = 0;
    (theta.array() - lambda[n]).abs().minCoeff(&best);
    // Within kRitzMatch, and nearer than a quarter of the way to the next mode (close pairs).
    double match = kRitzMatch * lambda[n];
    for (size_t o = 0; o < out.size(); ++o)
      if (o != n) match = std::min(match, 0.25 * std::fabs(lambda[o] - lambda[n]));
    if (std::fabs(theta[best] - lambda[n]) > match) continue;
    const Eigen::VectorXd phi = w * ritz.eigenvectors().col(best);
    out[n].loss_factor = StrainEnergyLossFactor(sys, phi, out[n].frequency_hz);
  }
  return out;
}

// The fixed-interface modes (excitation DOFs held) and their loss factors: the reduced solver's,
// with shapes from its responses, or (direct method, adaptive grid) the held system's modes up to
// the reduced method's limit. Empty for the direct method on a uniform grid.
std::vector<GridResonance> HeldResonances(const FePhasingSettings& s, const BuiltModel& model,
                                          const Drive& drive, const ReducedEnforcedMotion* reduced,
                                          ContentStore* cache) {
  if (reduced) return ReducedResonances(model.system, *reduced, drive);
  std::vector<GridResonance> out;
  if (s.sweep.grid != FrequencyGridKind::kAdaptive) return out;
  ModalOptions o;
  o.max_frequency_hz =
      s.max_mode_frequency_hz > 0 ? s.max_mode_frequency_hz : 1.5 * s.sweep.f_max_hz;
  o.reference_frequency_hz = s.sweep.f_min_hz;
  const ModalResult m = CachedModes(cache, HoldDofs(model.system, drive.prescribed), o);
  for (size_t j = static_cast<size_t>(m.rigid_body_count); j < m.frequencies_hz.size(); ++j) {
    const double f = m.frequencies_hz[j];
    out.push_back(
        {f, StrainEnergyLossFactor(model.system, m.shapes.col(static_cast<Eigen::Index>(j)), f)});
  }
  return out;
}

// Solves the lines `add` (not yet in fs) and inserts them in order.
void SolveLines(const EnforcedMotionSolver& solver, const Drive& drive, const Outputs& outputs,
                std::vector<double> add, FeSweep& fs) {
  std::sort(add.begin(), add.end());
  for (double f : add) {
    const auto at = std::lower_bound(fs.frequency_hz.begin(), fs.frequency_hz.end(), f);
    const auto k = at - fs.frequency_hz.begin();
    fs.frequency_hz.insert(at, f);
    fs.response.insert(fs.response.begin() + k,
                       solver.Solve(f, drive.amplitudes, outputs.dofs).response);
  }
}

PhaseSweepResult Levels(const FePhasingSettings& a, const std::vector<std::string>& names,
                        const FeSweep& fs) {
  const PhaseSweepSettings& s = a.sweep;
  PhaseSweepResult out;
  out.frequency_hz = fs.frequency_hz;
  out.phases_deg = s.phases_deg;
  out.level_label = LevelLabel(s.level_amplitude);
  const size_t nf = fs.frequency_hz.size(), nc = s.phases_deg.size();
  std::vector<std::vector<std::complex<double>>> sides[2];  // [side][point][frequency]
  for (auto& side : sides) side.assign(names.size(), std::vector<std::complex<double>>(nf));
  for (size_t p = 0; p < names.size(); ++p) {
    PointPhasing pt;
    pt.dof = names[p];
    pt.level_db.assign(nc, std::vector<double>(nf));
    const Eigen::Index row = static_cast<Eigen::Index>(3 * p) + a.response_direction;
    for (size_t i = 0; i < nf; ++i) {
      const double w = 2 * std::numbers::pi * fs.frequency_hz[i];
      sides[0][p][i] = fs.response[i](row, 0);
      sides[1][p][i] = fs.response[i](row, 1);
      for (size_t c = 0; c < nc; ++c)
        pt.level_db[c][i] = AccelerationLevelDb(
            CombinedResponse(fs.response[i], row, s.phases_deg[c]), w, s.level_amplitude);
    }
    out.points.push_back(std::move(pt));
  }
  AddEnvelopes(out, s.cover_tolerance_db);
  for (size_t p = 0; p < names.size(); ++p)
    SetEveryPhaseEnvelope(out.points[p], sides[0][p], sides[1][p], out.frequency_hz,
                          s.level_amplitude, s.cover_tolerance_db);
  return out;
}

// u_left + e^{i phi} u_right at the 3 translations of every mesh node, from the full response.
std::vector<std::complex<double>> DeflectionShape(const Eigen::MatrixXcd& full, size_t nodes,
                                                  double phase_deg) {
  std::vector<std::complex<double>> shape(3 * nodes);
  for (size_t i = 0; i < nodes; ++i)
    for (int k = 0; k < 3; ++k)
      shape[3 * i + static_cast<size_t>(k)] =
          CombinedResponse(full, DofIndex(static_cast<int>(i), k), phase_deg);
  return shape;
}

// Largest change from line i to an adjacent line of the mean delta-L and of every level that is
// not cancelled (of the points not skipped).
double PickStepDb(const PhaseSweepResult& sw, const std::vector<bool>& skip,
                  const std::vector<double>& mean, size_t i) {
  double step = 0;
  for (size_t j : {i - 1, i + 1}) {
    if (j >= mean.size()) continue;  // no line there (i - 1 wraps for i = 0)
    step = std::max(step, std::fabs(mean[j] - mean[i]));
    for (size_t p = 0; p < sw.points.size(); ++p) {
      if (p < skip.size() && skip[p]) continue;
      const PointPhasing& pt = sw.points[p];
      for (const std::vector<double>& l : pt.level_db) {
        const bool cancelled = std::min(l[i], l[j]) <= kPhasingLevelFloorDb ||
                               l[i] < pt.all_cases.max_db[i] - kPhasingCancelledBelowDb ||
                               l[j] < pt.all_cases.max_db[j] - kPhasingCancelledBelowDb;
        if (!cancelled) step = std::max(step, std::fabs(l[j] - l[i]));
      }
    }
  }
  return step;
}

}  // namespace

std::complex<double> CombinedResponse(const Eigen::MatrixXcd& r, Eigen::Index row,
                                      double phase_deg) {
  return r(row, 0) + std::polar(1.0, phase_deg * std::numbers::pi / 180.0) * r(row, 1);
}

PhasingPick PickPhasingFrequencies(const PhaseSweepResult& sw, const std::vector<bool>& skip,
                                   double edge_hz, const std::string& where) {
  PhasingPick pick;
  const size_t nf = sw.frequency_hz.size();
  pick.mean_delta_db.assign(nf, 0.0);
  size_t used = 0;
  for (size_t p = 0; p < sw.points.size(); ++p) {
    if (p < skip.size() && skip[p]) continue;
    ++used;
    for (size_t i = 0; i < nf; ++i) pick.mean_delta_db[i] += sw.points[p].all_cases.delta_db[i];
  }
  if (used == 0)
    throw InputError(where, "no response point with a physical ΔL to pick frequencies from");
  for (double& d : pick.mean_delta_db) d /= static_cast<double>(used);
  pick.lo_hz = sw.frequency_hz.front() + edge_hz;
  pick.hi_hz = sw.frequency_hz.back() - edge_hz;
  bool any = false;
  for (size_t i = 0; i < nf; ++i) {
    const double f = sw.frequency_hz[i];
    if (f < pick.lo_hz - 1e-9 || f > pick.hi_hz + 1e-9) continue;
    if (!any || pick.mean_delta_db[i] > pick.mean_delta_db[pick.largest]) pick.largest = i;
    if (!any || pick.mean_delta_db[i] < pick.mean_delta_db[pick.smallest]) pick.smallest = i;
    any = true;
  }
  if (!any)
    throw InputError(where + ":pick_edge_hz", "no frequency line between the excluded band edges");
  pick.largest_step_db = PickStepDb(sw, skip, pick.mean_delta_db, pick.largest);
  pick.smallest_step_db = PickStepDb(sw, skip, pick.mean_delta_db, pick.smallest);
  return pick;
}

namespace {

// Adaptive grid: a pick whose neighbours differ from it by more than kPickStepLimitDb sits on a
// feature the modal refinement does not resolve (typically one case's anti-resonance, which makes
// a sharp peak of delta-L); halve the gaps to its neighbours until it is resolved, a few times at
// most, and pick again.
void RefineUnresolvedPicks(const FePhasingSettings& s, const EnforcedMotionSolver& solver,
                           const Drive& drive, const Outputs& outputs,
                           const std::vector<bool>& skip, FeSweep& fs, FePhasingResult& r) {
  for (int round = 0; round < kPickRefinements; ++round) {
    std::vector<double> add;
    for (const auto& [i, step] : {std::pair{r.pick.largest, r.pick.largest_step_db},
                                  std::pair{r.pick.smallest, r.pick.smallest_step_db}}) {
      if (step <= kPickStepLimitDb) continue;
      const std::vector<double>& f = fs.frequency_hz;
      if (i > 0) add.push_back(0.5 * (f[i - 1] + f[i]));
      if (i + 1 < f.size()) add.push_back(0.5 * (f[i] + f[i + 1]));
    }
    std::sort(add.begin(), add.end());
    add.erase(std::unique(add.begin(), add.end()), add.end());
    if (add.empty()) return;
    SolveLines(solver, drive, outputs, add, fs);
    r.pick_refinement_lines += static_cast<int>(add.size());
    r.sweep = Levels(s, outputs.names, fs);
    r.pick = PickPhasingFrequencies(r.sweep, skip, s.pick_edge_hz, s.where);
  }
}

}  // namespace

FePhasingResult RunFePhasing(const FePhasingSettings& s, const BuiltModel& model, const Mesh& mesh,
                             const std::vector<NamedPoint>& points, ProgressSink& progress,
                             ContentStore* cache) {
  const Drive drive = Excitation(s, model);
  Outputs outputs = ResponseOutputs(s, model, points);
  const ReducedEnforcedMotion* reduced = nullptr;
  const std::unique_ptr<EnforcedMotionSolver> solver =
      MakeSolver(s, model, drive, reduced, progress, cache);
  FePhasingResult r;
  if (reduced || s.sweep.grid == FrequencyGridKind::kAdaptive)
    progress.Stage("phasing '" + s.name + "': modal loss factors of the fixed-interface modes");
  const std::vector<GridResonance> resonances = HeldResonances(s, model, drive, reduced, cache);
  for (const GridResonance& m : resonances) {
    r.natural_frequencies_hz.push_back(m.frequency_hz);
    r.modal_loss_factors.push_back(m.loss_factor);
  }
  FeSweep fs;
  fs.frequency_hz = PhaseSweepFrequencies(s.sweep, resonances, s.where);
  progress.Stage("phasing '" + s.name + "': " +
                 (s.direct ? std::string("direct solve")
                           : std::to_string(reduced->basis_size()) + " reduced coordinates") +
                 ", " + std::to_string(fs.frequency_hz.size()) + " frequencies");
  for (double f : fs.frequency_hz)
    fs.response.push_back(solver->Solve(f, drive.amplitudes, outputs.dofs).response);

  r.sweep = Levels(s, outputs.names, fs);
  std::vector<bool> skip;
  for (const PointPhasing& p : r.sweep.points) skip.push_back(FloorLimited(p));
  r.pick = PickPhasingFrequencies(r.sweep, skip, s.pick_edge_hz, s.where);
  if (s.sweep.grid == FrequencyGridKind::kAdaptive)
    RefineUnresolvedPicks(s, *solver, drive, outputs, skip, fs, r);
  SetSweepResolution(r.sweep, s.sweep, resonances);
  r.prescribed_dofs = drive.prescribed.size();
  r.reduced = reduced != nullptr;
  if (reduced) r.basis_size = reduced->basis_size();
  const std::array<std::pair<size_t, const char*>, 2> picks{
      {{r.pick.largest, "largest"}, {r.pick.smallest, "smallest"}}};
  for (size_t k = 0; k < picks.size(); ++k) {
    FePickedResponse& p = r.picked[k];
    p.which = picks[k].second;
    p.frequency_hz = r.sweep.frequency_hz[picks[k].first];
    p.response = fs.response[picks[k].first];
    const Eigen::MatrixXcd full = solver->FullResponse(p.frequency_hz, drive.amplitudes);
    for (size_t c = 0; c < 2; ++c)
      p.ods[c] = DeflectionShape(full, mesh.nodes.size(), c == 0 ? 0.0 : 180.0);
  }
  r.response_points = std::move(outputs.names);
  r.rest_positions = std::move(outputs.rest);
  if (!s.measured_runs.empty()) r.measured = CompareMeasuredRuns(s.measured_runs);
  return r;
}

}  // namespace nvh
