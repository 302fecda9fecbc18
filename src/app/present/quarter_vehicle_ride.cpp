#include "app/present/quarter_vehicle_ride.h"

#include <cmath>

#include "acoustics/levels.h"
#include "core/format.h"
#include "render/chart_builders.h"

namespace nvh {
namespace {

std::vector<double> Scaled(const std::vector<double>& v, double factor) {
  std::vector<double> out;
  for (double x : v) out.push_back(factor * x);
  return out;
}

// 10 lg(psd / ref^2): a PSD level in dB re ref^2/Hz; -inf (a gap) where the PSD is zero.
std::vector<double> PsdLevel(const std::vector<double>& psd, double ref) {
  std::vector<double> out;
  for (double p : psd) out.push_back(p > 0 ? 10 * std::log10(p / (ref * ref)) : NAN);
  return out;
}

const char* UnitName(SpatialFrequencyUnit u) {
  return u == SpatialFrequencyUnit::kCyclesPerMetre ? "cycles_per_m" : "rad_per_m";
}

ReportTable RideTable(const QuarterVehicleSettings& s, const RideResponse& r) {
  const IrregularityPsd& p = s.ride->irregularity;
  ReportTable t{"Quarter vehicle '" + s.name + "': ride at " + Fmt(3.6 * r.speed, "%.0f") +
                    " km/h over " + p.where + ", " + Fmt(s.ride->f_lo_hz) + "-" +
                    Fmt(s.ride->f_hi_hz) + " Hz (input rms " + Fmt(1e3 * r.input_rms, "%.2f") +
                    " mm)",
                {"mass", "rms displacement (mm)", "rms acceleration (m/s²)", "rms acceleration (g)",
                 "acceleration PSD peak at (Hz)"},
                {}};
  for (int k = 0; k < 2; ++k)
    t.rows.push_back({kQuarterVehicleMasses[k], Fmt(1e3 * r.rms_displacement[k], "%.3f"),
                      Fmt(r.rms_acceleration[k], "%.4f"),
                      Fmt(r.rms_acceleration[k] / kGravity, "%.5f"),
                      Fmt(r.peak_frequency_hz[k], "%.2f")});
  return t;
}

LineChart AccelerationChart(const RideResponse& r) {
  LineChart c;
  c.title = "Quarter vehicle: acceleration PSD on the random track";
  c.y.label = "Acceleration PSD level (dB re (1e-6 m/s²)²/Hz)";
  for (int k = 0; k < 2; ++k)
    c.series.push_back(MakeLineSeries(kQuarterVehicleMasses[k], r.frequency_hz,
                                      PsdLevel(r.acceleration_psd[k], kAccelRef)));
  return c;
}

LineChart InputChart(const RideResponse& r) {
  LineChart c;
  c.title = "Quarter vehicle: track displacement PSD at the ride speed";
  c.y.label = "Displacement PSD level (dB re (1 µm)²/Hz)";
  c.series.push_back(
      MakeLineSeries("track G(f)", r.frequency_hz, PsdLevel(r.input_psd, kDisplacementRef)));
  return c;
}

}  // namespace

ResultValue QuarterVehicleRideJson(const QuarterVehicleSettings& s, const RideResponse& r) {
  const IrregularityPsd& p = s.ride->irregularity;
  ResultValue j = ResultValue::Object();
  j["speed_m_per_s"] = r.speed;
  j["irregularity"]["coefficient_m2"] = p.coefficient;
  j["irregularity"]["exponent"] = p.exponent;
  j["irregularity"]["spatial_unit"] = UnitName(p.unit);
  j["irregularity"]["wavelength_range_m"] = std::vector<double>{p.wavelength_min, p.wavelength_max};
  j["frequency_hz"] = r.frequency_hz;
  j["input_psd_m2_per_hz"] = r.input_psd;
  j["input_rms_m"] = r.input_rms;
  for (int k = 0; k < 2; ++k) {
    ResultValue& e = j[kQuarterVehicleMasses[k]];
    e["displacement_psd_m2_per_hz"] = r.displacement_psd[k];
    e["acceleration_psd_m2_per_s4_per_hz"] = r.acceleration_psd[k];
    e["acceleration_psd_g2_per_hz"] = Scaled(r.acceleration_psd[k], 1 / (kGravity * kGravity));
    e["rms_displacement_m"] = r.rms_displacement[k];
    e["rms_acceleration_m_per_s2"] = r.rms_acceleration[k];
    e["rms_acceleration_g"] = r.rms_acceleration[k] / kGravity;
    e["peak_frequency_hz"] = r.peak_frequency_hz[k];
  }
  return j;
}

void PresentQuarterVehicleRide(const QuarterVehicleSettings& s, const RideResponse& r,
                               AnalysisOutput& out) {
  const std::string stem = "quarter_vehicle_" + s.name;
  out.tables.push_back(RideTable(s, r));
  out.charts.push_back(MakeChartRequest(
      stem + "_ride_acceleration",
      "Quarter vehicle '" + s.name + "': one-sided acceleration PSD of bogie and body at " +
          Fmt(3.6 * r.speed, "%.0f") + " km/h over " + s.ride->irregularity.where +
          ", S_y = |H|² G(f) x (2 pi f)^4; in (m/s²)²/Hz and g²/Hz in results.json",
      AccelerationChart(r)));
  out.charts.push_back(MakeChartRequest(
      stem + "_ride_input",
      "Quarter vehicle '" + s.name + "': the track displacement PSD G(f) = S(f / v) / v at " +
          Fmt(3.6 * r.speed, "%.0f") + " km/h (one-sided; zero outside the wavelength range)",
      InputChart(r)));
}

}  // namespace nvh
