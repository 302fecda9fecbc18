// Animated WebP encoding: decode-back, frame count, size, loop flag, determinism, size budget.
#include "render/webp_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdlib>

#include "core/error.h"
#include "render/renderer.h"
#include "render/test_meshes.h"

namespace nvh {
namespace render_webp_test {

// A dark square moving right by 2 px per frame on white: every frame differs from the one before
// (WebPAnimEncoder merges identical consecutive frames into one longer frame).
std::vector<Image> MovingSquare(int n, int w, int h) {
  std::vector<Image> frames;
  for (int k = 0; k < n; ++k) {
    Image img(w, h);
    const int cx = h / 6 + 2 * k;
    for (int y = h / 3; y < 2 * h / 3; ++y) {
      for (int x = cx - h / 6; x < cx + h / 6; ++x) {
        std::uint8_t* p = img.Pixel(x, y);
        p[0] = 30;
        p[1] = 60;
        p[2] = 150;
      }
    }
    frames.push_back(img);
  }
  return frames;
}

double MeanAbsDiff(const Image& a, const Image& b) {
  double s = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i) s += std::abs(int(a.rgba[i]) - int(b.rgba[i]));
  return s / a.rgba.size();
}

TEST(WebpAnimation, DecodesBackToTheFramesWithLoopFlag) {
  const auto frames = MovingSquare(36, 128, 64);
  WebpOptions o;
  const auto bytes = EncodeAnimatedWebp(frames, o);
  const DecodedWebp d = DecodeWebp(bytes);
  EXPECT_EQ(d.width, 128);
  EXPECT_EQ(d.height, 64);
  EXPECT_EQ(d.loop_count, 0);  // 0 = loop forever (WebP container spec)
  ASSERT_EQ(d.frames.size(), 36u);
  EXPECT_EQ(d.timestamps_ms.back(), 36 * o.frame_ms);
  // Lossy q90 on flat colours: mean error per channel well under 3 of 255 (a wrong frame
  // order would put the square elsewhere: errors of ~20).
  for (size_t k = 0; k < frames.size(); k += 7)
    EXPECT_LT(MeanAbsDiff(frames[k], d.frames[k]), 3.0) << k;
}

TEST(WebpAnimation, LosslessIsExact) {
  const auto frames = MovingSquare(6, 64, 48);
  WebpOptions o;
  o.lossless = true;
  const DecodedWebp d = DecodeWebp(EncodeAnimatedWebp(frames, o));
  ASSERT_EQ(d.frames.size(), 6u);
  for (size_t k = 0; k < frames.size(); ++k) EXPECT_EQ(d.frames[k].rgba, frames[k].rgba) << k;
}

TEST(WebpAnimation, DeterministicBytes) {
  const auto frames = MovingSquare(12, 96, 64);
  EXPECT_EQ(EncodeAnimatedWebp(frames), EncodeAnimatedWebp(frames));
  EXPECT_EQ(EncodeWebpStill(frames[3]), EncodeWebpStill(frames[3]));
}

TEST(WebpAnimation, OdsEncodingHasOneStillPerFrame) {
  const auto frames = MovingSquare(5, 64, 48);
  const EncodedOdsAnimation e = EncodeOdsAnimation(frames);
  EXPECT_EQ(DecodeWebp(e.animation).frames.size(), 5u);
  ASSERT_EQ(e.stills.size(), 5u);
  EXPECT_LT(MeanAbsDiff(frames[4], DecodeWebp(e.stills[4]).frames.at(0)), 3.0);
}

TEST(WebpAnimation, StillDecodes) {
  const auto frames = MovingSquare(2, 80, 40);
  const DecodedWebp d = DecodeWebp(EncodeWebpStill(frames[1]));
  ASSERT_EQ(d.frames.size(), 1u);
  EXPECT_LT(MeanAbsDiff(frames[1], d.frames[0]), 3.0);
}

TEST(WebpAnimation, BadInputIsAnInputError) {
  EXPECT_THROW(EncodeAnimatedWebp({}), InputError);
  std::vector<Image> mixed = MovingSquare(2, 64, 48);
  mixed.push_back(Image(32, 32));
  EXPECT_THROW(EncodeAnimatedWebp(mixed), InputError);
  EXPECT_THROW(EncodeWebpStill(Image()), InputError);
  EXPECT_THROW(DecodeWebp({'R', 'I', 'F', 'F', 0, 0, 0, 0}), InputError);
}

TEST(WebpAnimation, OdsAt1280x720MeetsSizeBudget) {
  // The budget (kWebpBudgetBytes, 1.5 MB for 36 frames of 1280x720) on a finer folded plate
  // (40 x 30 quads per leaf, 4800 triangles) with a travelling wave: many edges, all moving.
  const Mesh plate = test::FoldedPlate(40, 30);
  OdsAnimation a;
  a.mesh = &plate;
  a.frequency_hz = 250;
  a.case_name = "budget";
  a.views = {CameraPreset::kIso, CameraPreset::kTop, CameraPreset::kFront, CameraPreset::kLeft};
  for (const Vec3& p : plate.nodes) {
    a.shape.push_back({std::complex<double>(0), std::complex<double>(0),
                       1e-5 * std::polar(1.0, 6.283 * (p.x + p.y) / 0.3)});
  }
  static Renderer renderer;
  const auto frames = renderer.RenderOdsFrames(a, 1280, 720);
  ASSERT_EQ(frames.size(), 36u);
  const auto bytes = EncodeAnimatedWebp(frames);
  EXPECT_LE(bytes.size(), kWebpBudgetBytes);
  std::printf("[webp] 36 frames 1280x720, 4 views: %zu bytes\n", bytes.size());
}

}  // namespace render_webp_test
}  // namespace nvh
