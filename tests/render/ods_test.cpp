// ODS animation frames and named-point markers on mesh views.
#include "render/ods.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>

#include "core/constants.h"
#include "core/error.h"
#include "render/golden.h"
#include "render/renderer.h"
#include "render/test_meshes.h"

namespace nvh {
namespace render_ods_test {

using C = std::complex<double>;

Renderer& OdsRenderer() {
  static Renderer renderer;
  return renderer;
}

// A complex bending shape of the folded plate: z-motion of the base travelling along x (each
// node at its own phase) plus an in-phase x-motion of the flange (at most 10 um). Largest
// amplitude 20 um, at the base node (0.4, 0.15, 0).
ComplexNodalField PlateShape(const Mesh& m) {
  ComplexNodalField u(m.nodes.size());
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    const Vec3& p = m.nodes[i];
    const double a = 20e-6 * std::sin(kPi * p.y / 0.3);
    if (p.z > 0)
      u[i] = {C(10e-6 * p.z / 0.25), C(0), C(0)};  // flange: in-phase x bending
    else
      u[i] = {C(0), C(0), std::polar(a * (p.x / 0.4), kPi * p.x / 0.4)};
  }
  return u;
}

OdsAnimation PlateAnimation(const Mesh& m) {
  OdsAnimation a;
  a.mesh = &m;
  a.shape = PlateShape(m);
  a.frequency_hz = 123.4;
  a.case_name = "in phase";
  a.markers = {{{0.4, 0.15, 0.25}, "mount A"},
               {{0.0, 0.0, 0.0}, "seat", {0.1f, 0.5f, 0.9f, 1}, MarkerShape::kSquare}};
  return a;
}

size_t CountPixels(const Image& img, auto pred) {
  size_t n = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) n += pred(img.Pixel(x, y)) ? 1 : 0;
  }
  return n;
}

bool IsReddish(const std::uint8_t* p) {
  return p[0] > 140 && p[1] < 80 && p[2] < 80;
}

TEST(OdsPhase, RealPartAtPhaseMatchesClosedForm) {
  // U = (1, i, 1+i): Re(U e^{i phi}) = (cos phi, -sin phi, cos phi - sin phi). Exact up to the
  // rounding of cos/sin (1e-15).
  const ComplexNodalField u{{C(1), C(0, 1), C(1, 1)}};
  for (double phi : {0.0, kPi / 2, 1.0, kPi}) {
    const Vec3 d = OdsDisplacementAtPhase(u, phi)[0];
    EXPECT_NEAR(d.x, std::cos(phi), 1e-15);
    EXPECT_NEAR(d.y, -std::sin(phi), 1e-15);
    EXPECT_NEAR(d.z, std::cos(phi) - std::sin(phi), 1e-15);
  }
}

TEST(OdsPhase, LoopsWithoutJumpAndPointsMoveAtTheirOwnPhase) {
  // Two nodes a quarter period apart: when one is at its extreme the other passes zero.
  const ComplexNodalField u{{C(0), C(0), C(1)}, {C(0), C(0), C(0, -1)}};
  const auto d0 = OdsDisplacementAtPhase(u, 0);
  EXPECT_DOUBLE_EQ(d0[0].z, 1);
  EXPECT_NEAR(d0[1].z, 0, 1e-15);
  const auto d9 = OdsDisplacementAtPhase(u, 2 * kPi * 9 / 36);  // a quarter period later
  EXPECT_NEAR(d9[0].z, 0, 1e-15);
  EXPECT_NEAR(d9[1].z, 1, 1e-15);
  // "Frame N" (phase 2 pi) equals frame 0 to rounding: no jump when the loop restarts.
  const auto dn = OdsDisplacementAtPhase(u, 2 * kPi);
  EXPECT_NEAR(dn[0].z, d0[0].z, 1e-15);
  EXPECT_NEAR(dn[1].z, d0[1].z, 1e-15);
}

TEST(OdsScale, AutomaticScaleIsFractionOfDiagonal) {
  const Mesh plate = test::FoldedPlate();
  OdsAnimation a = PlateAnimation(plate);
  const OdsScaleInfo info = DescribeOds(a);
  // Bounding box 0.4 x 0.3 x 0.25 m; largest |U| is 20 um at (x = 0.4, y = 0.15, z = 0), where
  // the flange's x-motion is zero.
  const double diag = std::sqrt(0.4 * 0.4 + 0.3 * 0.3 + 0.25 * 0.25);
  EXPECT_NEAR(info.model_diagonal_m, diag, 1e-12);
  EXPECT_NEAR(info.max_amplitude_m, 20e-6, 1e-12);
  EXPECT_NEAR(info.scale, 0.08 * diag / 20e-6, 1e-6);
  EXPECT_STREQ(info.unit, "µm");
  a.scale = 500;
  EXPECT_EQ(DescribeOds(a).scale, 500);
  for (auto& t : a.shape) t[2] *= 1000.0;  // 20 mm: millimetres on the colour bar
  EXPECT_STREQ(DescribeOds(a).unit, "mm");
}

TEST(OdsScale, BadInputIsAnInputError) {
  const Mesh plate = test::FoldedPlate(2, 2);
  OdsAnimation a = PlateAnimation(plate);
  a.shape[3][1] = C(std::numeric_limits<double>::quiet_NaN(), 0);
  try {
    DescribeOds(a);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("node 3"), std::string::npos) << e.what();
  }
  a = PlateAnimation(plate);
  a.shape.pop_back();
  EXPECT_THROW(DescribeOds(a), InputError);
  a = PlateAnimation(plate);
  a.frames = 1;
  EXPECT_THROW(DescribeOds(a), InputError);
  a = PlateAnimation(plate);
  a.views.assign(5, CameraPreset::kTop);
  EXPECT_THROW(DescribeOds(a), InputError);
  Mesh empty;
  a = PlateAnimation(empty);
  EXPECT_THROW(OdsRenderer().RenderOdsFrame(a, 0, 160, 90), InputError);
}

TEST(OdsFrames, ZeroShapeSaysSoInsteadOfABlankImage) {
  const Mesh plate = test::FoldedPlate();
  OdsAnimation a = PlateAnimation(plate);
  a.markers.clear();
  for (auto& t : a.shape) t = {C(0), C(0), C(0)};
  EXPECT_TRUE(DescribeOds(a).zero);
  const Image img = OdsRenderer().RenderOdsFrame(a, 0, 480, 270);
  // The mesh is drawn (grey, undeformed) and the red "zero displacement" text is there.
  EXPECT_GT(CountPixels(img, [](const std::uint8_t* p) { return p[0] != 255; }), 480u * 270 / 10);
  EXPECT_GT(CountPixels(img, IsReddish), 200u);
}

TEST(OdsFrames, CachedFramesEqualSingleFramesAndDiffer) {
  const Mesh plate = test::FoldedPlate();
  OdsAnimation a = PlateAnimation(plate);
  a.frames = 8;
  Renderer& r = OdsRenderer();
  const std::vector<Image> all = r.RenderOdsFrames(a, 240, 135);
  ASSERT_EQ(all.size(), 8u);
  EXPECT_EQ(all[3].rgba, r.RenderOdsFrame(a, 3, 240, 135).rgba);
  EXPECT_NE(all[0].rgba, all[2].rgba);
  EXPECT_THROW(r.RenderOdsFrame(a, 8, 240, 135), InputError);
}

TEST(OdsFrames, DeterministicBytes) {
  const Mesh plate = test::FoldedPlate();
  const OdsAnimation a = PlateAnimation(plate);
  EXPECT_EQ(OdsRenderer().RenderOdsFrame(a, 5, 480, 270).rgba,
            OdsRenderer().RenderOdsFrame(a, 5, 480, 270).rgba);
}

TEST(OdsGolden, IsoFrameWithMarkers) {
  const Mesh plate = test::FoldedPlate();
  Renderer& r = OdsRenderer();
  const Image img = r.RenderOdsFrame(PlateAnimation(plate), 4, 480, 270);
  test::ExpectMatchesGolden(img, "ods_frame_iso", r.RendererString(), r.VersionString());
}

TEST(OdsGolden, FourViewFrame) {
  const Mesh plate = test::FoldedPlate();
  OdsAnimation a = PlateAnimation(plate);
  a.views = {CameraPreset::kIso, CameraPreset::kTop, CameraPreset::kFront, CameraPreset::kLeft};
  a.marker_labels = false;
  Renderer& r = OdsRenderer();
  const Image img = r.RenderOdsFrame(a, 9, 480, 270);
  test::ExpectMatchesGolden(img, "ods_frame_4view", r.RendererString(), r.VersionString());
}

TEST(MeshMarkers, DrawnWhereTheyAreInTopView) {
  // Top view of the base plate (x right, y up): a green marker at the (0, 0) corner lands in
  // the lower-left part of the image, a magenta one at (0.4, 0.3) in the upper right.
  const Mesh plate = test::FoldedPlate();
  MeshView view;
  view.mesh = &plate;
  view.camera = CameraPreset::kTop;
  view.markers = {{{0, 0, 0}, "", {0, 1, 0, 1}}, {{0.4, 0.3, 0}, "", {1, 0, 1, 1}}};
  const Image img = OdsRenderer().RenderMeshView(view, 320, 240);
  auto centroid = [&](auto pred, double* cx, double* cy) {
    double sx = 0, sy = 0;
    size_t n = 0;
    for (int y = 0; y < img.height; ++y) {
      for (int x = 0; x < img.width; ++x) {
        if (pred(img.Pixel(x, y))) {
          sx += x;
          sy += y;
          ++n;
        }
      }
    }
    *cx = sx / n;
    *cy = sy / n;
    return n;
  };
  double gx, gy, mx, my;
  EXPECT_GT(centroid([](const std::uint8_t* p) { return p[1] > 200 && p[0] < 60 && p[2] < 60; },
                     &gx, &gy),
            10u);
  EXPECT_GT(centroid([](const std::uint8_t* p) { return p[0] > 200 && p[2] > 200 && p[1] < 60; },
                     &mx, &my),
            10u);
  EXPECT_LT(gx, 160);
  EXPECT_GT(gy, 120);
  EXPECT_GT(mx, 160);
  EXPECT_LT(my, 120);
  // Base 0.4 x 0.3 m fitted at 0.96 of the height-limited rectangle: the markers sit about
  // 0.4/0.3 x their vertical separation apart horizontally (20 % tolerance for the margins).
  EXPECT_NEAR((mx - gx) / (gy - my), 0.4 / 0.3, 0.27);
  MeshView bad = view;
  bad.markers[0].position.x = std::nan("");
  EXPECT_THROW(OdsRenderer().RenderMeshView(bad, 320, 240), InputError);
}

}  // namespace render_ods_test
}  // namespace nvh
