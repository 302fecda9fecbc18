// Analysis `quarter_vehicle` ([rail-suspension-2dof], docs/quarter_vehicle.md): the base-excited
// two-mass vertical model of a rail vehicle, bogie m1 on the primary suspension (k1, c1) over the
// track, body m2 on the secondary suspension (k2, c2) over the bogie.
//
// - Undamped natural frequencies and mode ratios q1/q2, damped modes (frequencies, damping
//   ratios) from the lumped-model solvers.
// - Displacement transmissibility X/Y of both masses against frequency, twice: the exact 2-DOF
//   response (solve/lumped_modes.h) and the paper's per-stage SDOF formula (eq. 12, r = w / w_n1,
//   each stage with its own zeta), with the formula's principal-value phase and the true lag.
// - Excitation from speed and wavelength, f = v / L: the body transmissibility over a speed x
//   wavelength map, the resonant speeds v_n = f_n L, and one named operating case.
// - The response to the rounded step of eq. 18, y = Y [1 - (1 + g tau) e^(-g tau)] with
//   tau = w_n1 t, in time (HHT-alpha, solve/time_integration.h): the linear model beside one with
//   preloaded cubic springs. Each spring's force in compression s is F(s) = k0 s + alpha k0 s^3;
//   the stage's given stiffness is read as its tangent at the static load (so the two models
//   agree for small motion), which fixes k0 and the static compression delta
//   (docs/quarter_vehicle.md).
// - The ride over a random track: the irregularity PSD (analysis/track_irregularity.h) passed at
//   a speed, the response PSDs S_y = |H|^2 G (solve/random_response.h), acceleration PSDs and
//   rms values over the analysis band.
// SI units throughout (kg, N/m, N s/m, m, m/s, rad).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/track_irregularity.h"

namespace nvh {

// The two masses, bogie first (names of the results.json sections and table rows).
inline constexpr const char* kQuarterVehicleMasses[2] = {"bogie", "body"};

// The ride over a random track: the irregularity passed at `speed`.
struct QuarterVehicleRide {
  IrregularityPsd irregularity;
  double speed = 80 / 3.6;             // m/s
  double f_lo_hz = 0.1, f_hi_hz = 20;  // the band of the PSDs and of the rms integrals
  int frequency_points = 1000;         // log-spaced
};

struct QuarterVehicleSettings {
  std::string where;
  std::string name = "vertical";
  double bogie_mass = 0;           // m1, kg
  double body_mass = 0;            // m2, kg
  double primary_stiffness = 0;    // k1, N/m (the parallel sum of the primary springs)
  double secondary_stiffness = 0;  // k2, N/m
  double primary_damping = 0;      // c1, N s/m
  double secondary_damping = 0;    // c2, N s/m
  double f_lo_hz = 0.1, f_hi_hz = 20;
  int frequency_points = 400;  // log-spaced
  // The speed x wavelength map of the excitation frequency f = v / L.
  double speed_lo = 5, speed_hi = 50;            // m/s
  double wavelength_lo = 1, wavelength_hi = 20;  // m
  int speed_points = 91, wavelength_points = 77;
  // The operating case: speed, track wavelength and irregularity amplitude Y.
  double case_speed = 80 / 3.6;  // m/s
  double case_wavelength = 8;    // m
  double case_amplitude = 0.02;  // m
  // The rounded-step response; no step cases when step_gammas is empty.
  std::vector<double> step_gammas;                // g of eq. 18, each > 0
  double step_amplitude = 0.02;                   // Y, m
  double primary_alpha = 0, secondary_alpha = 0;  // 1/m^2, >= 0 (hardening); 0: linear
  double step_duration = 4;                       // s
  double time_step = 0.004;                       // s, the integrator's nominal step
  double hht_alpha = 0;                           // in [-1/3, 0]
  double gravity = 9.81;                          // m/s^2, for the static loads
  // The ride over a random track; none without `ride`.
  std::optional<QuarterVehicleRide> ride;
};

struct QuarterVehicleMode {
  double frequency_hz = 0;  // undamped
  double mode_ratio = 0;    // q1 / q2 (bogie over body), mass-normalised shape
  double damped_frequency_hz = 0;
  double damping_ratio = 0;          // -Re s / |s| of the damped root
  double undamped_frequency_hz = 0;  // |s| / 2 pi of the damped root
};

// One transmissibility X / Y of one mass: magnitude and phase lag (positive: the mass lags the
// track), unwrapped from 0 at low frequency.
struct Transmissibility {
  std::vector<double> magnitude;
  std::vector<double> lag_rad;
};

// The paper's eq. 12 for one stage: |X/Y| of an SDOF on a moving base, its phase as printed
// (a principal value of the arctangent) and the true lag atan2 of the same terms.
struct StageTransmissibility {
  double damping_ratio = 0;  // zeta = c / (2 sqrt(k m)) of the stage
  Transmissibility curve;    // over frequency_hz, r = w / w_n1
  std::vector<double> printed_phase_rad;
};

struct OperatingCase {
  double speed = 0, wavelength = 0, amplitude = 0;  // m/s, m, m
  double frequency_hz = 0;                          // v / L
  double frequency_ratio = 0;                       // w / w_n1
  // Per stage (bogie, body): eq. 12's ratio, its printed phase, the true lag, X = ratio Y.
  double stage_ratio[2] = {0, 0}, stage_printed_phase_rad[2] = {0, 0}, stage_lag_rad[2] = {0, 0},
         stage_amplitude[2] = {0, 0};
  // The exact 2-DOF response (bogie, body).
  double exact_ratio[2] = {0, 0}, exact_lag_rad[2] = {0, 0}, exact_amplitude[2] = {0, 0};
};

// A preloaded cubic spring: statics and the law's coefficients.
struct PreloadedSpring {
  double static_load = 0;        // N: (m1 + m2) g on the primary, m2 g on the secondary
  double tangent_stiffness = 0;  // N/m, the stage's given stiffness: dF/ds at delta
  double alpha = 0;              // 1/m^2
  double law_stiffness = 0;      // k0, N/m: F(s) = k0 s + alpha k0 s^3
  double static_deflection = 0;  // delta, m: F(delta) = static load
};

// One time history: absolute displacements of bogie and body from static equilibrium, and the
// track, at the integrator's accepted steps.
struct StepRun {
  std::vector<double> time, track, bogie, body;  // s, m
  double peak[2] = {0, 0};                       // max |x| of bogie, body, m
  double peak_time[2] = {0, 0};                  // s
  int steps = 0, newton_iterations = 0, rejected_steps = 0;
};

struct StepCase {
  double gamma = 0;
  StepRun linear, nonlinear;
};

// Response PSDs (one-sided) of bogie and body to the track irregularity at the ride speed.
struct RideResponse {
  double speed = 0;  // m/s
  std::vector<double> frequency_hz;
  std::vector<double> input_psd;            // G(f), m^2/Hz
  std::vector<double> displacement_psd[2];  // bogie, body, m^2/Hz
  std::vector<double> acceleration_psd[2];  // (m/s^2)^2/Hz
  double input_rms = 0;                     // m, over the band
  double rms_displacement[2] = {0, 0};      // m
  double rms_acceleration[2] = {0, 0};      // m/s^2
  double peak_frequency_hz[2] = {0, 0};     // where each acceleration PSD is largest
};

struct QuarterVehicleResult {
  double stage_natural_frequency_hz[2] = {0, 0};  // sqrt(k1/m1), sqrt(k2/m2) over 2 pi
  double stage_damping_ratio[2] = {0, 0};         // c1 / 2 sqrt(k1 m1), c2 / 2 sqrt(k2 m2)
  std::vector<QuarterVehicleMode> modes;          // 2, ascending
  std::vector<double> frequency_hz;
  Transmissibility exact[2];       // bogie, body
  StageTransmissibility stage[2];  // eq. 12 with zeta1, zeta2
  // Map: body transmissibility |X2/Y| at f = v / L, [speed][wavelength].
  std::vector<double> map_speed, map_wavelength;
  std::vector<std::vector<double>> map_body_ratio;
  OperatingCase operating_case;
  // The rounded-step response (when settings.step_gammas is not empty).
  double step_reference_rad_per_s = 0;  // w_n1: tau = w_n1 t
  PreloadedSpring preload[2];           // primary, secondary
  std::vector<StepCase> steps;
  std::optional<RideResponse> ride;  // with settings.ride
};

// Throws InputError (naming settings.where) for non-positive masses or stiffnesses, negative
// damping or empty ranges.
QuarterVehicleResult RunQuarterVehicle(const QuarterVehicleSettings& settings);

// Eq. 12 of [rail-suspension-2dof] at frequency ratio r and damping ratio zeta: |X/Y| =
// sqrt(1 + (2 zeta r)^2) / sqrt((1 - r^2)^2 + (2 zeta r)^2); printed phase
// atan(-2 zeta r^3 / (1 - (1 - 4 zeta^2) r^2)); true lag atan2(2 zeta r^3, 1 - (1 - 4 zeta^2) r^2).
double StageRatio(double r, double zeta);
double StagePrintedPhase(double r, double zeta);
double StageLag(double r, double zeta);

}  // namespace nvh
