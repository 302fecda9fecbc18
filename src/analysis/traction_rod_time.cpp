#include "analysis/traction_rod_time.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <random>

#include <Eigen/Eigenvalues>

#include "acoustics/power_flow.h"
#include "acoustics/transfer.h"
#include "acoustics/welch.h"
#include "core/constants.h"
#include "core/error.h"
#include "model/force_law.h"
#include "model/maxwell_series.h"
#include "model/time_function.h"
#include "solve/time_integration.h"

namespace nvh {
namespace {

using cd = std::complex<double>;
constexpr int kFrame = 0, kBody = 6, kPin = 12, kRod = 18;  // first DOF of each block

// Row of u_P along d (0-5) for a rigid body whose six DOFs start at `first`, reference point R.
void RigidRow(Eigen::VectorXd& c, int first, const Eigen::Vector3d& p, const Eigen::Vector3d& r0,
              int d, double sign) {
  const Eigen::Vector3d r = p - r0;
  if (d >= 3) {
    c(first + d) += sign;
    return;
  }
  c(first + d) += sign;
  // theta x r: x = ty rz - tz ry, y = tz rx - tx rz, z = tx ry - ty rx.
  const int a = (d + 1) % 3, b = (d + 2) % 3;
  c(first + 3 + a) += sign * r(b);
  c(first + 3 + b) -= sign * r(a);
}

// The rod's free-free modes (rigid ones included) up to f_max, mass-normalised.
struct RodBasis {
  Eigen::VectorXd omega;   // rad/s
  Eigen::MatrixXd shapes;  // rod DOFs x modes
  RodModel model;
};

RodBasis RodModes(const RodTimeSettings& s) {
  RodBasis b;
  b.model = BuildRodModel(s.rod, {0, 0, 0, 0, 0, 0}, false);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(b.model.stiffness, b.model.mass);
  if (es.info() != Eigen::Success) throw SolveError(s.where + ": the rod's eigensolver failed");
  const double w_max = 2 * kPi * s.rod_modes_up_to_hz;
  int keep = 0;
  while (keep < es.eigenvalues().size() && es.eigenvalues()(keep) < w_max * w_max) ++keep;
  b.omega = es.eigenvalues().head(keep).cwiseMax(0.0).cwiseSqrt();
  for (int i = 0; i < std::min(keep, 6); ++i) b.omega(i) = 0;  // the six rigid-body modes
  b.shapes = es.eigenvectors().leftCols(keep);
  return b;
}

std::shared_ptr<const ForceElement> Joint(const RubberJoint& j, int d, double reference_hz,
                                          const std::string& where) {
  auto law =
      std::make_shared<PolynomialLaw>(std::array<double, 4>{0, j.a1[d], j.a2[d], j.a3[d]}, where);
  const double c = j.loss_factor * j.a1[d] / (2 * kPi * reference_hz);
  return std::make_shared<ElasticDashpotElement>(law, c, where);
}

// The element's small-motion law for the frequency domain: a1 and the dashpot of Joint().
RodVehicleModel::LinearElement JointLinear(const RubberJoint& j, int d, double reference_hz) {
  return {false, j.a1[d], j.loss_factor * j.a1[d] / (2 * kPi * reference_hz)};
}

std::shared_ptr<const ForceElement> PathElement(const RodPathComponent& p,
                                                const std::string& where) {
  if (p.law == RodPathLaw::kSpring) {
    auto law = std::make_shared<PolynomialLaw>(std::array<double, 4>{0, p.stiffness, 0, 0}, where);
    return std::make_shared<ElasticDashpotElement>(law, p.damping, where);
  }
  MaxwellSeries m;
  m.branches.push_back({p.stiffness, p.damping / p.stiffness});
  return std::make_shared<MaxwellSeriesElement>(m, where);
}

// ---- the frame's motion: random-phase lines per stage.

struct FrameLines {
  std::vector<double> omega;                 // rad/s
  std::array<std::vector<cd>, 6> amplitude;  // complex peak amplitude of each frame DOF per line
};

// Frame bounce and pitch from the two wheelsets' vertical inputs (front z_f, rear lagged by
// b / v), lateral and yaw from the lateral inputs: the frame a rigid body on the primary springs
// and dampers, the wheels following the rail.
FrameLines StageLines(const RodTimeSettings& s, const RodStage& st, std::mt19937_64& rng) {
  const RodVehicle& v = s.vehicle;
  FrameLines out;
  const double duration = st.duration, df = 1 / duration;
  auto phase = [&]() { return 2 * kPi * (double(rng() >> 11) * 0x1.0p-53); };
  const double tau = v.wheelbase / st.speed, half = v.wheelbase / 2;
  const double kb = 2 * v.primary_vertical, cb = 2 * v.primary_vertical_damping;
  const double kl = 2 * v.primary_lateral, cl = 2 * v.primary_lateral_damping;
  auto filter = [](double k, double c, double m, double w) {
    return cd(k, w * c) / cd(k - w * w * m, w * c);
  };
  const int lines = static_cast<int>(s.excitation_up_to_hz / df);
  for (int k = 1; k <= lines; ++k) {
    const double f = k * df, w = 2 * kPi * f;
    const double gv = TemporalPsd(v.vertical, st.speed, f) + RoughnessPsd(v.roughness, st.speed, f);
    const double gl = TemporalPsd(v.lateral, st.speed, f);
    const cd zv = std::polar(std::sqrt(2 * gv * df), phase());
    const cd zl = std::polar(std::sqrt(2 * gl * df), phase());
    const cd lag = std::polar(1.0, -w * tau);  // rear wheelset meets the profile tau later
    out.omega.push_back(w);
    out.amplitude[1].push_back(filter(kl, cl, v.frame_mass, w) * zl * (1.0 + lag) / 2.0);
    out.amplitude[2].push_back(filter(kb, cb, v.frame_mass, w) * zv * (1.0 + lag) / 2.0);
    // Pitch: front up is nose up, a rotation about -y (x forward, z up): theta_y = -(z_f - z_r)/b.
    out.amplitude[4].push_back(
        -filter(kb * half * half, cb * half * half, v.frame_pitch_inertia, w) * zv * (1.0 - lag) /
        v.wheelbase);
    out.amplitude[5].push_back(filter(kl * half * half, cl * half * half, v.frame_yaw_inertia, w) *
                               zl * (1.0 - lag) / v.wheelbase);
    out.amplitude[0].push_back(0);
    out.amplitude[3].push_back(0);
  }
  // The sleeper-passing line v / s on both wheelsets.
  if (v.sleeper_amplitude > 0) {
    const double w = 2 * kPi * st.speed / v.sleeper_spacing;
    const cd z = std::polar(v.sleeper_amplitude, phase()), lag = std::polar(1.0, -w * tau);
    out.omega.push_back(w);
    out.amplitude[2].push_back(filter(kb, cb, v.frame_mass, w) * z * (1.0 + lag) / 2.0);
    out.amplitude[4].push_back(
        -filter(kb * half * half, cb * half * half, v.frame_pitch_inertia, w) * z * (1.0 - lag) /
        v.wheelbase);
    for (int d : {0, 1, 3, 5}) out.amplitude[d].push_back(0);
  }
  return out;
}

// Samples of each frame DOF on the grid t_n = n dt: every stage's lines, weighted by a raised-
// cosine cross-fade over `transition` at each stage change.
std::array<std::vector<double>, 6> FrameSamples(const RodTimeSettings& s,
                                                const std::vector<double>& start, int samples,
                                                double dt) {
  std::array<std::vector<double>, 6> out;
  for (auto& v : out) v.assign(static_cast<size_t>(samples), 0.0);
  std::mt19937_64 rng(s.seed);
  for (size_t k = 0; k < s.stages.size(); ++k) {
    const FrameLines lines = StageLines(s, s.stages[k], rng);
    const double t_on = start[k], t_off = start[k] + s.stages[k].duration;
    const int n0 = std::max(0, static_cast<int>(std::floor((t_on - s.transition) / dt)));
    const int n1 = std::min(samples, static_cast<int>(std::ceil((t_off + s.transition) / dt)) + 1);
    auto weight = [&](double t) {
      auto ramp = [&](double x) {
        return x <= 0 ? 0.0 : x >= 1 ? 1.0 : 0.5 - 0.5 * std::cos(kPi * x);
      };
      // The first stage fades in from rest over `transition` (no jump of the enforced motion).
      const double up =
          k == 0 ? ramp(t / s.transition) : ramp((t - t_on + s.transition) / s.transition);
      const double down =
          k + 1 == s.stages.size() ? 1.0 : 1 - ramp((t - t_off + s.transition) / s.transition);
      return up * down;
    };
    for (size_t l = 0; l < lines.omega.size(); ++l) {
      const cd step = std::polar(1.0, lines.omega[l] * dt);
      cd rot = std::polar(1.0, lines.omega[l] * n0 * dt);
      for (int n = n0; n < n1; ++n, rot *= step) {
        const double w = weight(n * dt);
        if (w == 0) continue;
        for (int d = 0; d < 6; ++d)
          if (lines.amplitude[d][l] != 0.0) out[d][n] += w * (lines.amplitude[d][l] * rot).real();
      }
    }
  }
  return out;
}

// Linear interpolation of a history sampled at `t` onto the uniform grid.
std::vector<double> Resample(const std::vector<double>& t, const Eigen::RowVectorXd& x,
                             const std::vector<double>& grid) {
  std::vector<double> out(grid.size());
  size_t j = 0;
  for (size_t i = 0; i < grid.size(); ++i) {
    while (j + 2 < t.size() && t[j + 1] < grid[i]) ++j;
    const double a = t[j], b = t[j + 1],
                 u = b > a ? std::clamp((grid[i] - a) / (b - a), 0.0, 1.0) : 0;
    out[i] = (1 - u) * x(static_cast<Eigen::Index>(j)) + u * x(static_cast<Eigen::Index>(j + 1));
  }
  return out;
}

}  // namespace

RodVehicleModel BuildRodVehicle(const RodTimeSettings& s) {
  ValidateTractionRod(s.rod);
  if (s.stages.empty()) throw InputError(s.where, "expected at least one stage");
  for (const RodStage& st : s.stages)
    if (!(st.speed > 0 && st.duration > s.settle + s.transition))
      throw InputError(s.where, "stage '" + st.name +
                                    "' needs a positive speed and a duration longer than the "
                                    "settle and transition times");
  const RodVehicle& v = s.vehicle;
  const RodBasis basis = RodModes(s);
  const int nq = static_cast<int>(basis.omega.size());
  const int n = kRod + nq;
  RodVehicleModel out;
  TimeDomainModel& m = out.model;
  m.where = s.where;
  const char* const dir[6] = {"x", "y", "z", "rx", "ry", "rz"};
  for (const char* part : {"frame", "body", "pin2"})
    for (const char* d : dir) m.dof_names.push_back(std::string(part) + "." + d);
  for (int q = 0; q < nq; ++q) m.dof_names.push_back("rod_q" + std::to_string(q + 1));
  m.mass = Eigen::MatrixXd::Zero(n, n);
  m.damping = Eigen::MatrixXd::Zero(n, n);
  m.stiffness = Eigen::MatrixXd::Zero(n, n);
  for (int d = 0; d < 3; ++d) {
    m.mass(kBody + d, kBody + d) = v.body_mass;
    m.mass(kBody + 3 + d, kBody + 3 + d) = v.body_inertia[d];
    m.mass(kPin + d, kPin + d) = s.rod.pin_mass;
    m.mass(kPin + 3 + d, kPin + 3 + d) = s.rod.pin_inertia[d];
  }
  for (int q = 0; q < nq; ++q) {
    m.mass(kRod + q, kRod + q) = 1;
    m.stiffness(kRod + q, kRod + q) = basis.omega(q) * basis.omega(q);
    m.damping(kRod + q, kRod + q) = 2 * s.rod_modal_damping * basis.omega(q);
  }
  for (int i = 0; i < n; ++i) (i < kBody ? m.enforced : m.free).push_back(i);
  const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  const Eigen::Vector3d pin2 = v.pin1 + Eigen::Vector3d(s.rod.length, 0, 0);
  auto rod_row = [&](Eigen::VectorXd& c, int end, int d, double sign) {
    const int dof = (end == 0 ? basis.model.end_dof[0] : basis.model.end_dof[1]) + d;
    c.segment(kRod, nq) += sign * basis.shapes.row(dof).transpose();
  };
  // The rod's joints and the centre pin: 18 elements, x, y, z first (the rod forces).
  for (int d = 0; d < 6; ++d) {
    Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
    RigidRow(c, kFrame, v.pin1, origin, d, 1);
    rod_row(c, 0, d, -1);
    m.elements.push_back({std::string("joint1.") + dir[d], c,
                          Joint(s.rod.joint, d, s.joint_reference_hz, s.where + ": joint 1")});
    out.linear.push_back(JointLinear(s.rod.joint, d, s.joint_reference_hz));
  }
  for (int d = 0; d < 6; ++d) {
    Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
    rod_row(c, 1, d, 1);
    c(kPin + d) -= 1;
    m.elements.push_back({std::string("joint2.") + dir[d], c,
                          Joint(s.rod.joint, d, s.joint_reference_hz, s.where + ": joint 2")});
    out.linear.push_back(JointLinear(s.rod.joint, d, s.joint_reference_hz));
  }
  for (int d = 0; d < 6; ++d) {
    Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
    c(kPin + d) += 1;
    RigidRow(c, kBody, pin2, v.body_cg, d, -1);
    m.elements.push_back({std::string("centre_pin.") + dir[d], c,
                          Joint(v.centre_pin, d, s.joint_reference_hz, s.where + ": centre pin")});
    out.linear.push_back(JointLinear(v.centre_pin, d, s.joint_reference_hz));
  }
  for (const RodSecondaryPath& p : v.paths) {
    for (const RodPathComponent& k : p.components) {
      Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
      RigidRow(c, kFrame, p.frame_point, origin, k.direction, 1);
      RigidRow(c, kBody, p.body_point, v.body_cg, k.direction, -1);
      m.elements.push_back(
          {p.name + "." + dir[k.direction], c, PathElement(k, s.where + ": " + p.name)});
      out.linear.push_back({k.law == RodPathLaw::kMaxwellDamper, k.stiffness, k.damping});
    }
  }
  out.rod_modes = nq;
  out.rod_shapes = basis.shapes;
  out.pin2 = pin2;
  return out;
}

Eigen::MatrixXcd RodVehicleModel::DynamicStiffness(double frequency_hz) const {
  const double w = 2 * kPi * frequency_hz;
  Eigen::MatrixXcd z = model.stiffness.cast<cd>() + model.damping.cast<cd>() * cd(0, w) -
                       (w * w) * model.mass.cast<cd>();
  for (size_t e = 0; e < model.elements.size(); ++e) {
    const LinearElement& l = linear[e];
    // Maxwell: k i w c / (k + i w c), written in 1 / k + 1 / (i w c) form; no static stiffness.
    const cd k = !l.maxwell ? cd(l.stiffness, w * l.damping)
                 : w == 0   ? cd(0, 0)
                            : 1.0 / (1.0 / l.stiffness + 1.0 / cd(0, w * l.damping));
    const Eigen::VectorXd& c = model.elements[e].connection;
    z += k * (c * c.transpose()).cast<cd>();
  }
  return z;
}

namespace {

// The ODS at the largest car-body-side rod force (RodTimeResult::ods).
void OperatingShape(const RodTimeSettings& s, const RodVehicleModel& built, const TimeHistory& th,
                    const std::vector<double>& grid, RodTimeResult& out) {
  const double dt = s.time_step;
  SegmentSettings seg;
  seg.sample_rate_hz = 1 / dt;
  seg.segment_length = static_cast<std::size_t>(s.segment_length);
  seg.where = s.where;
  double best = -1;
  size_t best_stage = 0, best_bin = 0;
  for (size_t k = 0; k < out.stages.size(); ++k) {
    const size_t i0 = static_cast<size_t>(std::round(out.stages[k].t0 / dt)),
                 i1 = static_cast<size_t>(std::round(out.stages[k].t1 / dt));
    std::vector<double> sum;
    for (int d = 0; d < 3; ++d) {
      const PsdEstimate p =
          WelchPsd(std::span<const double>(out.body_force[d].data() + i0, i1 - i0), seg);
      if (sum.empty()) sum.assign(p.psd.size(), 0.0);
      for (size_t b = 0; b < p.psd.size(); ++b) {
        if (p.frequency_hz[b] < s.band_lo_hz || p.frequency_hz[b] > s.band_hi_hz) continue;
        sum[b] += p.psd[b];
        if (sum[b] > best) best = sum[b], best_stage = k, best_bin = b;
      }
    }
  }
  const RodStageSpectra& st = out.stages[best_stage];
  const size_t i0 = static_cast<size_t>(std::round(st.t0 / dt)),
               i1 = static_cast<size_t>(std::round(st.t1 / dt));
  auto span = [&](const std::vector<double>& x) {
    return std::span<const double>(x.data() + i0, i1 - i0);
  };
  double best_dir = -1;
  for (int d = 0; d < 3; ++d) {
    const PsdEstimate p = WelchPsd(span(out.body_force[d]), seg);
    if (p.psd[best_bin] > best_dir) best_dir = p.psd[best_bin], out.ods_direction = d;
  }
  out.ods_stage = st.stage;
  const RodModel display = BuildRodModel(s.rod, {0, 0, 0, 0, 0, 0}, true);
  std::vector<int> row_of(built.model.dof_names.size(), -1);
  for (size_t i = 0; i < th.free.size(); ++i)
    row_of[static_cast<size_t>(th.free[i])] = static_cast<int>(i);
  const int rod_dofs = static_cast<int>(built.rod_shapes.rows());
  const std::vector<double>& ref = out.body_force[out.ods_direction];
  for (size_t i = 0; i < display.dof_names.size(); ++i) {
    const int dof = static_cast<int>(i);
    std::vector<double> history;
    if (dof < rod_dofs) {
      Eigen::RowVectorXd h = Eigen::RowVectorXd::Zero(th.displacement.cols());
      for (int q = 0; q < built.rod_modes; ++q)
        h += built.rod_shapes(dof, q) * th.displacement.row(row_of[static_cast<size_t>(kRod + q)]);
      history = Resample(th.time, h, grid);
    } else if (dof < display.pin_dof[1]) {  // pin 1, bolted to the frame at pin1
      Eigen::VectorXd c = Eigen::VectorXd::Zero(6);
      RigidRow(c, 0, s.vehicle.pin1, Eigen::Vector3d::Zero(), dof - display.pin_dof[0], 1);
      history.assign(grid.size(), 0.0);
      for (int d = 0; d < 6; ++d)
        for (size_t t = 0; t < grid.size(); ++t) history[t] += c(d) * out.frame[d][t];
    } else {
      const int d = dof - display.pin_dof[1];
      history = Resample(th.time, th.displacement.row(row_of[static_cast<size_t>(kPin + d)]), grid);
    }
    const CrossSpectra x = WelchCrossSpectra(span(ref), span(history), seg);
    out.ods_frequency_hz = x.frequency_hz[best_bin];
    out.ods.push_back(x.sxx[best_bin] > 0 ? x.sxy[best_bin] / std::sqrt(x.sxx[best_bin])
                                          : std::complex<double>(0, 0));
  }
}

}  // namespace

namespace {

// The longitudinal load, ramped by half cosines over `transition` at each stage start, sampled
// every millisecond (the spline through it is then the smooth ramp itself).
TimeFunctionPtr LoadHistory(const RodTimeSettings& s, const std::vector<double>& stage_start,
                            double end) {
  std::vector<double> ft, fv;
  const int nf = static_cast<int>(std::ceil(end / 1e-3)) + 1;
  for (int i = 0; i < nf; ++i) {
    const double ti = std::min(end, i * 1e-3);
    double f = 0;  // from rest, unloaded
    for (size_t k = 0; k < s.stages.size(); ++k) {
      const double x = std::clamp((ti - stage_start[k]) / s.transition, 0.0, 1.0);
      const double before = k == 0 ? 0.0 : s.stages[k - 1].longitudinal_force;
      f += (s.stages[k].longitudinal_force - before) * (0.5 - 0.5 * std::cos(kPi * x));
    }
    if (!ft.empty() && ti <= ft.back()) break;
    ft.push_back(ti);
    fv.push_back(f);
  }
  return std::make_shared<SampledFunction>(ft, fv, s.where);
}

// One direction of one path into the car body: the force on it and its velocity there.
struct Channel {
  std::string group;
  std::vector<double> force, velocity;
};

// Every path's channels (the rod's six through the centre pin first), on the uniform grid.
std::vector<Channel> PathChannels(const RodTimeSettings& s, const RodVehicleModel& built,
                                  const TimeHistory& th, const std::vector<double>& grid) {
  const RodVehicle& v = s.vehicle;
  const int n = static_cast<int>(built.model.dof_names.size());
  auto body_velocity = [&](const Eigen::Vector3d& p, int d) {
    Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
    RigidRow(c, kBody, p, v.body_cg, d, 1);
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(th.velocity.cols());
    for (size_t i = 0; i < th.free.size(); ++i)
      if (c(th.free[i]) != 0) row += c(th.free[i]) * th.velocity.row(static_cast<Eigen::Index>(i));
    return Resample(th.time, row, grid);
  };
  std::vector<Channel> channels;
  for (int d = 0; d < 6; ++d) {
    channels.push_back({"traction rod", Resample(th.time, th.element_force.row(12 + d), grid),
                        body_velocity(built.pin2, d)});
  }
  int e = 18;
  for (const RodSecondaryPath& p : v.paths) {
    for (const RodPathComponent& k : p.components) {
      if (!p.group.empty()) {
        channels.push_back({p.group, Resample(th.time, th.element_force.row(e), grid),
                            body_velocity(p.body_point, k.direction)});
      }
      ++e;
    }
  }
  return channels;
}

// Per stage, over its settled part: the rod's transmissibility and each path family's power
// into the car body per 1/12-octave band.
RodStageSpectra StageSpectra(const RodTimeSettings& s, const RodTimeResult& out, size_t k,
                             const std::vector<Channel>& channels) {
  const double dt = s.time_step;
  SegmentSettings seg;
  seg.sample_rate_hz = 1 / dt;
  seg.segment_length = static_cast<std::size_t>(s.segment_length);
  seg.overlap = 0.5;
  seg.where = s.where;
  RodStageSpectra r;
  r.stage = s.stages[k].name;
  r.t0 = out.stage_start[k] + s.settle;
  r.t1 = out.stage_start[k] + s.stages[k].duration;
  const size_t i0 = static_cast<size_t>(std::round(r.t0 / dt)),
               i1 = static_cast<size_t>(std::round(r.t1 / dt));
  auto span = [&](const std::vector<double>& x) {
    return std::span<const double>(x.data() + i0, i1 - i0);
  };
  for (int d = 0; d < 3; ++d) {
    const TransferEstimate te =
        EstimateTransfer(span(out.bogie_force[d]), span(out.body_force[d]), seg);
    if (r.frequency_hz.empty()) r.frequency_hz = te.frequency_hz;
    for (const auto& x : te.h1) r.transmissibility[d].push_back(std::abs(x));
    r.coherence[d] = te.coherence;
  }
  for (const Channel& c : channels)
    if (std::find(r.groups.begin(), r.groups.end(), c.group) == r.groups.end())
      r.groups.push_back(c.group);
  r.band_power.assign(r.groups.size(), {});
  for (size_t g = 0; g < r.groups.size(); ++g) {
    std::vector<PathDirection> dirs;
    for (const Channel& c : channels)
      if (c.group == r.groups[g]) dirs.push_back({span(c.force), span(c.velocity)});
    const PathBandPowers bp = BandPowersFromDensity(PathPowerDensity(dirs, seg), 12,
                                                    FrequencyRange{s.band_lo_hz, s.band_hi_hz});
    r.band_power[g] = bp.power_w;
    if (r.band_centre_hz.empty())
      for (const Band& b : bp.bands) r.band_centre_hz.push_back(b.midband_hz);
  }
  return r;
}

}  // namespace

RodTimeResult RunTractionRodTime(const RodTimeSettings& s) {
  RodVehicleModel built = BuildRodVehicle(s);
  TimeDomainModel& m = built.model;
  RodTimeResult out;
  double t = 0;
  for (const RodStage& st : s.stages) {
    out.stage_start.push_back(t);
    t += st.duration;
  }
  const double end = t, dt = s.time_step;
  const int samples = static_cast<int>(std::round(end / dt)) + 1;
  out.frame = FrameSamples(s, out.stage_start, samples, dt);
  out.time.resize(static_cast<size_t>(samples));
  for (int i = 0; i < samples; ++i) out.time[static_cast<size_t>(i)] = i * dt;
  for (int d = 0; d < 6; ++d) {
    if (d == 0 || d == 3) continue;  // no longitudinal or roll input
    m.motions.push_back(
        {kFrame + d, std::make_shared<SampledFunction>(out.time, out.frame[d], s.where)});
  }
  m.forces.push_back({kBody, LoadHistory(s, out.stage_start, end)});
  HhtSettings h;
  h.where = s.where;
  h.alpha = s.hht_alpha;
  h.step = dt;
  h.end_time = end;
  h.residual_tolerance = 1e-8;
  const TimeHistory th = IntegrateHht(m, h);
  out.rod_modes = built.rod_modes;
  out.steps = th.steps;
  out.newton_iterations = th.newton_iterations;
  out.rejected_steps = th.rejected_steps;
  out.sample_rate_hz = 1 / dt;
  for (int d = 0; d < 3; ++d) {
    out.bogie_force[d] = Resample(th.time, th.element_force.row(d), out.time);
    out.body_force[d] = Resample(th.time, th.element_force.row(12 + d), out.time);
  }
  const std::vector<Channel> channels = PathChannels(s, built, th, out.time);
  for (size_t k = 0; k < s.stages.size(); ++k)
    out.stages.push_back(StageSpectra(s, out, k, channels));
  OperatingShape(s, built, th, out.time, out);
  return out;
}

}  // namespace nvh
