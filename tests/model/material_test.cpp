#include "model/material.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace nvh {
namespace model_material_test {

Mesh TwoPartMesh() {
  Mesh mesh;
  mesh.nodes = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  mesh.triangles = {{0, 1, 2}, {1, 3, 2}};
  mesh.triangle_part = {0, 1};
  mesh.part_names = {"web", "flange"};
  return mesh;
}

const Material kSteel{210e9, 0.3, 7850, 0.001};

TEST(Material, ResolvesPerPartInMeshOrder) {
  const PartProperties parts = {{"flange", {kSteel, 0.02}}, {"web", {kSteel, 0.01}}};
  const auto props = ResolvePartProperties(TwoPartMesh(), parts);
  ASSERT_EQ(props.size(), 2u);
  EXPECT_EQ(props[0].thickness, 0.01);
  EXPECT_EQ(props[1].thickness, 0.02);
}

TEST(Material, MissingPartNamesThePart) {
  const PartProperties parts = {{"web", {kSteel, 0.01}}};
  try {
    ResolvePartProperties(TwoPartMesh(), parts);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(e.where().find("flange"), std::string::npos);
  }
}

TEST(Material, NonPositiveThicknessNamesThePart) {
  for (double t : {0.0, -0.01}) {
    const PartProperties parts = {{"web", {kSteel, 0.01}}, {"flange", {kSteel, t}}};
    try {
      ResolvePartProperties(TwoPartMesh(), parts);
      FAIL() << "expected InputError";
    } catch (const InputError& e) {
      EXPECT_NE(e.where().find("flange"), std::string::npos);
      EXPECT_NE(e.problem().find("thickness"), std::string::npos);
    }
  }
}

TEST(Material, RejectsBadPoissonRatio) {
  Material bad = kSteel;
  bad.poisson_ratio = 0.5;
  EXPECT_THROW(ValidateMaterial(bad, "x"), InputError);
}

}  // namespace model_material_test
}  // namespace nvh
