// Element-level checks of the flat shell triangle: rigid-body modes, membrane and bending patch
// tests against exact linear / quadratic fields, frame invariance, and the DKMT's thin (DKT) and
// thick (MITC3) limits. Expected values are the exact fields themselves (a consistent element must
// reproduce them to round-off).
#include "model/shell_triangle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <Eigen/Geometry>

namespace nvh {
namespace model_shell_triangle_test {

const ShellSection kSection{210e9, 0.3, 7850, 0.01, 0.1};

std::array<Vec3, 3> SkewTriangle() {
  return {Vec3{0.1, 0.2, 0.3}, {1.3, 0.4, 0.1}, {0.5, 1.1, 0.7}};
}

void ExpectSixRigidBodyModes(const ShellSection& section) {
  const ShellElementMatrices e = ShellTriangle(SkewTriangle(), section);
  EXPECT_LT((e.stiffness - e.stiffness.transpose()).norm(), 1e-9 * e.stiffness.norm());
  // Dynamic-size solvers throughout: the fixed-size ones cost this file most of its compile time.
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(e.stiffness));
  const auto& ev = es.eigenvalues();
  const double top = ev(17);
  // Round-off on an 18x18 with entries ~1e9 leaves zero modes near 1e-12 relative; the softest
  // elastic mode (drilling penalty, thin plate bending) stays above 1e-9 relative.
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(ev(i)), 1e-11 * top) << i;
  EXPECT_GT(ev(6), 1e-9 * top);
}

void ExpectRigidMotionsCarryNoForce(const ShellSection& section) {
  const auto nodes = SkewTriangle();
  const ShellElementMatrices e = ShellTriangle(nodes, section);
  const Vec3 omega{0.3, -0.7, 0.5}, trans{1.0, 2.0, -0.5};
  Vector18 u;
  for (int n = 0; n < 3; ++n) {
    const Vec3 d = trans + Cross(omega, nodes[n]);
    u.segment<3>(6 * n) << d.x, d.y, d.z;
    u.segment<3>(6 * n + 3) << omega.x, omega.y, omega.z;
  }
  // Forces relative to the stiffness scale times the motion: round-off only.
  EXPECT_LT((e.stiffness * u).norm(), 1e-12 * e.stiffness.norm() * u.norm());
}

void ExpectInvariantUnderRotation(const ShellSection& section) {
  const auto nodes = SkewTriangle();
  const Eigen::Matrix3d q =
      Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  std::array<Vec3, 3> rotated;
  for (int n = 0; n < 3; ++n) {
    const Eigen::Vector3d p = q * Eigen::Vector3d(nodes[n].x, nodes[n].y, nodes[n].z);
    rotated[n] = {p.x(), p.y(), p.z()};
  }
  const Matrix18 k = ShellTriangle(nodes, section).stiffness;
  const Matrix18 kr = ShellTriangle(rotated, section).stiffness;
  Matrix18 t = Matrix18::Zero();
  for (int b = 0; b < 6; ++b) t.block<3, 3>(3 * b, 3 * b) = q;
  EXPECT_LT((kr - t * k * t.transpose()).norm(), 1e-10 * k.norm());
}

// Moving the element (rotation plus translation) or relabelling its nodes cyclically (which
// changes its local frame) must give the same stiffness, up to the DOF renumbering, and hence
// the same eigenvalues.
void ExpectSameStiffnessWhenMovedOrRelabelled(const ShellSection& section) {
  const auto nodes = SkewTriangle();
  const Eigen::Matrix3d q =
      Eigen::AngleAxisd(-2.1, Eigen::Vector3d(-0.4, 1, 0.7).normalized()).toRotationMatrix();
  const Eigen::Vector3d shift(5.0, -3.0, 2.0);
  std::array<Vec3, 3> moved, relabelled;
  for (int n = 0; n < 3; ++n) {
    const Eigen::Vector3d p = q * Eigen::Vector3d(nodes[n].x, nodes[n].y, nodes[n].z) + shift;
    moved[n] = {p.x(), p.y(), p.z()};
    relabelled[n] = nodes[(n + 1) % 3];
  }
  const Matrix18 k = ShellTriangle(nodes, section).stiffness;
  const Matrix18 km = ShellTriangle(moved, section).stiffness;
  const Matrix18 kr = ShellTriangle(relabelled, section).stiffness;
  using Values = Eigen::VectorXd;
  const Values ev =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Eigen::MatrixXd(k)).eigenvalues();
  const Values evm =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Eigen::MatrixXd(km)).eigenvalues();
  EXPECT_LT((evm - ev).norm(), 1e-10 * ev(17));
  // Node n of `relabelled` is node n + 1 of the original.
  Matrix18 p = Matrix18::Zero();
  for (int n = 0; n < 3; ++n) p.block<6, 6>(6 * n, 6 * ((n + 1) % 3)).setIdentity();
  EXPECT_LT((kr - p * k * p.transpose()).norm(), 1e-10 * k.norm());
}

TEST(ShellTriangle, ExactlySixRigidBodyModes) {
  ExpectSixRigidBodyModes(kSection);
}
TEST(ShellTriangle, RigidMotionsCarryNoForce) {
  ExpectRigidMotionsCarryNoForce(kSection);
}
TEST(ShellTriangle, InvariantUnderRotation) {
  ExpectInvariantUnderRotation(kSection);
}

// The Mindlin bending variant: symmetric, exactly six zero modes, rigid motions force-free (the
// tied edge shear of a rigid rotation vanishes), frame-invariant.
TEST(ShellTriangle, MindlinBendingRigidModesAndInvariance) {
  ShellSection section = kSection;
  section.bending = BendingKind::kMindlin;
  ExpectSixRigidBodyModes(section);
  ExpectRigidMotionsCarryNoForce(section);
  ExpectInvariantUnderRotation(section);
}

// Pure transverse shear: w = x with zero rotations is a constant shear gamma_x = 1, for which
// the tied edge field is exact, so the energy is 5/6 G t' A (t' the stabilised thickness).
TEST(ShellTriangle, MindlinConstantShearEnergy) {
  ShellSection section = kSection;
  section.bending = BendingKind::kMindlin;
  LocalXY xy;
  xy << 0, 0, 0.4, 0.05, 0.1, 0.3;
  const Matrix9 k = MindlinBendingStiffness(xy, section);
  Eigen::Matrix<double, 9, 1> u = Eigen::Matrix<double, 9, 1>::Zero();
  for (int i = 0; i < 3; ++i) u(3 * i) = xy(i, 0);
  const double area = 0.5 * (0.4 * 0.3 - 0.1 * 0.05);
  const double longest = std::hypot(0.4, 0.05);  // edge 1-2
  const double t = section.thickness, g = 210e9 / 2.6;
  const double want = 5.0 / 6.0 * g * t * t * t / (t * t + 0.1 * longest * longest) * area;
  EXPECT_NEAR(u.dot(k * u), want, 1e-10 * want);
}

// Five-node patch: distorted square with an interior node, four triangles (local 2-D).
struct Patch {
  std::vector<Eigen::Vector2d> nodes{{0, 0}, {2, 0}, {2.2, 1.8}, {-0.1, 2.1}, {0.8, 0.7}};
  std::vector<std::array<int, 3>> tris{{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  LocalXY Xy(const std::array<int, 3>& t) const {
    LocalXY xy;
    for (int i = 0; i < 3; ++i) xy.row(i) = nodes[t[i]].transpose();
    return xy;
  }
};

using ElementFn = Matrix9 (*)(const LocalXY&, const ShellSection&);

// Assembles the patch with 3 DOFs per node, prescribes the exact field at the four outer nodes
// and returns the interior node's computed DOFs.
Eigen::Vector3d SolveInterior(ElementFn fn, const Patch& patch, const Eigen::VectorXd& exact,
                              const ShellSection& section = kSection) {
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(15, 15);
  for (const auto& t : patch.tris) {
    const Matrix9 ke = fn(patch.Xy(t), section);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) k.block<3, 3>(3 * t[i], 3 * t[j]) += ke.block<3, 3>(3 * i, 3 * j);
  }
  const Eigen::Matrix3d kii = k.block<3, 3>(12, 12);
  const Eigen::Vector3d rhs = -k.block(12, 0, 3, 12) * exact.head(12);
  return kii.ldlt().solve(rhs);
}

class MembranePatch : public ::testing::TestWithParam<ElementFn> {};

TEST_P(MembranePatch, ConstantStrain) {
  const ElementFn membrane = GetParam();
  Patch patch;
  // u = 1e-3 (1 + 2x + 3y), v = 1e-3 (-1 + 0.5x - 1.5y); rotation r = (v,x - u,y)/2.
  Eigen::VectorXd exact(15);
  for (int n = 0; n < 5; ++n) {
    const double x = patch.nodes[n].x(), y = patch.nodes[n].y();
    exact.segment<3>(3 * n) << 1e-3 * (1 + 2 * x + 3 * y), 1e-3 * (-1 + 0.5 * x - 1.5 * y),
        1e-3 * (0.5 - 3) / 2;
  }
  const Eigen::Vector3d got = SolveInterior(membrane, patch, exact);
  EXPECT_LT((got - exact.tail<3>()).norm(), 1e-12);
  // Strain energy of one element equals (1/2) A eps^T D t eps.
  const LocalXY xy = patch.Xy(patch.tris[1]);
  Eigen::Matrix<double, 9, 1> ue;
  for (int i = 0; i < 3; ++i) ue.segment<3>(3 * i) = exact.segment<3>(3 * patch.tris[1][i]);
  const double e = kSection.youngs_modulus, nu = kSection.poisson_ratio;
  const double ex = 2e-3, ey = -1.5e-3, gxy = 3.5e-3;
  const double area = 0.5 * std::abs((xy(1, 0) - xy(0, 0)) * (xy(2, 1) - xy(0, 1)) -
                                     (xy(2, 0) - xy(0, 0)) * (xy(1, 1) - xy(0, 1)));
  const double energy = 0.5 * area * kSection.thickness * e / (1 - nu * nu) *
                        (ex * ex + ey * ey + 2 * nu * ex * ey + (1 - nu) / 2 * gxy * gxy);
  EXPECT_NEAR(0.5 * ue.dot(membrane(xy, kSection) * ue), energy, 1e-10 * energy);
}

INSTANTIATE_TEST_SUITE_P(ShellTriangle, MembranePatch,
                         ::testing::Values(&OptMembraneStiffness, &AllmanMembraneStiffness));

// A lone membrane triangle has exactly three zero-energy modes (two translations, one rotation).
TEST(ShellTriangle, MembraneHasThreeZeroModes) {
  LocalXY xy;
  xy << 0, 0, 1.3, 0.2, 0.4, 0.9;
  for (ElementFn fn : {&OptMembraneStiffness, &AllmanMembraneStiffness}) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(fn(xy, kSection)));
    const double top = es.eigenvalues()(8);
    for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(es.eigenvalues()(i)), 1e-12 * top);
    EXPECT_GT(es.eigenvalues()(3), 1e-6 * top);
  }
}

// Constant curvature: w = a x^2 + b x y + c y^2 + d x + f with rx = dw/dy, ry = -dw/dx (no
// transverse shear); the interior node must come out exact and one element's energy must be the
// plate's bending energy (1/2) A D (kx^2 + ky^2 + 2 nu kx ky + (1 - nu)/2 kxy^2).
void ExpectConstantCurvaturePatch(ElementFn fn, const ShellSection& section) {
  Patch patch;
  const double a = 0.3, b = -0.2, c = 0.45, d = 0.1, f = 0.05;
  Eigen::VectorXd exact(15);
  for (int n = 0; n < 5; ++n) {
    const double x = patch.nodes[n].x(), y = patch.nodes[n].y();
    exact.segment<3>(3 * n) << a * x * x + b * x * y + c * y * y + d * x + f, b * x + 2 * c * y,
        -(2 * a * x + b * y + d);
  }
  const Eigen::Vector3d got = SolveInterior(fn, patch, exact, section);
  EXPECT_LT((got - exact.tail<3>()).norm(), 1e-12);
  const LocalXY xy = patch.Xy(patch.tris[2]);
  Eigen::Matrix<double, 9, 1> ue;
  for (int i = 0; i < 3; ++i) ue.segment<3>(3 * i) = exact.segment<3>(3 * patch.tris[2][i]);
  const double e = section.youngs_modulus, nu = section.poisson_ratio, t = section.thickness;
  const double kx = 2 * a, ky = 2 * c, kxy = 2 * b;
  const double area = 0.5 * std::abs((xy(1, 0) - xy(0, 0)) * (xy(2, 1) - xy(0, 1)) -
                                     (xy(2, 0) - xy(0, 0)) * (xy(1, 1) - xy(0, 1)));
  const double dplate = e * t * t * t / (12 * (1 - nu * nu));
  const double energy =
      0.5 * area * dplate * (kx * kx + ky * ky + 2 * nu * kx * ky + (1 - nu) / 2 * kxy * kxy);
  EXPECT_NEAR(0.5 * ue.dot(fn(xy, section) * ue), energy, 1e-10 * energy);
}

TEST(ShellTriangle, BendingPatchTestConstantCurvature) {
  ExpectConstantCurvaturePatch(&DktBendingStiffness, kSection);
}

TEST(ShellTriangle, LumpedMassSumsToPlateMass) {
  const auto nodes = SkewTriangle();
  const ShellElementMatrices e = ShellTriangle(nodes, kSection);
  const double m = kSection.density * kSection.thickness * TriangleArea(nodes);
  EXPECT_NEAR(e.lumped_mass(0) + e.lumped_mass(6) + e.lumped_mass(12), m, 1e-12 * m);
  EXPECT_NEAR(e.area, TriangleArea(nodes), 1e-12);
}

}  // namespace model_shell_triangle_test
}  // namespace nvh

namespace nvh {
namespace model_shell_triangle_test {

// The discrete Kirchhoff-Mindlin triangle (DKMT, BendingKind::kDkmt). A thin section (kSection,
// t = 0.01 m on triangles of about 1 m: phi_e ~ 1e-4) and a thick one (t = 0.4 m: phi_e 0.3-1.2,
// bending and shear energies of one order).
ShellSection DkmtSection(double thickness) {
  ShellSection s = kSection;
  s.thickness = thickness;
  s.bending = BendingKind::kDkmt;
  return s;
}

double ShortestEdge(const LocalXY& xy) {
  double l = 1e300;
  for (int e = 0; e < 3; ++e) l = std::min(l, (xy.row((e + 1) % 3) - xy.row(e)).norm());
  return l;
}

double Phi(double t, double l) {
  return 2 / (5.0 / 6.0 * (1 - kSection.poisson_ratio)) * (t / l) * (t / l);
}

TEST(ShellTriangle, DkmtRigidModesAndInvariance) {
  for (double t : {0.01, 0.4}) {
    SCOPED_TRACE(t);
    const ShellSection section = DkmtSection(t);
    ExpectSixRigidBodyModes(section);
    ExpectRigidMotionsCarryNoForce(section);
    ExpectInvariantUnderRotation(section);
    ExpectSameStiffnessWhenMovedOrRelabelled(section);
  }
}

// A free patch of four DKMT shells (the five-node patch, interior node lifted 0.3 m out of the
// plane so that membrane and bending couple) has exactly six zero modes: no mechanism.
TEST(ShellTriangle, DkmtFreePatchHasSixZeroModes) {
  const Patch patch;
  for (double t : {0.01, 0.4}) {
    SCOPED_TRACE(t);
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(30, 30);
    for (const auto& tri : patch.tris) {
      std::array<Vec3, 3> nodes;
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector2d& p = patch.nodes[tri[i]];
        nodes[i] = {p.x(), p.y(), tri[i] == 4 ? 0.3 : 0.0};
      }
      const Matrix18 ke = ShellTriangle(nodes, DkmtSection(t)).stiffness;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          k.block<6, 6>(6 * tri[i], 6 * tri[j]) += ke.block<6, 6>(6 * i, 6 * j);
    }
    const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(k).eigenvalues();
    // As for one element: round-off zero modes (~1e-16 of the largest), the softest elastic mode
    // (thin-plate bending) many decades above them.
    for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(ev(i)), 1e-11 * ev(29)) << i;
    EXPECT_GT(ev(6), 1e-9 * ev(29));
  }
}

// Constant curvature carries no transverse shear (every edge's w,s + beta_s vanishes), so the
// DKMT passes the bending patch test at any thickness: thin, and t = 0.5 m on the 2 m patch.
TEST(ShellTriangle, DkmtPatchTestConstantCurvature) {
  for (double t : {0.01, 0.5}) {
    SCOPED_TRACE(t);
    ExpectConstantCurvaturePatch(&DkmtBendingStiffness, DkmtSection(t));
  }
}

// Thin limit: with phi_e -> 0 the DKMT is the DKT (Katili 1993): same quadratic rotations, the
// edges' discrete Kirchhoff constraint. The difference is O(phi), so it falls as t^2.
TEST(ShellTriangle, DkmtTendsToDktWhenThin) {
  LocalXY xy;
  xy << 0, 0, 1.3, 0.2, 0.4, 0.9;
  double previous = 0;
  for (double t : {1e-2, 1e-3, 1e-4}) {
    const ShellSection section = DkmtSection(t);
    const Matrix9 dkt = DktBendingStiffness(xy, section);
    const double diff = (DkmtBendingStiffness(xy, section) - dkt).norm() / dkt.norm();
    // O(phi) with a constant of order one: the bubbles scale by 1 / (1 + phi), the shear energy
    // added is (phi / (1 + phi))^2 5/6 G t ~ phi D / l^2.
    EXPECT_LT(diff, 2 * Phi(t, ShortestEdge(xy))) << t;
    // ... and it falls as t^2 (a tenth of the thickness: a hundredth, within 20 %).
    if (previous > 0) {
      EXPECT_NEAR(diff / previous, 0.01, 0.002) << t;
    }
    previous = diff;
  }
}

// Thick limit: with phi_e -> infinity the bubbles vanish and the edge shear becomes the MITC3 tied
// shear (Katili et al. 2019: DKMT and MITC3 coincide for very thick plates), so the DKMT meets the
// MITC3-type Mindlin triangle, whose stabilisation factor t^2 / (t^2 + 0.1 h^2) also tends to 1.
// Both differences are O((l / t)^2). In that limit the constant shear state w = x, beta = 0 has
// the exact shear energy 5/6 G t A.
TEST(ShellTriangle, DkmtTendsToMitc3WhenThick) {
  LocalXY xy;
  xy << 0, 0, 1.3, 0.2, 0.4, 0.9;
  const double area = 0.5 * (1.3 * 0.9 - 0.4 * 0.2), longest = std::hypot(1.3, 0.2);
  Eigen::Matrix<double, 9, 1> u = Eigen::Matrix<double, 9, 1>::Zero();
  for (int i = 0; i < 3; ++i) u(3 * i) = xy(i, 0);
  double previous = 0;
  for (double t : {10.0, 100.0}) {
    const ShellSection section = DkmtSection(t);
    const Matrix9 mitc = MindlinBendingStiffness(xy, section);
    const Matrix9 dkmt = DkmtBendingStiffness(xy, section);
    const double diff = (dkmt - mitc).norm() / mitc.norm();
    // O(1 / phi) = O((l / t)^2) from both sides, constants of order one.
    EXPECT_LT(diff, 3 / Phi(t, longest)) << t;
    if (previous > 0) {
      EXPECT_NEAR(diff / previous, 0.01, 0.002) << t;
    }
    previous = diff;
    // Constant shear gamma = (1, 0): the energy falls short of 5/6 G t A by the shear lost to
    // the bubble, phi / (1 + phi) on each edge, plus the bubble's bending: O(1 / phi).
    const double shear = 5.0 / 6.0 * 210e9 / 2.6 * t * area;
    EXPECT_NEAR(u.dot(dkmt * u) / shear, 1, 2 / Phi(t, longest)) << t;
  }
}

}  // namespace model_shell_triangle_test
}  // namespace nvh
