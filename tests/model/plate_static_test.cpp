// Static plate bending of the shell triangle's bending parts: the simply supported rectangle
// under uniform pressure, centre deflection against Navier's double series. It checks the
// stiffness alone (no mass), which the modal tests cannot separate from the lumped mass.
// Kirchhoff: w = sum over odd m, n of q_mn / (D k^4) sin(m pi x / a) sin(n pi y / b), with
// q_mn = 16 q / (pi^2 m n) and k^2 = pi^2 (m^2 / a^2 + n^2 / b^2). Mindlin, hard support (w and
// the tilt along the edge held): each term is multiplied by 1 + D k^2 / (5/6 G t), the exact
// Navier solution of the Reissner-Mindlin plate with shear factor 5/6.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include "model/model_builder.h"
#include "model/shell_triangle.h"
#include "model_test_support.h"

namespace nvh {
namespace model_plate_static_test {

const Material kSteel{210e9, 0.3, 7850, 0.0};

double NavierCentreDeflection(double a, double b, double t, bool mindlin) {
  const double e = kSteel.youngs_modulus, nu = kSteel.poisson_ratio;
  const double d = e * t * t * t / (12 * (1 - nu * nu));
  const double shear = 5.0 / 6.0 * e / (2 * (1 + nu)) * t;
  double w = 0;
  // Terms fall as 1 / (m n k^4): 200 x 200 odd terms leave < 1e-9 of the sum.
  for (int m = 1; m < 400; m += 2) {
    for (int n = 1; n < 400; n += 2) {
      const double k2 = M_PI * M_PI * (m * m / (a * a) + n * n / (b * b));
      const double sign = ((m - 1) / 2 + (n - 1) / 2) % 2 == 0 ? 1 : -1;  // sin(m pi/2) sin(n pi/2)
      w += sign * 16 / (M_PI * M_PI * m * n) / (d * k2 * k2) * (mindlin ? 1 + d * k2 / shear : 1);
    }
  }
  return w;
}

// Centre deflection (m) under 1 Pa on an nx x (3 nx / 4) mesh, nodal loads q A / 3 per element.
double CentreDeflectionFe(double a, double b, int nx, double t, BendingKind bending, bool hard) {
  const int ny = nx * 3 / 4;
  const Mesh mesh = test::RectangleMesh(a, b, nx, ny);
  ModelDescription d;
  d.parts["plate"] = {kSteel, t};
  d.shell_bending = bending;
  StructuralSystem s = BuildModel(mesh, d).system;
  auto all = [](const Vec3&) { return true; };
  for (int dof : {0, 1, 5}) test::AddFixed(s, test::DofsWhere(s, dof, all));
  auto across_x = [&](const Vec3& p) { return p.x < 1e-9 || p.x > a - 1e-9; };
  auto across_y = [&](const Vec3& p) { return p.y < 1e-9 || p.y > b - 1e-9; };
  test::AddFixed(s,
                 test::DofsWhere(s, 2, [&](const Vec3& p) { return across_x(p) || across_y(p); }));
  if (hard) {
    test::AddFixed(s, test::DofsWhere(s, 3, across_x));
    test::AddFixed(s, test::DofsWhere(s, 4, across_y));
  }
  Eigen::VectorXd load = Eigen::VectorXd::Zero(s.dof_count);
  for (const auto& tri : mesh.triangles) {
    const std::array<Vec3, 3> nodes{mesh.nodes[tri[0]], mesh.nodes[tri[1]], mesh.nodes[tri[2]]};
    for (int i = 0; i < 3; ++i) load(6 * tri[i] + 2) += TriangleArea(nodes) / 3;
  }
  const Eigen::VectorXd u = test::StaticSolve(s, load);
  return u(6 * ((ny / 2) * (nx + 1) + nx / 2) + 2);
}

// The DKMT's centre deflection on 8x6, 16x12, 32x24: second-order convergence, the Richardson
// extrapolation of the two finer meshes on the series value, the finest within 0.2 %.
void ExpectDkmtCentreDeflectionConverges(double t, bool hard) {
  const double a = 1.0, b = 0.75;
  const double want = NavierCentreDeflection(a, b, t, hard);
  std::vector<double> err;
  for (int nx : {8, 16, 32}) {
    const double got = CentreDeflectionFe(a, b, nx, t, BendingKind::kDkmt, hard);
    err.push_back(got / want - 1);
    std::printf("DKMT SS plate t=%.3f %2dx%2d centre deflection %.6e m, Navier %.6e m (%+.3f%%)\n",
                t, nx, nx * 3 / 4, got, want, 100 * err.back());
  }
  // Linear curvatures and the lumped load: O(h^2); the issue asks for an order above 0.5.
  for (int m = 0; m < 2; ++m) EXPECT_GT(std::log2(err[m] / err[m + 1]), 1.5) << m;
  // What Richardson (p = 2) leaves is of higher order than the 32x24 error (< 0.2 %).
  EXPECT_LT(std::abs((4 * err[2] - err[1]) / 3), 5e-4);
  EXPECT_LT(std::abs(err[2]), 2e-3);
}

// Thick (t / a = 0.1): shear adds 7 % to Kirchhoff's deflection here (checked, so that a
// Kirchhoff element fails); against Mindlin's series.
TEST(PlateStatic, DkmtThickSimplySupportedCentreDeflection) {
  const double t = 0.1;
  EXPECT_GT(NavierCentreDeflection(1.0, 0.75, t, true),
            1.05 * NavierCentreDeflection(1.0, 0.75, t, false));
  ExpectDkmtCentreDeflectionConverges(t, true);
}

// Thin (t / a = 0.002, soft support): against Kirchhoff's series.
TEST(PlateStatic, DkmtThinSimplySupportedCentreDeflection) {
  ExpectDkmtCentreDeflectionConverges(0.002, false);
}

}  // namespace model_plate_static_test
}  // namespace nvh
