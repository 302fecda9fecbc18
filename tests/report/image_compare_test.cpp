#include "report/image_compare.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/error.h"
#include "report/compare_test_support.h"

namespace nvh {
namespace report_image_compare_test {

// Test images (flat fills, supersampled anti-aliased curves) shared with the tree tests.
using test::Filled;
template <typename F>
Image Curve(int w, int h, F f) {
  return test::AntialiasedCurve(w, h, f);
}

TEST(ImageCompare, IdenticalImagesHaveNoDifference) {
  const Image a = Curve(120, 80, [](double x) { return 20 + 0.3 * x; });
  const ImageCompareResult r = CompareImages(a, a);
  EXPECT_FALSE(r.size_mismatch);
  EXPECT_EQ(r.differing_pixels, 0);
  EXPECT_EQ(r.antialiased_pixels, 0);
  EXPECT_EQ(r.max_distance, 0.0);
  EXPECT_DOUBLE_EQ(r.ssim, 1.0);
  EXPECT_EQ(r.diff.width, 120);
  EXPECT_EQ(r.diff.height, 80);
}

TEST(ImageCompare, SingleChangedPixelIsFoundAtItsPlace) {
  const Image a = Filled(64, 48, 200, 200, 200);
  Image b = a;
  std::uint8_t* p = b.Pixel(10, 7);
  p[0] = 20;
  p[1] = 20;
  p[2] = 200;
  const ImageCompareResult r = CompareImages(a, b);
  EXPECT_EQ(r.differing_pixels, 1);
  EXPECT_DOUBLE_EQ(r.differing_ratio, 1.0 / (64 * 48));
  // The diff image marks exactly that pixel in red-orange, everything else faded grey.
  EXPECT_EQ(r.diff.Pixel(10, 7)[0], 255);
  EXPECT_LT(r.diff.Pixel(10, 7)[2], 10);
  EXPECT_EQ(r.diff.Pixel(11, 7)[0], r.diff.Pixel(11, 7)[2]);
  EXPECT_LT(r.ssim, 1.0);
}

TEST(ImageCompare, BlackWhiteDistanceMatchesYiqWeights) {
  // Closed form: only Y changes between black and white, by 255 * (sum of the Y weights = 1),
  // so the distance is 0.5053 * 255^2 = 32857.1; white is brighter, so the sign is negative.
  const std::uint8_t black[4] = {0, 0, 0, 255}, white[4] = {255, 255, 255, 255};
  EXPECT_NEAR(YiqDistance(white, black), -0.5053 * 255 * 255, 0.01);
  EXPECT_NEAR(YiqDistance(black, white), 0.5053 * 255 * 255, 0.01);
}

TEST(ImageCompare, LargestDistanceOverRgbCubeCornersIsPixelmatchConstant) {
  // pixelmatch states 35215 as the maximum possible YIQ delta; it is reached between two corners
  // of the RGB cube. Tolerance 1: the published constant is rounded to an integer.
  double largest = 0;
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) {
      const std::uint8_t a[4] = {static_cast<std::uint8_t>(i & 1 ? 255 : 0),
                                 static_cast<std::uint8_t>(i & 2 ? 255 : 0),
                                 static_cast<std::uint8_t>(i & 4 ? 255 : 0), 255};
      const std::uint8_t b[4] = {static_cast<std::uint8_t>(j & 1 ? 255 : 0),
                                 static_cast<std::uint8_t>(j & 2 ? 255 : 0),
                                 static_cast<std::uint8_t>(j & 4 ? 255 : 0), 255};
      largest = std::max(largest, std::abs(YiqDistance(a, b)));
    }
  }
  EXPECT_NEAR(largest, kMaxYiqDistance, 1.0);
}

TEST(ImageCompare, OnePixelShiftOfAntialiasedLinePassesChangedCurveFails) {
  const auto line = [](double x) { return 20 + 0.3 * x; };
  const Image a = Curve(200, 120, line);
  const Image shifted = Curve(200, 120, [&](double x) { return line(x) + 1; });
  const ImageCompareResult r = CompareImages(a, shifted);
  // The changed pixels lie on the line's anti-aliased edges, next to flat white or flat dark
  // runs: marked, not counted. The golden tests allow 0.1 % of the pixels, so that is the bar
  // here too. (pixelmatch's detector needs a flat neighbour: a 1 px hairline moved by a whole
  // pixel is mostly counted, ~1 px per column; that is the reference's behaviour, kept.)
  EXPECT_GT(r.antialiased_pixels, 100);
  EXPECT_LE(r.differing_ratio, 0.001);

  // A different curve (a bump 6 px high over a third of the width) must fail the same bar.
  const Image bumped = Curve(200, 120, [&](double x) {
    return line(x) + (x > 70 && x < 130 ? 6 * std::sin((x - 70) / 60 * 3.14159265) : 0);
  });
  const ImageCompareResult rb = CompareImages(a, bumped);
  EXPECT_GT(rb.differing_ratio, 0.001);
}

TEST(ImageCompare, SizeMismatchReportsBothSizes) {
  const ImageCompareResult r = CompareImages(Filled(10, 8, 0, 0, 0), Filled(12, 8, 0, 0, 0));
  EXPECT_TRUE(r.size_mismatch);
  EXPECT_EQ(r.baseline_width, 10);
  EXPECT_EQ(r.current_width, 12);
  EXPECT_EQ(r.baseline_height, 8);
  EXPECT_EQ(r.current_height, 8);
  EXPECT_DOUBLE_EQ(r.differing_ratio, 1.0);
  EXPECT_THROW(StructuralSimilarity(Filled(10, 8, 0, 0, 0), Filled(12, 8, 0, 0, 0)), InputError);
}

TEST(Ssim, ConstantImagesGiveLuminanceTermOnly) {
  // Two flat grey images (Y = 100 and 120) have zero variance, so SSIM reduces to the closed form
  // (2 mx my + C1) / (mx^2 + my^2 + C1) with C1 = (0.01 * 255)^2, for every window.
  const double c1 = (0.01 * 255) * (0.01 * 255);
  const double expected = (2.0 * 100 * 120 + c1) / (100.0 * 100 + 120.0 * 120 + c1);
  EXPECT_NEAR(StructuralSimilarity(Filled(40, 30, 100, 100, 100), Filled(40, 30, 120, 120, 120)),
              expected, 1e-9);
  // Smaller than the 11x11 window: one global window, same closed form.
  EXPECT_NEAR(StructuralSimilarity(Filled(5, 5, 100, 100, 100), Filled(5, 5, 120, 120, 120)),
              expected, 1e-9);
}

TEST(Ssim, InvertedStructureScoresLow) {
  // A pattern against its photographic negative: structure term is -1 where the variance is
  // large, so the mean SSIM must be far below 1 (negative for a high-contrast stripe pattern).
  Image a = Filled(40, 40, 255, 255, 255), b = Filled(40, 40, 0, 0, 0);
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 40; ++x) {
      if ((x / 2) % 2 == 0) {
        std::uint8_t* p = a.Pixel(x, y);
        p[0] = p[1] = p[2] = 0;
        std::uint8_t* q = b.Pixel(x, y);
        q[0] = q[1] = q[2] = 255;
      }
    }
  }
  EXPECT_LT(StructuralSimilarity(a, b), 0.0);
}

}  // namespace report_image_compare_test
}  // namespace nvh
