// Scenario keys of analysis `quarter_vehicle` (docs/scenarios.md): name, bogie_mass, body_mass,
// the parallel springs and dampers of each suspension stage (arrays, summed), the frequency
// range, the speed x wavelength map, the operating case, the rounded-step response and the
// [analysis.ride] over a random track.
#include <numeric>

#include "app/analysis_rows.h"
#include "config/toml_reader.h"

namespace nvh {
namespace {

// An array of parallel elements: their sum. Each must be > 0.
double ParallelSum(TableReader& t, const std::string& key, const std::string& unit) {
  const std::vector<double> v = t.Numbers(key, unit);
  if (v.empty()) t.Fail(key, "expected at least one element (" + unit + ")");
  for (size_t i = 0; i < v.size(); ++i)
    if (!(v[i] > 0)) t.Fail(key, "element " + std::to_string(i) + " must be > 0 " + unit);
  return std::accumulate(v.begin(), v.end(), 0.0);
}

// [lo, hi] with 0 < lo < hi.
std::pair<double, double> PositiveRange(TableReader& t, const std::string& key,
                                        const std::string& unit, std::vector<double> def) {
  const std::vector<double> r = t.Numbers(key, unit, def);
  if (r.size() != 2 || !(r[0] > 0) || !(r[1] > r[0]))
    t.Fail(key, "expected [lo, hi] with 0 < lo < hi (" + unit + ")");
  return {r[0], r[1]};
}

// [analysis.ride]: the irregularity PSD, the speed and the band.
QuarterVehicleRide ParseRide(TableReader& t) {
  QuarterVehicleRide r;
  r.speed = t.Positive("speed_kmh", "km/h", 80) / 3.6;
  const std::string kind = t.Choice(
      "irregularity", {"indian_vertical", "indian_lateral", "power_law"}, "indian_vertical");
  if (kind == "power_law") {
    r.irregularity.coefficient = t.Positive("coefficient_m2", "m^2 per unit spatial frequency");
    r.irregularity.exponent = t.Number("exponent", -10, 10, "-");
    r.irregularity.unit = t.Choice("spatial_unit", {"cycles_per_m", "rad_per_m"}) == "rad_per_m"
                              ? SpatialFrequencyUnit::kRadiansPerMetre
                              : SpatialFrequencyUnit::kCyclesPerMetre;
  } else {
    r.irregularity =
        kind == "indian_vertical" ? IndianVerticalIrregularity() : IndianLateralIrregularity();
  }
  const auto [lambda_lo, lambda_hi] = PositiveRange(
      t, "wavelength_range_m", "m", {r.irregularity.wavelength_min, r.irregularity.wavelength_max});
  r.irregularity.wavelength_min = lambda_lo;
  r.irregularity.wavelength_max = lambda_hi;
  r.irregularity.where = t.Where("irregularity") + " (" + kind + ")";
  std::tie(r.f_lo_hz, r.f_hi_hz) = PositiveRange(t, "frequency_range_hz", "Hz", {0.1, 20});
  r.frequency_points = static_cast<int>(t.Integer("frequency_points", 2, 100000, 1000));
  t.Finish();
  ValidateIrregularity(r.irregularity);
  return r;
}

}  // namespace

QuarterVehicleSettings ParseQuarterVehicleKeys(TableReader& t, const KeyContext&) {
  QuarterVehicleSettings s;
  s.where = t.Where();
  s.name = t.String("name", "vertical");
  s.bogie_mass = t.Positive("bogie_mass", "kg");
  s.body_mass = t.Positive("body_mass", "kg");
  s.primary_stiffness = ParallelSum(t, "primary_springs", "N/m");
  s.secondary_stiffness = ParallelSum(t, "secondary_springs", "N/m");
  s.primary_damping = ParallelSum(t, "primary_dampers", "N s/m");
  s.secondary_damping = ParallelSum(t, "secondary_dampers", "N s/m");
  std::tie(s.f_lo_hz, s.f_hi_hz) = PositiveRange(t, "frequency_range_hz", "Hz", {0.1, 20});
  s.frequency_points = static_cast<int>(t.Integer("frequency_points", 2, 100000, 400));
  std::tie(s.speed_lo, s.speed_hi) = PositiveRange(t, "speed_range_m_per_s", "m/s", {5, 50});
  std::tie(s.wavelength_lo, s.wavelength_hi) = PositiveRange(t, "wavelength_range_m", "m", {1, 20});
  s.speed_points = static_cast<int>(t.Integer("speed_points", 2, 2000, 91));
  s.wavelength_points = static_cast<int>(t.Integer("wavelength_points", 2, 2000, 77));
  s.case_speed = t.Positive("case_speed_kmh", "km/h", 80) / 3.6;
  s.case_wavelength = t.Positive("case_wavelength_m", "m", 8);
  s.case_amplitude = t.Positive("case_amplitude_m", "m", 0.02);
  s.step_gammas = t.Numbers("step_gammas", "-", std::vector<double>{});
  for (size_t i = 0; i < s.step_gammas.size(); ++i)
    if (!(s.step_gammas[i] > 0))
      t.Fail("step_gammas", "element " + std::to_string(i) + " must be > 0");
  s.step_amplitude = t.Positive("step_amplitude_m", "m", 0.02);
  s.primary_alpha = t.Number("primary_alpha_per_m2", 0, 1e6, "1/m^2", 0);
  s.secondary_alpha = t.Number("secondary_alpha_per_m2", 0, 1e6, "1/m^2", 0);
  s.step_duration = t.Positive("step_duration_s", "s", 4);
  s.time_step = t.Positive("time_step_s", "s", 0.004);
  if (s.time_step > s.step_duration / 10)
    t.Fail("time_step_s", "expected at most a tenth of step_duration_s");
  s.hht_alpha = t.Number("hht_alpha", -1.0 / 3, 0, "-", 0);
  if (auto ride = t.Table("ride")) s.ride = ParseRide(*ride);
  return s;
}

}  // namespace nvh
