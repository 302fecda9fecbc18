// In-plane (membrane) and beam validation.
//  - Cantilevered deep plate under a tip shear load, plane stress: Timoshenko beam deflection
//    delta = P L^3 / (3 E I) + P L / (kappa G A), kappa = 5/6 (Timoshenko & Gere).
//  - Beams: Euler-Bernoulli cantilever omega_n = (beta_n L)^2 sqrt(E I / (rho A L^4)) with
//    beta_n L = 1.8751041, 4.6940911, 7.8547574; Timoshenko simply supported beam, whose exact
//    frequencies solve (kGA k^2 - rho A w^2)(E I k^2 + kGA - rho I w^2) = (kGA k)^2, k = n pi / L
//    (from w = W sin kx, psi = Psi cos kx in the Timoshenko equations).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "model/model_builder.h"
#include "model_test_support.h"

namespace nvh {
namespace model_membrane_beam_test {

const Material kSteel{210e9, 0.3, 7850, 0.0};

double CantileverTipDeflection(int nx, int ny, MembraneKind membrane) {
  const double length = 2.0, depth = 0.2, t = 0.01, load = 1000.0;
  ModelDescription d;
  d.parts["web"] = {kSteel, t};
  d.shell_membrane = membrane;
  StructuralSystem s = BuildModel(test::RectangleMesh(length, depth, nx, ny, "web"), d).system;
  auto all = [](const Vec3&) { return true; };
  for (int dof : {2, 3, 4}) test::AddFixed(s, test::DofsWhere(s, dof, all));
  auto root = [](const Vec3& p) { return p.x < 1e-9; };
  for (int dof : {0, 1, 5}) test::AddFixed(s, test::DofsWhere(s, dof, root));
  // Tip shear as a uniform traction: trapezoidal nodal shares (corners get half).
  auto tip = [&](const Vec3& p) { return p.x > length - 1e-9; };
  const std::vector<int> tip_dofs = test::DofsWhere(s, 1, tip);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(s.dof_count);
  for (int dof : tip_dofs) {
    const double y = s.node_positions[dof / 6].y;
    const bool corner = y < 1e-9 || y > depth - 1e-9;
    f(dof) = load / ny * (corner ? 0.5 : 1.0);
  }
  const Eigen::VectorXd u = test::StaticSolve(s, f);
  double sum = 0;
  for (int dof : tip_dofs) sum += u(dof);
  return sum / tip_dofs.size();
}

TEST(MembraneCantilever, TipShearMatchesTimoshenkoBeam) {
  const double length = 2.0, depth = 0.2, t = 0.01, load = 1000.0;
  const double e = kSteel.youngs_modulus, g = kSteel.ShearModulus();
  const double inertia = t * depth * depth * depth / 12, area = t * depth;
  const double want =
      load * std::pow(length, 3) / (3 * e * inertia) + load * length / (5.0 / 6 * g * area);
  std::vector<double> errors, allman;
  for (int ny : {2, 4, 8}) {
    const double got = CantileverTipDeflection(10 * ny, ny, MembraneKind::kOpt);
    const double got_allman = CantileverTipDeflection(10 * ny, ny, MembraneKind::kAllman);
    std::printf(
        "membrane cantilever %3dx%d: OPT %+.2f%%, Allman %+.2f%% vs Timoshenko beam "
        "%.6e m\n",
        10 * ny, ny, 100 * (got / want - 1), 100 * (got_allman / want - 1), want);
    errors.push_back(std::abs(got / want - 1));
    allman.push_back(std::abs(got_allman / want - 1));
  }
  // OPT: two elements through the depth already carry in-plane bending (a constant-strain
  // triangle is tens of percent stiff here); the clamped root restrains warping, which the beam
  // formula ignores, hence 2% on the coarse and 0.5% on the fine mesh.
  EXPECT_LT(errors[0], 0.02);
  EXPECT_LT(errors[2], 0.005);
  // Allman converges too, more slowly (documented comparison).
  EXPECT_LT(allman[2], allman[1]);
  EXPECT_LT(allman[1], allman[0]);
  EXPECT_LT(allman[2], 0.02);
}

BeamSection SquareSection(double side, double shear_coefficient) {
  BeamSection s;
  s.material = kSteel;
  s.area = side * side;
  s.iy = s.iz = std::pow(side, 4) / 12;
  s.torsion_constant = 0.1406 * std::pow(side, 4);  // square section (Roark)
  s.shear_coefficient_y = s.shear_coefficient_z = shear_coefficient;
  return s;
}

// Beam along x from 0 to length, bending in x-z only (other DOFs held).
StructuralSystem PlanarBeam(double length, const BeamSection& section, int elements) {
  ModelDescription d;
  d.points = {{"a", {0, 0, 0}, true, 0}, {"b", {length, 0, 0}, true, 0}};
  d.beams = {{"beam", "a", "b", section, {0, 1, 0}, elements}};
  StructuralSystem s = BuildModel(Mesh{}, d).system;
  auto all = [](const Vec3&) { return true; };
  for (int dof : {0, 1, 3, 5}) test::AddFixed(s, test::DofsWhere(s, dof, all));
  return s;
}

TEST(Beam, EulerBernoulliCantilever) {
  const double length = 1.0, side = 0.005;  // slender: rotary inertia negligible
  const BeamSection section = SquareSection(side, 0.0);
  StructuralSystem s = PlanarBeam(length, section, 20);
  auto root = [](const Vec3& p) { return p.x < 1e-9; };
  for (int dof : {2, 4}) test::AddFixed(s, test::DofsWhere(s, dof, root));
  const std::vector<double> got = test::LowestFrequenciesHz(s, 3);
  const double beta[3] = {1.8751041, 4.6940911, 7.8547574};
  const double c = std::sqrt(kSteel.youngs_modulus * section.iy /
                             (kSteel.density * section.area * std::pow(length, 4)));
  for (int i = 0; i < 3; ++i) {
    const double want = beta[i] * beta[i] * c / (2 * M_PI);
    // Cubic elements with consistent mass, 20 elements: discretisation error well below 0.05%.
    EXPECT_NEAR(got[i] / want, 1.0, 5e-4) << "mode " << i + 1;
  }
}

TEST(Beam, ThickSimplySupportedShowsTimoshenkoCorrection) {
  const double length = 1.0, side = 0.2, kappa = 5.0 / 6;  // L/h = 5
  const BeamSection section = SquareSection(side, kappa);
  StructuralSystem s = PlanarBeam(length, section, 40);
  auto ends = [&](const Vec3& p) { return p.x < 1e-9 || p.x > length - 1e-9; };
  test::AddFixed(s, test::DofsWhere(s, 2, ends));
  const std::vector<double> got = test::LowestFrequenciesHz(s, 3);
  const double e = kSteel.youngs_modulus, g = kSteel.ShearModulus(), rho = kSteel.density;
  const double a = section.area, i_ = section.iy, kga = kappa * g * a;
  for (int n = 1; n <= 3; ++n) {
    const double k = n * M_PI / length;
    // Quadratic in x = w^2: (rho A)(rho I) x^2 - [rho A (E I k^2 + kGA) + rho I kGA k^2] x
    //                        + E I kGA k^4 = 0; the lower root is the bending branch.
    const double qa = rho * a * rho * i_;
    const double qb = -(rho * a * (e * i_ * k * k + kga) + rho * i_ * kga * k * k);
    const double qc = e * i_ * kga * std::pow(k, 4);
    const double x = (-qb - std::sqrt(qb * qb - 4 * qa * qc)) / (2 * qa);
    const double want = std::sqrt(x) / (2 * M_PI);
    const double euler = k * k * std::sqrt(e * i_ / (rho * a)) / (2 * M_PI);
    std::printf("Timoshenko SS beam mode %d: FE %.3f Hz, exact %.3f Hz, Euler-Bernoulli %.3f Hz\n",
                n, got[n - 1], want, euler);
    // 40 elements with exact static interpolation: discretisation error far below 0.1%.
    EXPECT_NEAR(got[n - 1] / want, 1.0, 1e-3) << "mode " << n;
    // The correction is real: at L/h = 5 shear and rotary inertia lower mode 1 by > 3%.
    EXPECT_LT(got[n - 1] / euler, 0.97) << "mode " << n;
  }
}

}  // namespace model_membrane_beam_test
}  // namespace nvh
