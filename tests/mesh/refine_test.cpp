// Uniform 1-to-4 refinement: counts, conserved area and orientation, kept parts and node
// indices, midpoints shared across parts, bad levels.
#include <gtest/gtest.h>

#include "core/error.h"
#include "mesh/refine.h"

namespace nvh {
namespace mesh_refine_test {

// Two parts meeting at the edge x = 0..1, y = 0 (a 90-degree fold), one node set.
Mesh Fold() {
  Mesh m;
  m.source = "fold";
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {1, 0, 1}, {0, 0, 1}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 4, 1}, {0, 5, 4}};
  m.triangle_part = {0, 0, 1, 1};
  m.part_names = {"flange", "web"};
  return m;
}

Vec3 Normal(const Mesh& m, size_t t) {
  const auto& [a, b, c] = m.triangles[t];
  return Cross(m.nodes[b] - m.nodes[a], m.nodes[c] - m.nodes[a]);
}

TEST(RefineMesh, SplitsEveryTriangleIntoFourKeepingAreaPartsAndOrientation) {
  const Mesh base = Fold();
  for (int levels : {1, 2}) {
    const Mesh r = RefineMesh(base, levels, "test");
    const size_t factor = levels == 1 ? 4 : 16;
    ASSERT_EQ(r.triangles.size(), factor * base.triangles.size());
    // Nodes: V + E per level (every edge gets one midpoint, shared by its triangles; the fold's
    // edge 0-1 is one edge of both parts). Level 1: 6 + 9 edges; level 2: 15 + 30 edges.
    EXPECT_EQ(r.nodes.size(), levels == 1 ? 15u : 45u);
    for (size_t i = 0; i < base.nodes.size(); ++i) EXPECT_EQ(Norm(r.nodes[i] - base.nodes[i]), 0.0);
    std::array<double, 2> area{};
    for (size_t t = 0; t < r.triangles.size(); ++t) {
      const size_t parent = t / factor;
      EXPECT_EQ(r.triangle_part[t], base.triangle_part[parent]);
      // Same orientation as the parent: normals point the same way.
      EXPECT_GT(Dot(Normal(r, t), Normal(base, parent)), 0.0) << t;
      area[static_cast<size_t>(r.triangle_part[t])] += 0.5 * Norm(Normal(r, t));
    }
    EXPECT_NEAR(area[0], 1.0, 1e-14);
    EXPECT_NEAR(area[1], 1.0, 1e-14);
  }
  EXPECT_EQ(RefineMesh(base, 0, "test").triangles, base.triangles);
}

TEST(RefineMesh, SameInputSameNumberingAndBadLevelsNamed) {
  EXPECT_EQ(RefineMesh(Fold(), 2, "x").triangles, RefineMesh(Fold(), 2, "x").triangles);
  for (int bad : {-1, 7}) {
    try {
      RefineMesh(Fold(), bad, "scenario.toml:3:mesh[0].refine");
      ADD_FAILURE() << bad << " levels accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("mesh[0].refine"), std::string::npos) << e.what();
    }
  }
}

}  // namespace mesh_refine_test
}  // namespace nvh
