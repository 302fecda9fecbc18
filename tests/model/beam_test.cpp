// Element-level checks of the Timoshenko beam and of the constraint reduction: rigid-body modes,
// mass of a rigid translation (rho A L), the orientation vector, and rigid-link kinematics.
#include "model/beam.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "core/error.h"
#include "model/constraints.h"

namespace nvh {
namespace model_beam_test {

BeamSection Section() {
  BeamSection s;
  s.material = {210e9, 0.3, 7850, 0.01};
  s.area = 3e-3;
  s.iy = 4e-6;
  s.iz = 9e-6;
  s.torsion_constant = 5e-6;
  return s;
}

Eigen::Matrix<double, 12, 1> RigidMotion(const Vec3& p1, const Vec3& p2, const Vec3& t,
                                         const Vec3& w) {
  Eigen::Matrix<double, 12, 1> u;
  const Vec3 d1 = t + Cross(w, p1), d2 = t + Cross(w, p2);
  u << d1.x, d1.y, d1.z, w.x, w.y, w.z, d2.x, d2.y, d2.z, w.x, w.y, w.z;
  return u;
}

TEST(BeamElement, SixRigidModesAndRigidMass) {
  const Vec3 p1{0.1, -0.2, 0.3}, p2{0.9, 0.4, 1.1};
  const BeamElementMatrices e = TimoshenkoBeam(p1, p2, {0, 0, 1}, Section(), "b");
  Eigen::SelfAdjointEigenSolver<Matrix12> es(e.stiffness);
  const double top = es.eigenvalues()(11);
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(es.eigenvalues()(i)), 1e-11 * top) << i;
  EXPECT_GT(es.eigenvalues()(6), 1e-9 * top);
  const auto u = RigidMotion(p1, p2, {0.2, 1.0, -0.4}, {0.3, -0.1, 0.7});
  EXPECT_LT((e.stiffness * u).norm(), 1e-12 * e.stiffness.norm() * u.norm());
  // Unit translation along any axis carries the beam mass rho A L.
  Eigen::Matrix<double, 12, 1> tx = RigidMotion(p1, p2, {0, 1, 0}, {});
  const double mass = 7850 * 3e-3 * Norm(p2 - p1);
  EXPECT_NEAR(tx.dot(e.mass * tx), mass, 1e-12 * mass);
}

TEST(BeamElement, OrientationSelectsTheBendingAxis) {
  // Along x with local y = global z: a global-z tip force bends about local z (Iz):
  // cantilever tip stiffness 3 E Iz / L^3 without shear (shear coefficients 0).
  BeamSection s = Section();
  s.shear_coefficient_y = s.shear_coefficient_z = 0;
  const double length = 2.0;
  const BeamElementMatrices e = TimoshenkoBeam({0, 0, 0}, {length, 0, 0}, {0, 0, 1}, s, "b");
  // Free end DOFs uz (8) and ry (10), root clamped: condense to the tip translational stiffness.
  Eigen::Matrix2d k;
  k << e.stiffness(8, 8), e.stiffness(8, 10), e.stiffness(10, 8), e.stiffness(10, 10);
  const double tip = 1.0 / k.inverse()(0, 0);
  EXPECT_NEAR(tip, 3 * 210e9 * s.iz / std::pow(length, 3), 1e-9 * tip);
  EXPECT_THROW(TimoshenkoBeam({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, s, "b"), InputError);
}

TEST(Constraints, RigidLinkAndFixedMaster) {
  StructuralSystem s;
  s.dof_count = 12;
  s.fixed_dofs = {0, 1, 2, 3, 4};  // master free only in rz
  s.constraints = RigidLinkConstraints(0, {0, 0, 0}, 1, {2, 1, 0});
  const ReducedBasis b = ReductionBasis(s);
  ASSERT_EQ(b.independent_dofs, std::vector<int>{5});
  // Rotation rz = 1 about the master moves the slave at (2, 1, 0) by (-1, 2, 0).
  EXPECT_DOUBLE_EQ(b.transform.coeff(6, 0), -1.0);
  EXPECT_DOUBLE_EQ(b.transform.coeff(7, 0), 2.0);
  EXPECT_DOUBLE_EQ(b.transform.coeff(8, 0), 0.0);
  EXPECT_DOUBLE_EQ(b.transform.coeff(11, 0), 1.0);
}

}  // namespace model_beam_test
}  // namespace nvh

namespace nvh {
namespace model_beam_test {

// The Euler-Bernoulli element along x against the textbook closed form: bending stiffness
// EI/L^3 [12, 6L, 4L^2, ...], consistent mass rho A L / 420 [156, 22L, 4L^2, 54, 13L, -3L^2]
// (Przemieniecki, Theory of Matrix Structural Analysis, 1968, ch. 11), no rotary inertia.
// Tolerance 1e-12 relative: the same rational numbers, computed by quadrature.
TEST(EulerBeam, MatchesTheClosedFormElement) {
  const BeamSection s = Section();
  const double len = 1.7, e = s.material.youngs_modulus, rho = s.material.density;
  const BeamElementMatrices m = EulerBeamAlongX(len, s, "test");
  const double ei = e * s.iy, ma = rho * s.area * len / 420;
  // x-z plane: (uz1, ry1, uz2, ry2) = DOFs 2, 4, 8, 10 with ry = -uz'.
  auto near = [](double a, double b) { EXPECT_NEAR(a, b, 1e-12 * std::abs(b)); };
  near(m.stiffness(2, 2), 12 * ei / (len * len * len));
  near(m.stiffness(2, 4), -6 * ei / (len * len));
  near(m.stiffness(4, 4), 4 * ei / len);
  near(m.stiffness(4, 10), 2 * ei / len);
  near(m.mass(2, 2), 156 * ma);
  near(m.mass(2, 4), -22 * len * ma);
  near(m.mass(2, 8), 54 * ma);
  near(m.mass(2, 10), 13 * len * ma);
  near(m.mass(4, 4), 4 * len * len * ma);
  near(m.mass(4, 10), -3 * len * len * ma);
  // x-y plane with Iz, rz = +uy'.
  near(m.stiffness(1, 5), 6 * e * s.iz / (len * len));
  near(m.mass(1, 5), 22 * len * ma);
  // Torsion.
  near(m.stiffness(3, 3), s.material.ShearModulus() * s.torsion_constant / len);
  near(m.mass(3, 9), rho * (s.iy + s.iz) * len / 6);
}

// The stiffness is the Timoshenko element's with the shear flexibility switched off (a second
// implementation of the same bending).
TEST(EulerBeam, StiffnessEqualsTimoshenkoWithoutShear) {
  BeamSection s = Section();
  s.shear_coefficient_y = s.shear_coefficient_z = 0;
  const BeamElementMatrices euler = EulerBeamAlongX(2.3, s, "test");
  const BeamElementMatrices timo = TimoshenkoBeam({0, 0, 0}, {2.3, 0, 0}, {0, 1, 0}, s, "test");
  EXPECT_LT((euler.stiffness - timo.stiffness).norm(), 1e-12 * timo.stiffness.norm());
}

// d/dL against central differences, step 1e-5 L: truncation (1e-10 relative) and rounding
// (1e-16 / 1e-5) both below the 1e-7 tolerance.
TEST(EulerBeam, LengthDerivativeMatchesCentralDifferences) {
  const BeamSection s = Section();
  const double len = 2.9, h = 1e-5 * len;
  const BeamElementMatrices d = EulerBeamAlongXLengthDerivative(len, s, "test");
  const BeamElementMatrices up = EulerBeamAlongX(len + h, s, "test");
  const BeamElementMatrices down = EulerBeamAlongX(len - h, s, "test");
  const Matrix12 dk = (up.stiffness - down.stiffness) / (2 * h);
  const Matrix12 dm = (up.mass - down.mass) / (2 * h);
  EXPECT_LT((d.stiffness - dk).norm(), 1e-7 * dk.norm());
  EXPECT_LT((d.mass - dm).norm(), 1e-7 * dm.norm());
}

TEST(EulerBeam, RejectsZeroLength) {
  EXPECT_THROW(EulerBeamAlongX(0, Section(), "test"), InputError);
}

}  // namespace model_beam_test
}  // namespace nvh
