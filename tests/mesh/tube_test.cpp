// Tubes along polylines (mesh/tube.h): counts, parts, ring radius, and the node-to-point map.
#include "mesh/tube.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace nvh {
namespace mesh_tube_test {

TEST(TubeMesh, RingsSitAtTheRadiusAroundTheirPoints) {
  const std::vector<TubeLine> lines = {{"a", {{0, 0, 0}, {1, 0, 0}, {2, 0.5, 0}}, 0.1},
                                       {"b", {{0, 0, 1}, {0, 0, 2}}, 0.2}};
  const int sides = 6;
  const TubeMesh t = MakeTubeMesh(lines, sides);
  ASSERT_EQ(t.mesh.nodes.size(), size_t((3 + 2) * sides));
  // Per line: 2 triangles per side per segment, and two end caps of sides - 2 triangles.
  EXPECT_EQ(t.mesh.triangles.size(), size_t(2 * sides * (2 + 1) + 2 * 2 * (sides - 2)));
  EXPECT_EQ(t.mesh.part_names, (std::vector<std::string>{"a", "b"}));
  ASSERT_EQ(t.line_of_node.size(), t.mesh.nodes.size());
  for (size_t i = 0; i < t.mesh.nodes.size(); ++i) {
    const TubeLine& l = lines[static_cast<size_t>(t.line_of_node[i])];
    const Vec3& p = l.points[static_cast<size_t>(t.point_of_node[i])];
    EXPECT_NEAR(Norm(t.mesh.nodes[i] - p), l.radius, 1e-12);
  }
  for (const auto& tri : t.mesh.triangles) {
    for (int v : tri) {
      EXPECT_GE(v, 0);
      EXPECT_LT(v, static_cast<int>(t.mesh.nodes.size()));
    }
  }
}

TEST(TubeMesh, RejectsDegenerateLines) {
  EXPECT_THROW(MakeTubeMesh({{"a", {{0, 0, 0}}, 0.1}}), InputError);
  EXPECT_THROW(MakeTubeMesh({{"a", {{0, 0, 0}, {0, 0, 0}}, 0.1}}), InputError);
  EXPECT_THROW(MakeTubeMesh({{"a", {{0, 0, 0}, {1, 0, 0}}, 0}}), InputError);
}

}  // namespace mesh_tube_test
}  // namespace nvh
