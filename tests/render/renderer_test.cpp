#include "render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "core/error.h"
#include "core/paths.h"
#include "core/png.h"
#include "render/gl_context.h"
#include "render/gl_resources.h"
#include "render/golden.h"
#include "render/test_meshes.h"

namespace nvh {
namespace render_renderer_test {

// One renderer for the whole suite: the GL context and the programs are built once.
Renderer& SharedRenderer() {
  static Renderer renderer;
  return renderer;
}

MeshView PlateView(const Mesh& mesh) {
  MeshView view;
  view.mesh = &mesh;
  view.camera = CameraPreset::kIso;
  view.title = "Folded plate";
  return view;
}

// Fraction of pixels that are not pure white: guards against blank or black frames.
double InkFraction(const Image& img) {
  size_t ink = 0;
  for (size_t i = 0; i < img.rgba.size(); i += 4) {
    if (img.rgba[i] != 255 || img.rgba[i + 1] != 255 || img.rgba[i + 2] != 255) ++ink;
  }
  return static_cast<double>(ink) / (img.rgba.size() / 4);
}

TEST(GlContext, CoreProfileFromLlvmpipe) {
  // llvmpipe answers a 3.3 core request with 4.5 core (shared/FACTS.md).
  const std::string version = SharedGlContext().Version();
  EXPECT_NE(version.find("Core Profile"), std::string::npos) << version;
  EXPECT_FALSE(SharedGlContext().Renderer().empty());
  EXPECT_EQ(SharedRenderer().VersionString(), version);
}

TEST(RenderGolden, FoldedPlateIso) {
  const Mesh plate = test::FoldedPlate();
  Renderer& r = SharedRenderer();
  const Image img = r.RenderMeshView(PlateView(plate), 320, 240);
  ASSERT_EQ(img.width, 320);
  ASSERT_EQ(img.height, 240);
  // White background in the corner, a drawn mesh covering a sizeable part of the frame.
  EXPECT_EQ(img.Pixel(0, 239)[0], 255);
  EXPECT_GT(InkFraction(img), 0.15);
  test::ExpectMatchesGolden(img, "folded_plate_iso", r.RendererString(), r.VersionString());
}

TEST(RenderGolden, FoldedPlateColouredDeformed) {
  const Mesh plate = test::FoldedPlate();
  MeshView view = PlateView(plate);
  view.title = "Bending shape, 123.4 Hz";
  view.colour_bar_label = "|u| (µm)";
  view.wireframe_overlay = true;
  for (const Vec3& p : plate.nodes) {
    const double w = 0.03 * std::sin(3.14159265 * p.y / 0.3) * (p.x / 0.4);
    view.displacement.push_back({0, 0, w});
    view.node_scalar.push_back(static_cast<float>(std::abs(w) * 1e3));
  }
  Renderer& r = SharedRenderer();
  const Image img = r.RenderMeshView(view, 320, 240);
  test::ExpectMatchesGolden(img, "folded_plate_coloured", r.RendererString(), r.VersionString());
}

TEST(Render, TwoRendersGiveIdenticalBytes) {
  const Mesh plate = test::FoldedPlate();
  Renderer& r = SharedRenderer();
  const Image a = r.RenderMeshView(PlateView(plate), 320, 240);
  const Image b = r.RenderMeshView(PlateView(plate), 320, 240);
  EXPECT_EQ(a.rgba, b.rgba);
  EXPECT_EQ(EncodePng(a), EncodePng(b));
}

TEST(Render, EveryCameraPresetDrawsSomething) {
  const Mesh cube = test::UnitCube();
  for (CameraPreset preset : {CameraPreset::kIso, CameraPreset::kTop, CameraPreset::kFront,
                              CameraPreset::kLeft, CameraPreset::kRight}) {
    MeshView view;
    view.mesh = &cube;
    view.camera = preset;
    const Image img = SharedRenderer().RenderMeshView(view, 160, 120);
    // An axis view of a unit cube fills a square of ~0.96 x 112 px: 12544 / 19200 = 65 %.
    EXPECT_GT(InkFraction(img), 0.4) << CameraPresetName(preset);
  }
}

TEST(Render, BadInputIsAnErrorNotABlackImage) {
  Mesh empty;
  empty.source = "nothing.obj";
  MeshView view;
  view.mesh = &empty;
  EXPECT_THROW(SharedRenderer().RenderMeshView(view, 320, 240), InputError);
  const Mesh plate = test::FoldedPlate(2, 2);
  view = PlateView(plate);
  view.displacement.assign(plate.nodes.size(), Vec3{0, 0, std::nan("")});
  EXPECT_THROW(SharedRenderer().RenderMeshView(view, 320, 240), InputError);
  view.displacement.clear();
  EXPECT_THROW(SharedRenderer().RenderMeshView(view, 0, 240), InputError);
  Mesh point;  // one triangle collapsed to a point: nothing to fit a camera to
  point.nodes = {{1, 2, 3}, {1, 2, 3}, {1, 2, 3}};
  point.triangles = {{0, 1, 2}};
  MeshView collapsed;
  collapsed.mesh = &point;
  EXPECT_THROW(SharedRenderer().RenderMeshView(collapsed, 320, 240), InputError);
  EXPECT_THROW(SharedRenderer().RenderMeshView(view, 100000, 240), InputError);
}

TEST(Shaders, MissingShaderFileNamesTheFile) {
  const std::filesystem::path empty_dir = std::filesystem::path(NVH_TEST_OUTPUT_DIR) / "no_shaders";
  std::filesystem::create_directories(empty_dir);
  try {
    Renderer r(empty_dir);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mesh_lit.vert"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos) << e.what();
  }
}

TEST(Shaders, CompileErrorCarriesFileAndLog) {
  const std::filesystem::path dir = std::filesystem::path(NVH_TEST_OUTPUT_DIR) / "bad_shaders";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "broken.frag") << "#version 330 core\nvoid main() { undefined_thing = 1; }\n";
  GlContextLock lock;
  try {
    CompileShaderFile(dir / "broken.frag", GL_FRAGMENT_SHADER);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("broken.frag"), std::string::npos) << what;
    EXPECT_NE(what.find("undefined_thing"), std::string::npos) << what;  // the compiler's log
  }
}

TEST(Shaders, ShippedShadersAllCompile) {
  const std::filesystem::path dir = ResourceDir("shaders");
  GlContextLock lock;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const auto ext = entry.path().extension();
    const GLenum stage = ext == ".vert"   ? GL_VERTEX_SHADER
                         : ext == ".geom" ? GL_GEOMETRY_SHADER
                         : ext == ".frag" ? GL_FRAGMENT_SHADER
                                          : 0;
    if (stage == 0) continue;
    glDeleteShader(CompileShaderFile(entry.path(), stage));
  }
}

}  // namespace render_renderer_test
}  // namespace nvh
