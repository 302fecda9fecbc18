#include "render/canvas.h"

#include <gtest/gtest.h>

#include "render/renderer.h"
#include "render/text.h"

namespace nvh {
namespace render_canvas_test {

Renderer& CanvasRenderer() {
  static Renderer renderer;
  return renderer;
}

struct InkBox {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
};

InkBox FindInk(const Image& img) {
  InkBox b;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      if (img.Pixel(x, y)[0] < 250) {
        b.x0 = std::min(b.x0, x);
        b.x1 = std::max(b.x1, x);
        b.y0 = std::min(b.y0, y);
        b.y1 = std::max(b.y1, y);
      }
    }
  }
  return b;
}

TEST(CanvasText, UprightTextSitsOnItsBaselineAndHasItsWidth) {
  TextStyle style;
  style.size_px = 20;
  float width = 0;
  const Image img = CanvasRenderer().RenderCanvas(200, 100, [&](Canvas& c) {
    width = c.TextWidth("HHHH", 20);
    c.Text("HHHH", 20, 60, style);
  });
  const InkBox b = FindInk(img);
  // 'H' has no descender: ink ends on the baseline row (y = 59) and rises about the cap height
  // (0.73 em for DejaVu Sans, 14.6 px at 20 px); the advance width bounds the ink horizontally.
  EXPECT_NEAR(b.y1, 59, 1);
  EXPECT_NEAR(b.y1 - b.y0 + 1, 14.6, 1.5);
  EXPECT_GE(b.x0, 20);
  EXPECT_LE(b.x1, 20 + width);
}

TEST(CanvasText, RotatedTextReadsBottomUp) {
  TextStyle style;
  style.size_px = 20;
  style.rotation_deg = 90;
  float width = 0;
  const Image img = CanvasRenderer().RenderCanvas(100, 200, [&](Canvas& c) {
    width = c.TextWidth("HHHH", 20);
    c.Text("HHHH", 60, 150, style);
  });
  const InkBox b = FindInk(img);
  // Rotated a quarter turn counter-clockwise about the anchor: the text runs upwards from
  // y = 150 and its glyphs stand left of the anchor column.
  EXPECT_LE(b.y1, 151);
  EXPECT_GE(b.y0, 150 - width - 1);
  EXPECT_GT(150 - b.y0, width * 0.8);
  EXPECT_LE(b.x1, 61);
  EXPECT_NEAR(b.x1 - b.x0 + 1, 14.6, 2);
}

TEST(CanvasText, Utf8DecodingOfEngineeringSigns) {
  EXPECT_EQ(DecodeUtf8("µm²°"), (std::u32string{0xB5, U'm', 0xB2, 0xB0}));
  EXPECT_EQ(DecodeUtf8("\xff"), std::u32string{0xFFFD});
  EXPECT_EQ(DecodeUtf8("\xc3"), std::u32string{0xFFFD});  // truncated sequence
}

}  // namespace render_canvas_test
}  // namespace nvh
