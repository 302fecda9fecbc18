#include "app/present/quarter_vehicle_step.h"

#include <algorithm>

#include "core/format.h"
#include "render/chart_builders.h"

namespace nvh {
namespace {

ReportTable StepTable(const QuarterVehicleSettings& s, const QuarterVehicleResult& r) {
  ReportTable t{"Quarter vehicle '" + s.name + "': response to a " + Fmt(1e3 * s.step_amplitude) +
                    " mm rounded step (eq. 18, tau = w_n1 t), linear and with preloaded cubic "
                    "springs (alpha " +
                    Fmt(s.primary_alpha) + " and " + Fmt(s.secondary_alpha) + " 1/m^2, assumed)",
                {"gamma", "model", "bogie peak (mm)", "at (s)", "body peak (mm)", "at (s)", "steps",
                 "Newton iterations", "rejected steps"},
                {}};
  for (const StepCase& c : r.steps) {
    for (bool nl : {false, true}) {
      const StepRun& run = nl ? c.nonlinear : c.linear;
      t.rows.push_back({Fmt(c.gamma), nl ? "cubic" : "linear", Fmt(1e3 * run.peak[0], "%.3f"),
                        Fmt(run.peak_time[0], "%.3f"), Fmt(1e3 * run.peak[1], "%.3f"),
                        Fmt(run.peak_time[1], "%.3f"), std::to_string(run.steps),
                        std::to_string(run.newton_iterations), std::to_string(run.rejected_steps)});
    }
  }
  return t;
}

std::vector<double> Millimetres(const std::vector<double>& m) {
  std::vector<double> out;
  for (double x : m) out.push_back(1e3 * x);
  return out;
}

LineChart StepChart(const StepCase& c) {
  LineChart chart;
  chart.title = "Quarter vehicle: rounded step, gamma = " + Fmt(c.gamma);
  chart.x = {"Time (s)", AxisScale::kLinear};
  chart.y.label = "Displacement from static equilibrium (mm)";
  LineSeries track = MakeLineSeries("track y", c.linear.time, Millimetres(c.linear.track));
  track.has_colour = true;
  track.colour = {0.45f, 0.45f, 0.45f, 1};
  track.width_px = 1.2f;
  chart.series.push_back(std::move(track));
  for (bool nl : {false, true}) {
    const StepRun& run = nl ? c.nonlinear : c.linear;
    const std::string m = nl ? ", cubic" : ", linear";
    LineSeries b = MakeLineSeries("bogie" + m, run.time, Millimetres(run.bogie));
    LineSeries d = MakeLineSeries("body" + m, run.time, Millimetres(run.body));
    b.width_px = d.width_px = nl ? 2.5f : 1.5f;
    chart.series.push_back(std::move(b));
    chart.series.push_back(std::move(d));
  }
  return chart;
}

ResultValue RunJson(const StepRun& run) {
  ResultValue j = ResultValue::Object();
  for (int k = 0; k < 2; ++k) {
    j[kQuarterVehicleMasses[k]]["peak_m"] = run.peak[k];
    j[kQuarterVehicleMasses[k]]["peak_time_s"] = run.peak_time[k];
  }
  j["final_bogie_m"] = run.bogie.back();
  j["final_body_m"] = run.body.back();
  j["steps"] = run.steps;
  j["newton_iterations"] = run.newton_iterations;
  j["rejected_steps"] = run.rejected_steps;
  return j;
}

// a(t) - b(t) at a's times, b interpolated linearly (the runs share their times unless one of
// them halved a step).
std::vector<double> Difference(const std::vector<double>& ta, const std::vector<double>& a,
                               const std::vector<double>& tb, const std::vector<double>& b) {
  std::vector<double> d;
  size_t j = 0;
  for (size_t i = 0; i < ta.size(); ++i) {
    while (j + 2 < tb.size() && tb[j + 1] < ta[i]) ++j;
    const double w = tb[j + 1] > tb[j] ? (ta[i] - tb[j]) / (tb[j + 1] - tb[j]) : 0.0;
    d.push_back(a[i] - (b[j] + std::clamp(w, 0.0, 1.0) * (b[j + 1] - b[j])));
  }
  return d;
}

// The cubic springs' effect: nonlinear minus linear, per gamma, bogie and body.
LineChart DifferenceChart(const QuarterVehicleResult& r) {
  LineChart chart;
  chart.title = "Quarter vehicle: cubic minus linear response";
  chart.x = {"Time (s)", AxisScale::kLinear};
  chart.y.label = "Displacement difference (mm)";
  for (const StepCase& c : r.steps) {
    const StepRun &nl = c.nonlinear, &li = c.linear;
    chart.series.push_back(
        MakeLineSeries("bogie, gamma " + Fmt(c.gamma), nl.time,
                       Millimetres(Difference(nl.time, nl.bogie, li.time, li.bogie))));
    chart.series.push_back(
        MakeLineSeries("body, gamma " + Fmt(c.gamma), nl.time,
                       Millimetres(Difference(nl.time, nl.body, li.time, li.body))));
  }
  return chart;
}

}  // namespace

ResultValue QuarterVehicleStepJson(const QuarterVehicleSettings& s, const QuarterVehicleResult& r) {
  ResultValue j = ResultValue::Object();
  j["amplitude_m"] = s.step_amplitude;
  j["reference_rad_per_s"] = r.step_reference_rad_per_s;
  j["time_step_s"] = s.time_step;
  j["hht_alpha"] = s.hht_alpha;
  for (int k = 0; k < 2; ++k) {
    const PreloadedSpring& p = r.preload[k];
    ResultValue& e = j["preload"][k == 0 ? "primary" : "secondary"];
    e["static_load_n"] = p.static_load;
    e["tangent_stiffness_n_per_m"] = p.tangent_stiffness;
    e["alpha_per_m2"] = p.alpha;
    e["law_stiffness_n_per_m"] = p.law_stiffness;
    e["static_deflection_m"] = p.static_deflection;
  }
  ResultValue& cases = j["cases"];
  cases = ResultValue::Array();
  for (const StepCase& c : r.steps) {
    ResultValue& e = cases.Push(ResultValue::Object());
    e["gamma"] = c.gamma;
    e["linear"] = RunJson(c.linear);
    e["nonlinear"] = RunJson(c.nonlinear);
  }
  return j;
}

void PresentQuarterVehicleSteps(const QuarterVehicleSettings& s, const QuarterVehicleResult& r,
                                AnalysisOutput& out) {
  const std::string stem = "quarter_vehicle_" + s.name;
  out.tables.push_back(StepTable(s, r));
  for (const StepCase& c : r.steps) {
    out.charts.push_back(MakeChartRequest(
        stem + "_step_gamma_" + Slug(Fmt(c.gamma)),
        "Quarter vehicle '" + s.name + "': bogie and body after a " + Fmt(1e3 * s.step_amplitude) +
            " mm rounded step of the track (eq. 18, gamma = " + Fmt(c.gamma) +
            ", tau = w_n1 t), linear springs against preloaded cubic springs (alpha assumed: "
            "the paper gives none); HHT-alpha, step " +
            Fmt(1e3 * s.time_step) + " ms",
        StepChart(c)));
  }
  out.charts.push_back(MakeChartRequest(
      stem + "_step_difference",
      "Quarter vehicle '" + s.name + "': what the preloaded cubic springs change, displacement " +
          "with cubic springs minus with linear ones, per rounded step",
      DifferenceChart(r)));
}

}  // namespace nvh
