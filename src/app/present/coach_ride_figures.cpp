#include "app/present/coach_ride_figures.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include "acoustics/levels.h"
#include "core/format.h"
#include "mesh/tube.h"
#include "model/beam.h"
#include "render/chart_builders.h"

namespace nvh {
namespace {

// 10 lg(psd / g^2): dB re 1 g^2/Hz, a gap where the PSD is zero.
std::vector<double> GLevel(const std::vector<double>& psd) {
  std::vector<double> out;
  for (double p : psd) out.push_back(p > 0 ? 10 * std::log10(p / (kGravity * kGravity)) : NAN);
  return out;
}

LineChart PsdChart(const CoachRideSettings& s, const std::vector<double>& f,
                   const std::vector<CoachPointResponse>& points, bool vertical, bool single,
                   const std::string& what) {
  LineChart c;
  c.title = "Coach '" + s.name + "': " + what;
  c.y.label = "Acceleration PSD level (dB re 1 g²/Hz)";
  for (const CoachPointResponse& p : points) {
    const std::vector<double>& v = single     ? p.vertical_single_wheel_psd
                                   : vertical ? p.vertical_psd
                                              : p.lateral_psd;
    c.series.push_back(MakeLineSeries(p.point, f, GLevel(v)));
  }
  return c;
}

LineChart GuyanChart(const CoachRideSettings& s, const CoachRideResult& r) {
  LineChart c;
  c.title = "Coach '" + s.name + "': vertical PSD, full model against Guyan-reduced";
  c.y.label = "Acceleration PSD level (dB re 1 g²/Hz)";
  for (const CoachPointResponse& p : r.body) {
    if (p.point != s.body_points.front() && p.point != s.body_points[s.body_points.size() / 2])
      continue;
    c.series.push_back(MakeLineSeries(p.point + " full", r.frequency_hz, GLevel(p.vertical_psd)));
    c.series.push_back(
        MakeLineSeries(p.point + " Guyan", r.frequency_hz, GLevel(p.vertical_guyan_psd)));
  }
  return c;
}

// The largest vertical PSD at each body point against its position (the paper's Fig. 15).
LineChart AlongBodyChart(const CoachRideSettings& s, const CoachRideResult& r) {
  LineChart c;
  c.title = "Coach '" + s.name + "': peak vertical acceleration PSD along the body";
  c.x = {"Position along the body from the left (leading) end (m)", AxisScale::kLinear};
  c.y.label = "Peak acceleration PSD level (dB re 1 g²/Hz)";
  std::vector<double> x, all, single;
  for (const CoachPointResponse& p : r.body) {
    x.push_back(p.x);
    all.push_back(*std::max_element(p.vertical_psd.begin(), p.vertical_psd.end()));
    single.push_back(
        *std::max_element(p.vertical_single_wheel_psd.begin(), p.vertical_single_wheel_psd.end()));
  }
  c.series.push_back(MakeLineSeries("four lagged wheel inputs", x, GLevel(all)));
  c.series.push_back(MakeLineSeries("leading wheel only (the paper's case)", x, GLevel(single)));
  return c;
}

BarChart SensitivityBars(const CoachRideSettings& s, const CoachRideResult& r, int wheel) {
  BarChart c;
  c.title = "Coach '" + s.name + "': largest p d|alpha|/dp of |alpha(" + s.sensitivity_point +
            ", wheel " + std::to_string(wheel + 1) + ")|";
  c.x_label = "Design parameter";
  c.y.label = "max over the band of |p d|alpha|/dp| (m/N)";
  BarSeries bars{"analytic", {}, false, {}};
  for (const CoachSensitivity& x : r.sensitivities) {
    if (x.wheel != wheel || c.band_labels.size() >= 16) continue;
    c.band_centres_hz.push_back(static_cast<double>(c.band_centres_hz.size() + 1));
    c.band_labels.push_back(x.parameter);
    bars.values.push_back(x.peak);
  }
  c.series.push_back(bars);
  return c;
}

LineChart StudyChart(const CoachRideSettings& s, const CoachRideResult& r) {
  LineChart c;
  c.title = "Coach '" + s.name + "': vertical Sperling Wz as '" + r.study_equipment + "' moves";
  c.x = {"Equipment position from the left end (m)", AxisScale::kLinear};
  c.y.label = "Sperling Wz (vertical)";
  std::vector<double> x, worst;
  for (const CoachStudyPosition& q : r.study) {
    x.push_back(q.x);
    worst.push_back(q.worst);
  }
  for (size_t p = 0; p < s.body_points.size(); ++p) {
    std::vector<double> y;
    for (const CoachStudyPosition& q : r.study) y.push_back(q.sperling_vertical[p]);
    c.series.push_back(MakeLineSeries(s.body_points[p], x, y));
  }
  LineSeries w = MakeLineSeries("worst of the points", x, worst);
  w.width_px = 4;
  c.series.push_back(w);
  const CoachStudyPosition& best = r.study[static_cast<size_t>(r.study_best)];
  LineSeries mark = MakeLineSeries("best position", {best.x, best.x}, {0, best.worst});
  mark.has_colour = true;
  mark.colour = kBlack;
  c.series.push_back(mark);
  return c;
}

// ---- the beam model drawn as tubes

constexpr int kSubdivisions = 8;  // display points per beam element

// Display height of each part (m): the FE model has every node on the x axis.
double DisplayZ(CoachPart p) {
  return p == CoachPart::kBody ? 2.2 : p == CoachPart::kBogie ? 0.9 : 0.46;
}

struct DisplayPoint {
  int element = -1;  // beam element, or -1 for a node point
  double xi = 0;     // position along it
  int node = -1;
};

struct Display {
  TubeMesh tubes;
  std::vector<std::vector<DisplayPoint>> points;  // per tube line
};

Display BuildDisplay(const CoachModel& m) {
  std::vector<TubeLine> lines;
  Display d;
  for (size_t e = 0; e < m.elements.size(); ++e) {
    const CoachElement& el = m.elements[e];
    TubeLine line{el.body ? "body" : "bogie frames", {}, el.body ? 0.12 : 0.07};
    std::vector<DisplayPoint> pts;
    const CoachNode &a = m.nodes[static_cast<size_t>(el.node_a)],
                    &b = m.nodes[static_cast<size_t>(el.node_b)];
    for (int k = 0; k <= kSubdivisions; ++k) {
      const double xi = double(k) / kSubdivisions;
      const double x = a.position.x() + xi * (b.position.x() - a.position.x());
      line.points.push_back({x, 0, DisplayZ(a.part)});
      pts.push_back({static_cast<int>(e), xi, -1});
    }
    lines.push_back(line);
    d.points.push_back(pts);
  }
  for (size_t n = 0; n < m.nodes.size(); ++n) {
    const CoachNode& node = m.nodes[n];
    if (node.part != CoachPart::kWheel) continue;
    const double x = node.position.x(), z = DisplayZ(node.part);
    lines.push_back({"wheelsets", {{x, -0.75, z}, {x, 0.75, z}}, 0.08});
    d.points.push_back({{-1, 0, static_cast<int>(n)}, {-1, 0, static_cast<int>(n)}});
  }
  d.tubes = MakeTubeMesh(lines);
  return d;
}

// Translation (uy, uz) at a display point from the nodal values (Hermite for beam elements).
std::array<std::complex<double>, 2> PointMotion(const CoachModel& m, const Eigen::VectorXcd& u,
                                                const DisplayPoint& p) {
  auto dof = [&](int node, int d) -> std::complex<double> {
    const int i = m.nodes[static_cast<size_t>(node)].dof[static_cast<size_t>(d)];
    return i >= 0 ? u(i) : 0.0;
  };
  if (p.element < 0) return {dof(p.node, 1), dof(p.node, 2)};
  const CoachElement& el = m.elements[static_cast<size_t>(p.element)];
  const double len = m.nodes[static_cast<size_t>(el.node_b)].position.x() -
                     m.nodes[static_cast<size_t>(el.node_a)].position.x();
  const std::array<double, 4> n = HermiteShape(len, p.xi);
  const int a = el.node_a, b = el.node_b;
  const auto uy = n[0] * dof(a, 1) + n[1] * dof(a, 5) + n[2] * dof(b, 1) + n[3] * dof(b, 5);
  const auto uz = n[0] * dof(a, 2) - n[1] * dof(a, 4) + n[2] * dof(b, 2) - n[3] * dof(b, 4);
  return {uy, uz};
}

ShapeFigureRequest ModeShapeFigure(const CoachRideSettings& s, const CoachModel& m,
                                   const Display& d, const CoachMode& mode, int index,
                                   const std::string& mesh_name) {
  const Eigen::VectorXcd u = mode.shape.cast<std::complex<double>>();
  const size_t n = d.tubes.mesh.nodes.size();
  std::vector<std::complex<double>> shape(3 * n, 0.0);
  double peak = 0;
  for (size_t i = 0; i < n; ++i) {
    const DisplayPoint& p = d.points[static_cast<size_t>(d.tubes.line_of_node[i])]
                                    [static_cast<size_t>(d.tubes.point_of_node[i])];
    const auto yz = PointMotion(m, u, p);
    shape[3 * i + 1] = yz[0];
    shape[3 * i + 2] = yz[1];
    peak = std::max(peak, std::hypot(std::abs(yz[0]), std::abs(yz[1])));
  }
  // Normalised to 10 mm largest translation (a mode shape has no physical amplitude).
  for (auto& v : shape) v *= peak > 0 ? 1e-2 / peak : 0.0;
  ShapeFigureRequest f;
  f.mesh = mesh_name;
  f.colour_label = "|u| (mm, normalised to 10 mm)";
  SetDisplayShape(f, shape, d.tubes.mesh, 0.06);
  for (float& v : f.magnitude) v *= 1e3f;
  f.name = s.name + "_mode" + std::to_string(index + 1);
  f.title = "Mode " + std::to_string(index + 1) + ": " + mode.label + ", " +
            Fmt(mode.full_hz, "%.2f") + " Hz";
  f.caption = "Coach '" + s.name + "' mode " + std::to_string(index + 1) + " (" + mode.label +
              ") at " + Fmt(mode.full_hz, "%.3f") +
              " Hz: the beam model drawn as tubes (body, bogie frames, wheelset axles), "
              "deformation to display scale";
  const bool body_rigid = mode.label == "body bounce" || mode.label == "body pitch";
  f.animate = body_rigid;
  f.group = "Coach '" + s.name + "': body bounce and pitch (normalised to 10 mm)";
  f.frequency_hz = mode.full_hz;
  f.case_name = mode.label;
  f.animation_caption = mode.label + " at " + Fmt(mode.full_hz, "%.2f") + " Hz";
  return f;
}

}  // namespace

void CoachRideFigures(const CoachRideSettings& s, const CoachRideResult& r, AnalysisOutput& out) {
  const std::string stem = "coach_" + s.name;
  out.charts.push_back(MakeChartRequest(
      stem + "_vertical_psd", "Vertical acceleration PSD at the body points, four lagged wheels",
      PsdChart(s, r.frequency_hz, r.body, true, false, "vertical acceleration PSD, body")));
  out.charts.push_back(MakeChartRequest(
      stem + "_lateral_psd", "Lateral acceleration PSD at the body points",
      PsdChart(s, r.frequency_hz, r.body, false, false, "lateral acceleration PSD, body")));
  out.charts.push_back(MakeChartRequest(
      stem + "_single_wheel_psd",
      "Vertical acceleration PSD with the leading wheel alone excited (the paper's Fig. 13 case)",
      PsdChart(s, r.frequency_hz, r.body, true, true, "vertical PSD, leading wheel only")));
  if (!r.bogie.empty()) {
    out.charts.push_back(MakeChartRequest(
        stem + "_bogie_psd", "Vertical acceleration PSD at the bogie frames",
        PsdChart(s, r.frequency_hz, r.bogie, true, false, "vertical acceleration PSD, bogies")));
  }
  out.charts.push_back(MakeChartRequest(stem + "_guyan_psd",
                                        "Vertical PSD of the full and the Guyan-reduced model",
                                        GuyanChart(s, r)));
  out.charts.push_back(MakeChartRequest(
      stem + "_along_body", "Peak vertical acceleration PSD along the body (the paper's Fig. 15)",
      AlongBodyChart(s, r)));
  if (!r.sensitivities.empty()) {
    for (int w : s.sensitivity_wheels) {
      out.charts.push_back(
          MakeChartRequest(stem + "_sensitivity_wheel" + std::to_string(w + 1),
                           "Sensitivity ranking, excitation at wheelset " + std::to_string(w + 1),
                           SensitivityBars(s, r, w)));
    }
  }
  if (!r.study.empty()) {
    out.charts.push_back(MakeChartRequest(stem + "_equipment_study",
                                          "Equipment-position study, best position marked",
                                          StudyChart(s, r)));
  }
  const Display d = BuildDisplay(r.model);
  const std::string mesh_name = stem + "_beams";
  for (size_t i = 0; i < r.modes.size() && i < 8; ++i)
    out.shapes.push_back(
        ModeShapeFigure(s, r.model, d, r.modes[i], static_cast<int>(i), mesh_name));
  out.meshes.emplace_back(mesh_name, d.tubes.mesh);
}

}  // namespace nvh
