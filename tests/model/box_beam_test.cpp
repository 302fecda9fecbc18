// A cantilevered thin-walled box beam of flat shells: its webs carry bending as membrane action
// (FACTS.md, "Shell elements"), the case where constant-strain membranes fail. Reference: the
// first bending mode about each axis of a Timoshenko beam with the thin-walled section's
// properties (mid-line formulas; shear area = the walls parallel to the load), computed with
// the beam element that Beam.* validates against closed forms. Independent of the shell code.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "model/model_builder.h"
#include "model_test_support.h"

namespace nvh {
namespace model_box_beam_test {

const Material kSteel{210e9, 0.3, 7850, 0.0};
constexpr double kLength = 2.0, kWidth = 0.1, kHeight = 0.2, kWall = 0.005;

// First bending frequency of the equivalent cantilevered Timoshenko beam, x-z plane when
// `strong` (webs of height kHeight resist), else x-y.
double BeamReference(bool strong) {
  const double t = kWall, b = kWidth, h = kHeight;
  BeamSection s;
  s.material = kSteel;
  s.area = 2 * (b + h) * t;
  s.iy = 2 * t * h * h * h / 12 + 2 * b * t * (h / 2) * (h / 2);  // about y: bending in x-z
  s.iz = 2 * t * b * b * b / 12 + 2 * h * t * (b / 2) * (b / 2);
  s.torsion_constant = 4 * (b * h) * (b * h) * t / (2 * (b + h));  // Bredt
  s.shear_coefficient_z = 2 * h * t / s.area;
  s.shear_coefficient_y = 2 * b * t / s.area;
  ModelDescription d;
  d.points = {{"root", {0, 0, 0}, true, 0}, {"tip", {kLength, 0, 0}, true, 0}};
  d.beams = {{"beam", "root", "tip", s, {0, 1, 0}, 40}};
  d.fixed = {{"root"}};
  StructuralSystem sys = BuildModel(Mesh{}, d).system;
  auto all = [](const Vec3&) { return true; };
  // Keep one bending plane: x-z uses (uz, ry), x-y uses (uy, rz).
  const std::vector<int> held =
      strong ? std::vector<int>{0, 1, 3, 5} : std::vector<int>{0, 2, 3, 4};
  for (int dof : held) test::AddFixed(sys, test::DofsWhere(sys, dof, all));
  return test::LowestFrequenciesHz(sys, 1)[0];
}

TEST(BoxBeam, CantileverBendingMatchesBeamTheory) {
  const double weak = BeamReference(false), strong = BeamReference(true);
  ModelDescription d;
  for (const char* part : {"flange_bottom", "web_left", "flange_top", "web_right"})
    d.parts[part] = {kSteel, kWall};
  std::vector<double> errors;
  for (int n : {1, 2, 3}) {
    StructuralSystem s =
        BuildModel(test::TubeMesh(kLength, kWidth, kHeight, 10 * n, 2 * n, 4 * n), d).system;
    auto root = [](const Vec3& p) { return p.x < 1e-9; };
    for (int dof = 0; dof < 6; ++dof) test::AddFixed(s, test::DofsWhere(s, dof, root));
    const std::vector<double> f = test::LowestFrequenciesHz(s, 2);
    std::printf("box beam %3dx%2d: bending %.3f Hz (beam %.3f), %.3f Hz (beam %.3f)\n", 10 * n,
                12 * n, f[0], weak, f[1], strong);
    errors.push_back(std::max(std::abs(f[0] / weak - 1), std::abs(f[1] / strong - 1)));
  }
  // Two and four elements across flange and web on the coarse mesh: membrane bending of the webs
  // is already captured; the clamped root's warping restraint and shear lag, absent from beam
  // theory, leave a few tenths of a percent, hence 1% on the finest mesh.
  EXPECT_LT(errors[0], 0.03);
  EXPECT_LT(errors[2], 0.01);
}

}  // namespace model_box_beam_test
}  // namespace nvh
