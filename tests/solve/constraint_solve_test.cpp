// Exact constraints through every solver (issue 14): a pair of oriented six-component springs
// between coincident points, behind a rigid link from one master point (a CBUSH pair on RBE2
// connectors), against the closed form of the same 6 x 6 master stiffness
//     K_A(f) = sum_i T_i^T B^T K_i(f) B T_i,
// T_i = [[I, -[r_i]x], [0, I]] the rigid map from the master to spring end i, B = diag(R, R) the
// rotation into the springs' local axes, K_i(f) the local diagonal stiffness (hysteretic, one
// direction a frequency-dependent law). Modes, direct and reduced FRF, support forces through
// the springs' frame nodes, and enforced motion of the master (direct and Craig-Bampton); then the
// sparse Lanczos path on a plate with an exact spider against the test's own dense second method.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <memory>

#include "core/constants.h"
#include "core/error.h"
#include "mesh/mesh.h"
#include "model/model_builder.h"
#include "model/model_test_support.h"
#include "solve/direct_response.h"
#include "solve/enforced_motion.h"
#include "solve/modes.h"
#include "solve/reduced_model.h"
#include "solve/test_systems.h"

namespace nvh {
namespace solve_constraint_solve_test {

using cd = std::complex<double>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat6c = Eigen::Matrix<cd, 6, 6>;
using Vec6c = Eigen::Matrix<cd, 6, 1>;

const Vec3 kMaster{0, 0, 0.3};                                // m, the seat's master point
const Vec3 kEnds[2] = {{0.2, 0, 0}, {-0.2, 0, 0}};            // m, the two spring positions
const double kStiffness[6] = {2e6, 5e6, 1e6, 1e3, 2e3, 3e3};  // local axes, N/m and N m/rad
constexpr double kEta = 0.05;
const auto kLaw = std::make_shared<test::StiffeningLaw>(1e6, 200.0, 0.05, 1.0, 1.0);  // spring 1 z
constexpr double kMasterMass = 50, kGroundMass = 20;                                  // kg
const Vec3 kMasterInertia{2, 3, 4}, kGroundInertia{0.5, 0.6, 0.7};                    // kg m^2

// Local axes: x along (1, 1, 0), y in the plane of x and (0, 0.3, 1) (not orthogonal to x, so the
// builder's Gram-Schmidt step is exercised).
const SpringAxes kAxes{{1, 1, 0}, {0, 0.3, 1}};

Eigen::Matrix3d Rotation(bool oriented) {
  if (!oriented) return Eigen::Matrix3d::Identity();
  const Eigen::Vector3d x = Eigen::Vector3d(1, 1, 0).normalized();
  Eigen::Vector3d y(0, 0.3, 1);
  y = (y - x * x.dot(y)).normalized();
  Eigen::Matrix3d r;
  r.row(0) = x;
  r.row(1) = y;
  r.row(2) = x.cross(y);
  return r;
}

Mat6 RigidMap(const Vec3& r) {
  Mat6 t = Mat6::Identity();
  t.block<3, 3>(0, 3) << 0, r.z, -r.y, -r.z, 0, r.x, r.y, -r.x, 0;
  return t;
}

Mat6 InertiaMatrix(double m, const Vec3& j) {
  Mat6 out = Mat6::Zero();
  out.diagonal() << m, m, m, j.x, j.y, j.z;
  return out;
}

// Spring i's global stiffness B^T K_i(f) B; `real_at_reference` takes the modal solver's view
// (real part, law at f).
Mat6c SpringGlobal(int i, double f, bool oriented, bool real_only) {
  Vec6c k;
  for (int d = 0; d < 6; ++d) k[d] = kStiffness[d] * cd(1, kEta);
  if (i == 0) k[2] = kLaw->At(f).k11;
  if (real_only) k = k.real().cast<cd>();
  Mat6 b = Mat6::Zero();
  b.block<3, 3>(0, 0) = b.block<3, 3>(3, 3) = Rotation(oriented);
  return b.transpose().cast<cd>() * k.asDiagonal() * b.cast<cd>();
}

// The pair: master (mass) -rigid link- end_1, end_2 -springs- ground_1 (fixed), ground_2 (fixed,
// or a free mass when `free_ground_2`).
ModelDescription Pair(bool oriented, bool free_ground_2, SpiderMethod method) {
  ModelDescription d;
  d.points = {{"master", kMaster, true, 0},
              {"end_1", kEnds[0], true, 0},
              {"end_2", kEnds[1], true, 0},
              {"ground_1", kEnds[0], true, 0},
              {"ground_2", kEnds[1], true, 0}};
  for (int i : {1, 2}) {
    SpringSpec k{"spring_" + std::to_string(i),
                 "end_" + std::to_string(i),
                 "ground_" + std::to_string(i),
                 {},
                 {},
                 {},
                 {},
                 {}};
    for (int c = 0; c < 6; ++c) {
      k.stiffness[c] = kStiffness[c];
      k.loss_factor[c] = kEta;
    }
    if (i == 1) {
      k.stiffness[2] = 0;
      k.loss_factor[2] = 0;
      k.laws[2] = kLaw;
    }
    if (oriented) k.axes = kAxes;
    d.springs.push_back(k);
  }
  d.fixed.push_back({"ground_1", {true, true, true, true, true, true}});
  if (free_ground_2) {
    d.masses.push_back({"ground_2_mass", "ground_2", kGroundMass, kGroundInertia});
  } else {
    d.fixed.push_back({"ground_2", {true, true, true, true, true, true}});
  }
  d.masses.push_back({"master_mass", "master", kMasterMass, kMasterInertia});
  d.rigids = {{"seat", "master", {"end_1", "end_2"}}};
  d.spider_method = method;
  return d;
}

std::vector<int> Dofs(const BuiltModel& m, const std::string& point) {
  std::vector<int> out;
  for (int c = 0; c < 6; ++c) out.push_back(6 * m.point_node.at(point) + c);
  return out;
}

double MaxAbs(const Eigen::MatrixXcd& a) {
  return a.cwiseAbs().maxCoeff();
}

class ConstraintSolve : public ::testing::TestWithParam<bool> {};  // oriented springs or not

TEST_P(ConstraintSolve, ModesMatchTheClosedFormAndSlavesFollowTheMaster) {
  const bool oriented = GetParam();
  const BuiltModel model = BuildModel(Mesh{}, Pair(oriented, false, SpiderMethod::kConstraint));
  ModalOptions mo;
  mo.max_frequency_hz = 1e4;
  const ModalResult modes = ComputeModes(model.system, mo);
  Mat6 ka = Mat6::Zero();
  for (int i = 0; i < 2; ++i) {
    const Mat6 t = RigidMap(kEnds[i] - kMaster);
    ka += t.transpose() * SpringGlobal(i, 0.0, oriented, true).real() * t;
  }
  const Eigen::GeneralizedSelfAdjointEigenSolver<Mat6> eig(
      0.5 * (ka + ka.transpose()), InertiaMatrix(kMasterMass, kMasterInertia));
  // Six independent DOFs (the master's): everything else is a slave or fixed.
  ASSERT_EQ(modes.eigenvalues.size(), 6u);
  for (int j = 0; j < 6; ++j) {
    // Dense path on a 6 x 6 pencil: agreement to rounding of the reduction's products.
    EXPECT_NEAR(modes.eigenvalues[j] / eig.eigenvalues()[j], 1.0, 1e-10) << j;
    const Eigen::VectorXd um = modes.shapes.block(6 * model.point_node.at("master"), j, 6, 1);
    const Eigen::VectorXd ue = modes.shapes.block(6 * model.point_node.at("end_1"), j, 6, 1);
    EXPECT_LT((ue - RigidMap(kEnds[0] - kMaster) * um).norm(), 1e-12 * um.norm()) << j;
  }
}

TEST_P(ConstraintSolve, DirectAndReducedFrfMatchTheClosedFormWithSupportForces) {
  const bool oriented = GetParam();
  const BuiltModel model = BuildModel(Mesh{}, Pair(oriented, false, SpiderMethod::kConstraint));
  const StructuralSystem& s = model.system;
  const std::vector<int> master = Dofs(model, "master"), end1 = Dofs(model, "end_1");
  FrfRequest req;
  req.input_dofs = master;
  req.input_dofs.push_back(end1[2]);  // loads on a slave pass to the master through the link
  req.input_dofs.push_back(end1[3]);
  req.output_dofs = master;
  req.output_dofs.insert(req.output_dofs.end(), end1.begin(), end1.end());
  for (const char* g : {"ground_1", "ground_2"})
    for (int d : Dofs(model, g)) req.support_dofs.push_back(d);
  ModalOptions mo;
  mo.max_frequency_hz = 1e4;
  const ModalResult modes = ComputeModes(s, mo);
  const ReducedModel reduced(s, modes, ReductionOptions{req.input_dofs});
  const DirectResponse direct(s);
  const Mat6 t1 = RigidMap(kEnds[0] - kMaster), t2 = RigidMap(kEnds[1] - kMaster);
  for (double f : {0.0, 17.3, 61.0}) {
    const double w = kTwoPi * f;
    const Mat6c k1 = SpringGlobal(0, f, oriented, false), k2 = SpringGlobal(1, f, oriented, false);
    const Mat6c ka = t1.transpose().cast<cd>() * k1 * t1.cast<cd>() +
                     t2.transpose().cast<cd>() * k2 * t2.cast<cd>();
    const Mat6c d = ka - (w * w) * InertiaMatrix(kMasterMass, kMasterInertia).cast<cd>();
    Eigen::Matrix<cd, 6, 8> loads = Eigen::Matrix<cd, 6, 8>::Zero();  // generalized master loads
    loads.leftCols<6>().setIdentity();
    loads.col(6) = t1.transpose().col(2).cast<cd>();
    loads.col(7) = t1.transpose().col(3).cast<cd>();
    const Eigen::Matrix<cd, 6, 8> um = d.partialPivLu().solve(loads);
    Eigen::MatrixXcd expected(12, 8);
    expected << um, t1.cast<cd>() * um;
    Eigen::MatrixXcd support(12, 8);
    support << k1 * (t1.cast<cd>() * um), k2 * (t2.cast<cd>() * um);
    const FrfResult got = direct.Solve(f, req);
    // Direct: a sparse LU of the 6 x 6 reduced system; rounding only.
    EXPECT_LT(MaxAbs(got.receptance - expected), 1e-9 * MaxAbs(expected)) << f;
    EXPECT_LT(MaxAbs(got.support_force - support), 1e-9 * MaxAbs(support)) << f;
    if (f == 0.0) {
      // Static equilibrium of the whole, in force and in moment about the master: the support
      // forces (with their lever arms) return every load, also the loads applied at the slave.
      for (int j = 0; j < 8; ++j) {
        Eigen::Vector3cd force = -loads.col(j).head<3>(), moment = -loads.col(j).tail<3>();
        for (int g = 0; g < 2; ++g) {
          const Eigen::Vector3cd fg = got.support_force.col(j).segment<3>(6 * g);
          const Vec3 r = kEnds[g] - kMaster;
          force += fg;
          moment += Eigen::Vector3d(r.x, r.y, r.z).cast<cd>().cross(fg) +
                    got.support_force.col(j).segment<3>(6 * g + 3);
        }
        EXPECT_LT(force.norm() + moment.norm(), 1e-9) << "load " << j;
      }
    }
    // Reduced: six modes span the six independent DOFs, so the basis is complete.
    const FrfResult red = reduced.Solve(f, req);
    EXPECT_LT(MaxAbs(red.receptance - expected), 1e-8 * MaxAbs(expected)) << f;
    EXPECT_LT(MaxAbs(red.support_force - support), 1e-8 * MaxAbs(support)) << f;
  }
  // The penalty links (1e4 x the stiffest diagonal entry) approximate the same to about 1e-4 for
  // loads at the master (columns 0-5). Not for the moment applied at the slave itself (column 7):
  // there the link's own rotational compliance 1 / (1e4 x 3e3 N m/rad) adds to a point whose
  // rotational stiffness comes from the springs' lever arms (~1e5 N m/rad), a 0.3 % error; the
  // penalty scale follows the stiffest diagonal, not the lever-arm stiffness, which is one reason
  // exact links are the default.
  const BuiltModel penalty = BuildModel(Mesh{}, Pair(oriented, false, SpiderMethod::kPenalty));
  const FrfResult exact = direct.Solve(17.3, req);
  const FrfResult approx = DirectResponse(penalty.system).Solve(17.3, req);
  EXPECT_LT(MaxAbs(approx.receptance.leftCols(6) - exact.receptance.leftCols(6)),
            1e-3 * MaxAbs(exact.receptance.leftCols(6)));
}

TEST_P(ConstraintSolve, EnforcedMotionOfTheMasterCarriesTheLinkedSprings) {
  const bool oriented = GetParam();
  const BuiltModel model = BuildModel(Mesh{}, Pair(oriented, true, SpiderMethod::kConstraint));
  const StructuralSystem& s = model.system;
  const std::vector<int> master = Dofs(model, "master");
  std::vector<int> outputs = Dofs(model, "end_1");
  for (const char* p : {"ground_2", "master"})
    for (int d : Dofs(model, p)) outputs.push_back(d);
  Eigen::MatrixXcd up(6, 1);
  up << 1e-3, -2e-3, 5e-4, 1e-3, 2e-3, cd(0, -5e-4);  // m and rad, one case
  const DirectEnforcedMotion direct(s, master);
  EnforcedMotionOptions options;
  options.modes.max_frequency_hz = 1e4;  // all six modes of the held ground_2 mass
  const ReducedEnforcedMotion reduced(s, master, options);
  const Mat6 t1 = RigidMap(kEnds[0] - kMaster), t2 = RigidMap(kEnds[1] - kMaster);
  for (double f : {0.0, 23.0, 140.0}) {
    const double w = kTwoPi * f;
    const Mat6c k1 = SpringGlobal(0, f, oriented, false), k2 = SpringGlobal(1, f, oriented, false);
    const Vec6c u = up.col(0);
    const Vec6c ue1 = t1.cast<cd>() * u, ue2 = t2.cast<cd>() * u;
    const Mat6c dg = k2 - (w * w) * InertiaMatrix(kGroundMass, kGroundInertia).cast<cd>();
    const Vec6c ug2 = dg.partialPivLu().solve(k2 * ue2);
    Eigen::MatrixXcd expected(18, 1);
    expected << ue1, ug2, u;
    const Vec6c force = t1.transpose().cast<cd>() * (k1 * ue1) +
                        t2.transpose().cast<cd>() * (k2 * (ue2 - ug2)) -
                        (w * w) * (InertiaMatrix(kMasterMass, kMasterInertia).cast<cd>() * u);
    for (const EnforcedMotionSolver* solver :
         {static_cast<const EnforcedMotionSolver*>(&direct),
          static_cast<const EnforcedMotionSolver*>(&reduced)}) {
      const EnforcedMotionResult r = solver->Solve(f, up, outputs);
      // Direct: rounding. Craig-Bampton: complete here (all held modes kept), so rounding too.
      EXPECT_LT(MaxAbs(r.response - expected), 1e-8 * MaxAbs(expected)) << f;
      EXPECT_LT(MaxAbs(r.prescribed_force - force), 1e-8 * MaxAbs(force)) << f;
      const Eigen::MatrixXcd full = solver->FullResponse(f, up);
      for (size_t o = 0; o < outputs.size(); ++o)
        EXPECT_LT(std::abs(full(outputs[o], 0) - expected(static_cast<Eigen::Index>(o), 0)),
                  1e-8 * MaxAbs(expected));
    }
  }
  // A link's slave cannot be driven: its motion is the master's.
  try {
    DirectEnforcedMotion bad(s, {Dofs(model, "end_1")[2]});
    ADD_FAILURE() << "a rigid-link slave was accepted as a prescribed DOF";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("slave"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Axes, ConstraintSolve, ::testing::Bool(),
                         [](const auto& p) { return p.param ? "Local" : "Global"; });

TEST(ConstraintSolveSparse, LanczosWithAnExactSpiderMatchesTheDenseSecondMethod) {
  ModelDescription d;
  d.parts["plate"] = {Material{210e9, 0.3, 7850, 0}, 0.01};
  d.points = {{"hub", {0.3, 0.2, 0.05}, true, 0}};
  d.spiders = {{"hub_spider", "hub", 0.12, {}}};
  d.masses = {{"hub_mass", "hub", 5.0, {0.01, 0.02, 0.03}}};
  d.spider_method = SpiderMethod::kConstraint;
  const BuiltModel model = BuildModel(test::RectangleMesh(0.6, 0.4, 6, 4), d);
  ASSERT_FALSE(model.system.constraints.empty());
  const std::vector<double> reference = test::LowestEigenvalues(model.system, 14);
  ModalOptions mo;
  mo.dense_threshold = 0;  // the sparse shift-invert Lanczos path
  mo.max_frequency_hz = std::sqrt(reference[13]) / kTwoPi * 1.001;
  const ModalResult modes = ComputeModes(model.system, mo);
  ASSERT_GE(modes.eigenvalues.size(), 14u);
  EXPECT_EQ(modes.rigid_body_count, 6);
  // Lanczos to 1e-10 against a dense eigensolver of T^T K T: agreement to ~1e-8 of the largest.
  for (int j = 6; j < 14; ++j) EXPECT_NEAR(modes.eigenvalues[j] / reference[j], 1.0, 1e-8) << j;
}

}  // namespace solve_constraint_solve_test
}  // namespace nvh
