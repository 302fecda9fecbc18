#include "analysis/quarter_vehicle.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>

#include "analysis/frequency_grid.h"
#include "core/constants.h"
#include "core/error.h"
#include "model/force_law.h"
#include "model/lumped_model.h"
#include "model/time_function.h"
#include "solve/lumped_modes.h"
#include "solve/lumped_time_model.h"
#include "solve/random_response.h"
#include "solve/time_integration.h"

namespace nvh {
namespace {

void Check(const QuarterVehicleSettings& s) {
  auto fail = [&](const std::string& what) { throw InputError(s.where, what); };
  if (!(s.bogie_mass > 0) || !(s.body_mass > 0)) fail("the masses must be > 0 kg");
  if (!(s.primary_stiffness > 0) || !(s.secondary_stiffness > 0))
    fail("the suspension stiffnesses must be > 0 N/m");
  if (!(s.primary_damping >= 0) || !(s.secondary_damping >= 0))
    fail("the damping coefficients must be >= 0 N s/m");
  if (!(s.f_lo_hz > 0) || !(s.f_hi_hz > s.f_lo_hz) || s.frequency_points < 2)
    fail("expected 0 < f_lo < f_hi and at least 2 frequency points");
  if (!(s.speed_lo > 0) || !(s.speed_hi > s.speed_lo) || !(s.wavelength_lo > 0) ||
      !(s.wavelength_hi > s.wavelength_lo) || s.speed_points < 2 || s.wavelength_points < 2)
    fail("expected positive, increasing speed and wavelength ranges of >= 2 points each");
  if (!(s.case_speed > 0) || !(s.case_wavelength > 0) || !(s.case_amplitude > 0))
    fail("the operating case needs a speed, a wavelength and an amplitude > 0");
  for (double g : s.step_gammas)
    if (!(g > 0)) fail("every rounded-step gamma must be > 0");
  if (!(s.primary_alpha >= 0) || !(s.secondary_alpha >= 0))
    fail("the cubic coefficients alpha must be >= 0 1/m^2 (hardening springs)");
  if (!s.step_gammas.empty() &&
      (!(s.step_amplitude > 0) || !(s.step_duration > 0) || !(s.time_step > 0) ||
       s.time_step > s.step_duration || !(s.gravity > 0)))
    fail(
        "the step response needs an amplitude, a duration, a time step (<= the duration) and "
        "gravity > 0");
}

// Track (enforced), bogie and body, as a general lumped model: the exact response comes from the
// same solvers as every other lumped analysis. `laws` (primary, secondary; null: linear) are the
// springs' time-domain laws.
LumpedModel BuildModel(const QuarterVehicleSettings& s, const ForceLawPtr laws[2]) {
  LumpedModel m;
  m.where = s.where;
  m.dofs = {{"track", DofKind::kTranslation, 0.0},
            {"bogie", DofKind::kTranslation, s.bogie_mass},
            {"body", DofKind::kTranslation, s.body_mass}};
  LumpedSpring primary;
  primary.name = "primary";
  primary.a.dof = "bogie";
  primary.b.dof = "track";
  primary.stiffness = s.primary_stiffness;
  primary.damping = s.primary_damping;
  primary.law = laws[0];
  LumpedSpring secondary = primary;
  secondary.name = "secondary";
  secondary.a.dof = "body";
  secondary.b.dof = "bogie";
  secondary.stiffness = s.secondary_stiffness;
  secondary.damping = s.secondary_damping;
  secondary.law = laws[1];
  m.springs = {primary, secondary};
  m.excitations = {{"track", "track", ExcitationKind::kDisplacement}};
  return m;
}

AssembledLumped Assemble(const QuarterVehicleSettings& s) {
  const ForceLawPtr linear[2] = {nullptr, nullptr};
  return AssembleLumped(BuildModel(s, linear));
}

// The free DOFs are bogie, body in that order (AssembledLumped::free is ascending).
std::vector<QuarterVehicleMode> Modes(const AssembledLumped& a) {
  const RealModes real = SolveRealModes(a);
  const DampedModes damped = SolveDampedModes(a);
  const int bogie = a.FreeIndex("bogie"), body = a.FreeIndex("body");
  std::vector<QuarterVehicleMode> modes(2);
  for (int n = 0; n < 2; ++n) {
    QuarterVehicleMode& m = modes[n];
    m.frequency_hz = real.frequency_hz(n);
    m.mode_ratio = real.shapes(bogie, n) / real.shapes(body, n);
    m.damped_frequency_hz = damped.damped_frequency_hz(n);
    m.damping_ratio = damped.damping_ratio(n);
    m.undamped_frequency_hz = damped.undamped_frequency_hz(n);
  }
  return modes;
}

std::vector<double> LinearGrid(double lo, double hi, int n) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = lo + (hi - lo) * i / (n - 1);
  return v;
}

// X / Y of bogie and body at f for a unit track displacement.
Eigen::VectorXcd Response(const AssembledLumped& a, double f) {
  return LumpedDirectResponse(a, Eigen::VectorXcd::Ones(1), kTwoPi * f);
}

// Lag = -arg(X/Y), unwrapped along the curve from its first value (near 0 below resonance).
void ExactCurves(const AssembledLumped& a, const std::vector<double>& f, Transmissibility out[2]) {
  const int idx[2] = {a.FreeIndex("bogie"), a.FreeIndex("body")};
  for (int k = 0; k < 2; ++k) {
    out[k].magnitude.clear();
    out[k].lag_rad.clear();
  }
  for (double fi : f) {
    const Eigen::VectorXcd x = Response(a, fi);
    for (int k = 0; k < 2; ++k) {
      const double lag = -std::arg(x(idx[k]));
      double unwrapped = lag;
      if (!out[k].lag_rad.empty()) {
        const double prev = out[k].lag_rad.back();
        unwrapped = prev + std::remainder(lag - prev, kTwoPi);
      }
      out[k].magnitude.push_back(std::abs(x(idx[k])));
      out[k].lag_rad.push_back(unwrapped);
    }
  }
}

StageTransmissibility StageCurve(const std::vector<double>& f, double f_n1, double zeta) {
  StageTransmissibility s;
  s.damping_ratio = zeta;
  for (double fi : f) {
    const double r = fi / f_n1;
    s.curve.magnitude.push_back(StageRatio(r, zeta));
    s.curve.lag_rad.push_back(StageLag(r, zeta));
    s.printed_phase_rad.push_back(StagePrintedPhase(r, zeta));
  }
  return s;
}

OperatingCase Case(const QuarterVehicleSettings& s, const AssembledLumped& a,
                   const QuarterVehicleResult& r) {
  OperatingCase c;
  c.speed = s.case_speed;
  c.wavelength = s.case_wavelength;
  c.amplitude = s.case_amplitude;
  c.frequency_hz = c.speed / c.wavelength;
  c.frequency_ratio = c.frequency_hz / r.modes[0].frequency_hz;
  const Eigen::VectorXcd x = Response(a, c.frequency_hz);
  const int idx[2] = {a.FreeIndex("bogie"), a.FreeIndex("body")};
  for (int k = 0; k < 2; ++k) {
    const double zeta = r.stage_damping_ratio[k];
    c.stage_ratio[k] = StageRatio(c.frequency_ratio, zeta);
    c.stage_printed_phase_rad[k] = StagePrintedPhase(c.frequency_ratio, zeta);
    c.stage_lag_rad[k] = StageLag(c.frequency_ratio, zeta);
    c.stage_amplitude[k] = c.stage_ratio[k] * c.amplitude;
    c.exact_ratio[k] = std::abs(x(idx[k]));
    // The true lag at this frequency, continued from the curve (a lag past pi stays past pi).
    const double lag = -std::arg(x(idx[k]));
    const std::vector<double>& curve = r.exact[k].lag_rad;
    const std::vector<double>& f = r.frequency_hz;
    size_t j = 0;
    while (j + 1 < f.size() && f[j + 1] <= c.frequency_hz) ++j;
    c.exact_lag_rad[k] = curve[j] + std::remainder(lag - curve[j], kTwoPi);
    c.exact_amplitude[k] = c.exact_ratio[k] * c.amplitude;
  }
  return c;
}

// Statics of a preloaded cubic spring whose tangent at the static load is k_t: k0 (1 + 3 alpha
// delta^2) = k_t and k0 delta (1 + alpha delta^2) = W. With d = W / k_t the root of
// delta (1 + alpha delta^2) = d (1 + 3 alpha delta^2) lies in [d, 3d] (the left side minus the
// right is -2 alpha d^3 at d and 2 d at 3d): bisection.
PreloadedSpring Preload(double tangent, double alpha, double load) {
  PreloadedSpring p;
  p.static_load = load;
  p.tangent_stiffness = tangent;
  p.alpha = alpha;
  const double d = load / tangent;
  auto g = [&](double x) { return x * (1 + alpha * x * x) - d * (1 + 3 * alpha * x * x); };
  double lo = d, hi = 3 * d;
  if (alpha > 0) {
    for (int i = 0; i < 200 && hi - lo > 1e-15 * d; ++i) {
      const double mid = (lo + hi) / 2;
      (g(mid) < 0 ? lo : hi) = mid;
    }
  }
  p.static_deflection = alpha > 0 ? (lo + hi) / 2 : d;
  p.law_stiffness = tangent / (1 + 3 * alpha * p.static_deflection * p.static_deflection);
  return p;
}

// The spring's tension for an extension x from the static state (stretch = u_upper - u_lower):
// F(delta) - F(delta - x) = k_t x - 3 alpha k0 delta x^2 + alpha k0 x^3.
ForceLawPtr TensionLaw(const PreloadedSpring& p, const std::string& where) {
  const double k0 = p.law_stiffness, dl = p.static_deflection;
  return std::make_shared<PolynomialLaw>(
      std::array<double, 4>{0.0, p.tangent_stiffness, -3 * p.alpha * k0 * dl, p.alpha * k0}, where);
}

StepRun Integrate(const QuarterVehicleSettings& s, const AssembledLumped& a, double omega,
                  double gamma) {
  const TimeFunctionPtr y =
      std::make_shared<RoundedStep>(s.step_amplitude, omega, gamma, 0.0, s.where);
  const TimeDomainModel model = BuildLumpedTimeModel(a, s.where, {{"track", y}});
  HhtSettings h;
  h.where = s.where;
  h.alpha = s.hht_alpha;
  h.step = s.time_step;
  h.end_time = s.step_duration;
  const TimeHistory th = IntegrateHht(model, h);
  StepRun r;
  r.time = th.time;
  const int rows[2] = {a.FreeIndex("bogie"), a.FreeIndex("body")};
  for (size_t i = 0; i < th.time.size(); ++i) {
    const Eigen::Index c = static_cast<Eigen::Index>(i);
    r.track.push_back(y->At(th.time[i]).value);
    r.bogie.push_back(th.displacement(rows[0], c));
    r.body.push_back(th.displacement(rows[1], c));
    for (int k = 0; k < 2; ++k) {
      const double x = std::abs(th.displacement(rows[k], c));
      if (x > r.peak[k]) {
        r.peak[k] = x;
        r.peak_time[k] = th.time[i];
      }
    }
  }
  r.steps = th.steps;
  r.newton_iterations = th.newton_iterations;
  r.rejected_steps = th.rejected_steps;
  return r;
}

void StepResponses(const QuarterVehicleSettings& s, QuarterVehicleResult& r) {
  if (s.step_gammas.empty()) return;
  r.step_reference_rad_per_s = 2 * std::numbers::pi * r.modes[0].frequency_hz;
  r.preload[0] =
      Preload(s.primary_stiffness, s.primary_alpha, (s.bogie_mass + s.body_mass) * s.gravity);
  r.preload[1] = Preload(s.secondary_stiffness, s.secondary_alpha, s.body_mass * s.gravity);
  const ForceLawPtr laws[2] = {TensionLaw(r.preload[0], s.where + ": primary"),
                               TensionLaw(r.preload[1], s.where + ": secondary")};
  const AssembledLumped linear = Assemble(s);
  const AssembledLumped cubic = AssembleLumped(BuildModel(s, laws));
  for (double gamma : s.step_gammas) {
    StepCase c;
    c.gamma = gamma;
    c.linear = Integrate(s, linear, r.step_reference_rad_per_s, gamma);
    c.nonlinear = Integrate(s, cubic, r.step_reference_rad_per_s, gamma);
    r.steps.push_back(std::move(c));
  }
}

// |H|^2 of bogie and body to the track at each line, the input PSD, and what they give.
RideResponse RideOver(const QuarterVehicleSettings& s, const AssembledLumped& a) {
  const QuarterVehicleRide& ride = *s.ride;
  ValidateIrregularity(ride.irregularity);
  if (!(ride.speed > 0) || !(ride.f_lo_hz > 0) || !(ride.f_hi_hz > ride.f_lo_hz) ||
      ride.frequency_points < 2)
    throw InputError(s.where, "the ride needs a speed > 0 and a band 0 < f_lo < f_hi");
  RideResponse r;
  r.speed = ride.speed;
  r.frequency_hz = LogSpacedLines(ride.f_lo_hz, ride.f_hi_hz, ride.frequency_points);
  const int rows[2] = {a.FreeIndex("bogie"), a.FreeIndex("body")};
  for (double f : r.frequency_hz) {
    const double g = TemporalPsd(ride.irregularity, ride.speed, f);
    const Eigen::VectorXcd x = Response(a, f);
    Eigen::MatrixXcd h(2, 1);
    h << x(rows[0]), x(rows[1]);
    const Eigen::MatrixXcd sy = ResponseSpectra(h, Eigen::MatrixXcd::Constant(1, 1, g));
    const double w4 = std::pow(kTwoPi * f, 4);
    r.input_psd.push_back(g);
    for (int k = 0; k < 2; ++k) {
      r.displacement_psd[k].push_back(sy(k, k).real());
      r.acceleration_psd[k].push_back(w4 * sy(k, k).real());
    }
  }
  r.input_rms = std::sqrt(MeanSquare(r.frequency_hz, r.input_psd));
  for (int k = 0; k < 2; ++k) {
    r.rms_displacement[k] = std::sqrt(MeanSquare(r.frequency_hz, r.displacement_psd[k]));
    r.rms_acceleration[k] = std::sqrt(MeanSquare(r.frequency_hz, r.acceleration_psd[k]));
    const auto& p = r.acceleration_psd[k];
    r.peak_frequency_hz[k] =
        r.frequency_hz[static_cast<size_t>(std::max_element(p.begin(), p.end()) - p.begin())];
  }
  return r;
}

}  // namespace

double StageRatio(double r, double zeta) {
  const double d = 2 * zeta * r;
  return std::sqrt(1 + d * d) / std::sqrt((1 - r * r) * (1 - r * r) + d * d);
}

double StagePrintedPhase(double r, double zeta) {
  return std::atan(-2 * zeta * r * r * r / (1 - (1 - 4 * zeta * zeta) * r * r));
}

double StageLag(double r, double zeta) {
  return std::atan2(2 * zeta * r * r * r, 1 - (1 - 4 * zeta * zeta) * r * r);
}

QuarterVehicleResult RunQuarterVehicle(const QuarterVehicleSettings& s) {
  Check(s);
  const AssembledLumped a = Assemble(s);
  QuarterVehicleResult r;
  const double k[2] = {s.primary_stiffness, s.secondary_stiffness};
  const double m[2] = {s.bogie_mass, s.body_mass};
  const double c[2] = {s.primary_damping, s.secondary_damping};
  for (int i = 0; i < 2; ++i) {
    r.stage_natural_frequency_hz[i] = std::sqrt(k[i] / m[i]) / kTwoPi;
    r.stage_damping_ratio[i] = c[i] / (2 * std::sqrt(k[i] * m[i]));
  }
  r.modes = Modes(a);
  r.frequency_hz = LogSpacedLines(s.f_lo_hz, s.f_hi_hz, s.frequency_points);
  ExactCurves(a, r.frequency_hz, r.exact);
  for (int i = 0; i < 2; ++i)
    r.stage[i] = StageCurve(r.frequency_hz, r.modes[0].frequency_hz, r.stage_damping_ratio[i]);
  r.map_speed = LinearGrid(s.speed_lo, s.speed_hi, s.speed_points);
  r.map_wavelength = LinearGrid(s.wavelength_lo, s.wavelength_hi, s.wavelength_points);
  const int body = a.FreeIndex("body");
  for (double v : r.map_speed) {
    std::vector<double> row;
    for (double wl : r.map_wavelength) row.push_back(std::abs(Response(a, v / wl)(body)));
    r.map_body_ratio.push_back(std::move(row));
  }
  r.operating_case = Case(s, a, r);
  StepResponses(s, r);
  if (s.ride) r.ride = RideOver(s, a);
  return r;
}

}  // namespace nvh
