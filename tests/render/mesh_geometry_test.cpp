#include "render/mesh_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"
#include "render/test_meshes.h"

namespace nvh {
namespace render_mesh_geometry_test {

TEST(FeatureEdges, CubeHasItsTwelveEdges) {
  // Geometry: a cube has 12 edges; the face diagonals join coplanar triangles and are not drawn.
  const auto edges = FeatureEdges(test::UnitCube(), 30);
  EXPECT_EQ(edges.size(), 12u);
  for (const auto& e : edges) {
    const Vec3 a = test::UnitCube().nodes[e[0]], b = test::UnitCube().nodes[e[1]];
    EXPECT_DOUBLE_EQ(Norm(a - b), 1.0);  // no diagonal (length sqrt 2)
  }
}

TEST(FeatureEdges, FoldedPlateHasBoundaryAndFold) {
  // 8 x 6 quads per leaf: boundary 2*8 + 6 per leaf, plus the 6 fold edges = 4*8 + 3*6 = 50.
  EXPECT_EQ(FeatureEdges(test::FoldedPlate(8, 6), 30).size(), 50u);
  // With a limit above the 90 degree fold, the fold is no longer a feature: 50 - 6.
  EXPECT_EQ(FeatureEdges(test::FoldedPlate(8, 6), 95).size(), 44u);
}

TEST(MeshGeometry, RejectsBadViews) {
  MeshView view;
  EXPECT_THROW(BuildMeshGeometry(view), InputError);  // no mesh
  Mesh empty;
  empty.source = "empty.obj";
  empty.nodes = {{0, 0, 0}};
  view.mesh = &empty;
  try {
    BuildMeshGeometry(view);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("empty.obj"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("no triangles"), std::string::npos);
  }
  const Mesh plate = test::FoldedPlate(2, 2);
  view.mesh = &plate;
  view.displacement.assign(plate.nodes.size(), Vec3{});
  view.displacement[3].y = std::numeric_limits<double>::quiet_NaN();
  try {
    BuildMeshGeometry(view);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("node 3"), std::string::npos) << e.what();
  }
  view.displacement.resize(2);
  EXPECT_THROW(BuildMeshGeometry(view), InputError);  // wrong count
  view.displacement.clear();
  view.node_scalar.assign(plate.nodes.size(), std::numeric_limits<float>::infinity());
  EXPECT_THROW(BuildMeshGeometry(view), InputError);
}

TEST(MeshGeometry, ConstantScalarGetsAUsableRange) {
  const Mesh plate = test::FoldedPlate(2, 2);
  MeshView view;
  view.mesh = &plate;
  view.node_scalar.assign(plate.nodes.size(), 0.0f);  // a zero shape
  const MeshGeometry g = BuildMeshGeometry(view);
  EXPECT_GT(g.scalar_max, g.scalar_min);
  EXPECT_EQ(g.triangles.size(), plate.triangles.size() * 3 * 7);
}

}  // namespace render_mesh_geometry_test
}  // namespace nvh
