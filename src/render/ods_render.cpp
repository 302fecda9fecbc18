// ODS animation frames: the per-animation cache (feature edges, camera fit points, amplitude
// colouring, title) and the drawing of one frame with one to four camera panels.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/constants.h"
#include "core/error.h"
#include "core/format.h"
#include "render/gl_context.h"
#include "render/renderer_impl.h"

namespace nvh {
namespace {

std::string FormatScale(double s) {
  // Three significant figures, without exponent notation for the usual 10..1e6 range.
  const double mag = std::pow(10.0, std::floor(std::log10(s)) - 2);
  const double r = std::round(s / mag) * mag;
  return Fmt(r, r >= 100 && r < 1e9 ? "%.0f" : "%.3g");
}

// What stays the same in every frame of one animation.
struct OdsScene {
  const OdsAnimation* anim = nullptr;
  OdsScaleInfo info;
  std::vector<std::array<int, 2>> edges;  // feature edges of the undeformed mesh
  std::vector<Vec3> fit;                  // every position any frame can reach, plus markers
  std::vector<float> amplitude;           // |U| per node in info's unit
  std::string title;
};

OdsScene BuildScene(const OdsAnimation& a) {
  OdsScene s;
  s.anim = &a;
  s.info = DescribeOds(a);
  s.edges = FeatureEdges(*a.mesh, a.feature_angle_deg);
  Box3 reach;
  s.amplitude.resize(a.shape.size());
  for (size_t i = 0; i < a.shape.size(); ++i) {
    const Vec3& p = a.mesh->nodes[i];
    const Vec3 amp{std::abs(a.shape[i][0]), std::abs(a.shape[i][1]), std::abs(a.shape[i][2])};
    reach.Add(p + amp * s.info.scale);
    reach.Add(p - amp * s.info.scale);
    s.amplitude[i] = static_cast<float>(Norm(amp) * s.info.unit_per_m);
  }
  // The corners of the reachable box: the camera stays put across frames (no jitter).
  s.fit = a.mesh->nodes;
  for (int c = 0; c < 8; ++c) {
    s.fit.push_back({(c & 1) ? reach.hi.x : reach.lo.x, (c & 2) ? reach.hi.y : reach.lo.y,
                     (c & 4) ? reach.hi.z : reach.lo.z});
  }
  for (const MeshMarker& m : a.markers) s.fit.push_back(m.position);
  s.title = (a.case_name.empty() ? std::string("ODS") : a.case_name) + " · " +
            Fmt(a.frequency_hz, "%.1f Hz") + " · scale ×" + FormatScale(s.info.scale);
  return s;
}

std::vector<PixelRect> PanelRects(const PixelRect& r, size_t n) {
  const float gap = 6;
  if (n == 1) return {r};
  const float xm = (r.x0 + r.x1) / 2, ym = (r.y0 + r.y1) / 2;
  if (n == 2) return {{r.x0, r.y0, xm - gap, r.y1}, {xm + gap, r.y0, r.x1, r.y1}};
  return {{r.x0, r.y0, xm - gap, ym - gap},
          {xm + gap, r.y0, r.x1, ym - gap},
          {r.x0, ym + gap, xm - gap, r.y1},
          {xm + gap, ym + gap, r.x1, r.y1}};
}

}  // namespace

namespace {

Image DrawOdsFrame(Renderer::Impl& impl, const OdsScene& s, int k, int width, int height) {
  const OdsAnimation& a = *s.anim;
  const double phase = kTwoPi * k / a.frames;
  MeshView view;
  view.mesh = a.mesh;
  view.wireframe_overlay = a.wireframe_overlay;
  view.feature_angle_deg = a.feature_angle_deg;
  if (!s.info.zero) {
    view.displacement = OdsDisplacementAtPhase(a.shape, phase);
    for (Vec3& u : view.displacement) u *= s.info.scale;
    view.node_scalar = s.amplitude;
    view.scalar_min = 0;
    view.scalar_max = static_cast<float>(s.info.max_amplitude_m * s.info.unit_per_m);
  }
  const MeshGeometry g = BuildMeshGeometry(view, s.edges);
  GlContextLock lock;
  Framebuffer fb(width, height);
  Canvas overlay(width, height, &impl.fonts);
  const PixelRect area =
      impl.LayoutMeshFigure(overlay, s.title, g, std::string("|U| (") + s.info.unit + ")");
  const auto h = static_cast<float>(height);
  TextStyle small;
  small.size_px = std::clamp(h * 0.032f, 10.0f, 40.0f);
  small.colour = {0.25f, 0.25f, 0.25f, 1};
  small.v_align = VAlign::kTop;
  fb.Bind();
  ClearWhite();
  const std::vector<PixelRect> panels = PanelRects(area, a.views.size());
  for (size_t v = 0; v < a.views.size(); ++v) {
    impl.DrawMeshPanel(overlay, g, s.fit, a.views[v], a.markers, a.marker_labels, panels[v], width,
                       height);
    if (a.views.size() > 1)
      overlay.Text(CameraPresetName(a.views[v]), panels[v].x0, panels[v].y0, small);
  }
  char phase_text[64];
  std::snprintf(phase_text, sizeof phase_text, "phase %.0f°  (frame %d/%d)", 360.0 * k / a.frames,
                k + 1, a.frames);
  small.v_align = VAlign::kBottom;
  overlay.Text(phase_text, area.x0, h - 2, small);
  if (s.info.zero) {
    TextStyle big;
    big.size_px = std::clamp(h * 0.06f, 14.0f, 80.0f);
    big.bold = true;
    big.colour = {0.7f, 0.1f, 0.1f, 1};
    big.h_align = HAlign::kCenter;
    big.v_align = VAlign::kBottom;
    overlay.Text("zero displacement", (area.x0 + area.x1) / 2, area.y1, big);
  }
  impl.DrawCanvas(overlay);
  return fb.Resolve();
}

}  // namespace

Image Renderer::RenderOdsFrame(const OdsAnimation& animation, int frame, int width, int height) {
  const OdsScene scene = BuildScene(animation);
  if (frame < 0 || frame >= animation.frames) {
    throw InputError("ODS animation: frame",
                     std::to_string(frame) + " outside 0.." + std::to_string(animation.frames - 1));
  }
  return DrawOdsFrame(*impl_, scene, frame, width, height);
}

std::vector<Image> Renderer::RenderOdsFrames(const OdsAnimation& animation, int width, int height) {
  const OdsScene scene = BuildScene(animation);
  std::vector<Image> frames;
  frames.reserve(static_cast<size_t>(animation.frames));
  for (int k = 0; k < animation.frames; ++k)
    frames.push_back(DrawOdsFrame(*impl_, scene, k, width, height));
  return frames;
}

}  // namespace nvh
