#include "render/canvas.h"

#include <cmath>

#include "render/text.h"

namespace nvh {
namespace {

bool Finite(Point2 p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

constexpr float kPiF = 3.14159265358979f;

}  // namespace

Canvas::Canvas(int width, int height, FontLibrary* fonts)
    : width_(width), height_(height), fonts_(fonts) {}

void Canvas::Vertex(Point2 p, Colour c) {
  fill_.insert(fill_.end(), {p.x, p.y, c.r, c.g, c.b, c.a});
}

void Canvas::FillTriangle(Point2 a, Point2 b, Point2 c, Colour colour) {
  if (!Finite(a) || !Finite(b) || !Finite(c)) return;
  Vertex(a, colour);
  Vertex(b, colour);
  Vertex(c, colour);
}

void Canvas::FillRect(float x0, float y0, float x1, float y1, Colour colour) {
  FillTriangle({x0, y0}, {x1, y0}, {x1, y1}, colour);
  FillTriangle({x0, y0}, {x1, y1}, {x0, y1}, colour);
}

void Canvas::FillConvexPolygon(const std::vector<Point2>& points, Colour colour) {
  for (size_t i = 1; i + 1 < points.size(); ++i) {
    FillTriangle(points[0], points[i], points[i + 1], colour);
  }
}

void Canvas::FillCircle(Point2 centre, float r, Colour colour) {
  std::vector<Point2> disc;
  for (int k = 0; k < 24; ++k) {
    const float a = kPiF * static_cast<float>(k) / 12;
    disc.push_back({centre.x + r * std::cos(a), centre.y + r * std::sin(a)});
  }
  FillConvexPolygon(disc, colour);
}

void Canvas::StrokeRect(float x0, float y0, float x1, float y1, float w, Colour colour) {
  const float h = w / 2;
  FillRect(x0 - h, y0 - h, x1 + h, y0 + h, colour);
  FillRect(x0 - h, y1 - h, x1 + h, y1 + h, colour);
  FillRect(x0 - h, y0 + h, x0 + h, y1 - h, colour);
  FillRect(x1 - h, y0 + h, x1 + h, y1 - h, colour);
}

void Canvas::Line(Point2 a, Point2 b, float w, Colour colour) {
  const float dx = b.x - a.x, dy = b.y - a.y;
  const float len = std::sqrt(dx * dx + dy * dy);
  if (!(len > 0)) return;
  const float nx = -dy / len * w / 2, ny = dx / len * w / 2;
  const Point2 p0{a.x + nx, a.y + ny}, p1{b.x + nx, b.y + ny};
  const Point2 p2{b.x - nx, b.y - ny}, p3{a.x - nx, a.y - ny};
  FillTriangle(p0, p1, p2, colour);
  FillTriangle(p0, p2, p3, colour);
}

void Canvas::Polyline(const std::vector<Point2>& points, float w, Colour colour) {
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    if (!Finite(points[i]) || !Finite(points[i + 1])) continue;
    Line(points[i], points[i + 1], w, colour);
    // An octagon at each interior joint fills the wedge between consecutive quads.
    const bool joint = i + 2 < points.size() && Finite(points[i + 2]);
    if (joint && w > 1.5f) {
      std::vector<Point2> disc;
      for (int k = 0; k < 8; ++k) {
        const float a = kPiF * k / 4;
        disc.push_back(
            {points[i + 1].x + w / 2 * std::cos(a), points[i + 1].y + w / 2 * std::sin(a)});
      }
      FillConvexPolygon(disc, colour);
    }
  }
}

float Canvas::TextWidth(std::string_view utf8, float size_px, bool bold) const {
  return fonts_->TextWidth(utf8, bold, size_px);
}

void Canvas::Text(std::string_view utf8, float x, float y, const TextStyle& style) {
  const GlyphAtlas& atlas = fonts_->Atlas(style.bold, style.size_px);
  const std::u32string text = DecodeUtf8(utf8);
  float width = 0;
  for (char32_t c : text) width += atlas.Find(c).advance;
  // Offsets of the pen start from the anchor, in the text's own (unrotated) frame, y down.
  float ox = style.h_align == HAlign::kLeft     ? 0
             : style.h_align == HAlign::kCenter ? -width / 2
                                                : -width;
  float oy = 0;
  switch (style.v_align) {
    case VAlign::kTop:
      oy = atlas.ascender;
      break;
    case VAlign::kMiddle:
      oy = (atlas.ascender + atlas.descender) / 2;
      break;
    case VAlign::kBaseline:
      oy = 0;
      break;
    case VAlign::kBottom:
      oy = atlas.descender;
      break;
  }
  const float angle = style.rotation_deg * kPiF / 180;
  float ca = std::cos(angle), sa = std::sin(angle);
  const bool upright = style.rotation_deg == 0;
  // Quarter turns are exact, so that (like upright text) glyph texels land 1:1 on pixels.
  const bool quarter = style.rotation_deg == 90 || style.rotation_deg == -90;
  if (quarter) {
    ca = 0;
    sa = style.rotation_deg > 0 ? 1.0f : -1.0f;
  }
  const bool snap = upright || quarter;
  // Axis-aligned text starts on a whole pixel: crisp and independent of sub-pixel anchors.
  const float base_x = upright ? std::round(x + ox) : x;
  const float base_y = upright ? std::round(y + oy) : y;
  const float ax = quarter ? std::round(x) : x, ay = quarter ? std::round(y) : y;
  const float qx = quarter ? std::round(ox) : ox, qy = quarter ? std::round(oy) : oy;
  auto place = [&](float tx, float ty) -> Point2 {
    if (upright) return {base_x + tx, base_y + ty};
    const float lx = qx + tx, ly = qy + ty;  // text frame, y down
    return {ax + lx * ca + ly * sa, ay - lx * sa + ly * ca};
  };
  std::vector<float>& out = text_[atlas.key];
  const Colour c = style.colour;
  float pen = 0;
  for (char32_t ch : text) {
    const Glyph& g = atlas.Find(ch);
    if (g.width > 0 && g.height > 0) {
      const float gx0 = (snap ? std::round(pen) : pen) + g.left, gy0 = -g.top;
      const float gx1 = gx0 + static_cast<float>(g.width), gy1 = gy0 + static_cast<float>(g.height);
      const Point2 p00 = place(gx0, gy0), p10 = place(gx1, gy0);
      const Point2 p11 = place(gx1, gy1), p01 = place(gx0, gy1);
      const float quad[6][4] = {{p00.x, p00.y, g.u0, g.v0}, {p10.x, p10.y, g.u1, g.v0},
                                {p11.x, p11.y, g.u1, g.v1}, {p00.x, p00.y, g.u0, g.v0},
                                {p11.x, p11.y, g.u1, g.v1}, {p01.x, p01.y, g.u0, g.v1}};
      for (const auto& v : quad)
        out.insert(out.end(), {v[0], v[1], v[2], v[3], c.r, c.g, c.b, c.a});
    }
    pen += g.advance;
  }
}

}  // namespace nvh
