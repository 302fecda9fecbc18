// Model builder: springs, masses, spiders, fixed points, rigid-body counts, connectivity and
// bad-input errors. Expected values: closed forms (2-DOF system), rigid-body kinematics
// (exactly six zero modes of a free body), and the input itself (masses, DOF indices).
#include "model/model_builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "core/error.h"
#include "model/constraints.h"
#include "model_test_support.h"

namespace nvh {
namespace model_model_builder_test {

const Material kSteel{210e9, 0.3, 7850, 0.002};

ModelDescription PlateDescription() {
  ModelDescription d;
  d.parts["plate"] = {kSteel, 0.01};
  return d;
}

// Number of eigenvalues below `ratio` times the first clearly elastic one.
int ZeroModes(const StructuralSystem& s, int look) {
  const std::vector<double> ev = test::LowestEigenvalues(s, look);
  int zeros = 0;
  for (double v : ev) zeros += std::abs(v) < 1e-6 * ev.back() ? 1 : 0;
  return zeros;
}

TEST(ModelBuilder, TwoDofSpringMassMatchesClosedForm) {
  const double m1 = 2.0, m2 = 1.0, k1 = 1000.0, k2 = 500.0, eta = 0.05;
  ModelDescription d;
  d.points = {{"p1", {0, 0, 0}, true, 0}, {"p2", {1, 0, 0}, true, 0}};
  SpringSpec ground{"k1", "p1", "", {}, {}, {}, {}, {}};
  ground.stiffness[0] = k1;
  ground.loss_factor[0] = eta;
  SpringSpec link{"k2", "p1", "p2", {}, {}, {}, {}, {}};
  link.stiffness[0] = k2;
  d.springs = {ground, link};
  d.masses = {{"m1", "p1", m1, {}}, {"m2", "p2", m2, {}}};
  d.fixed = {{"p1", {false, true, true, true, true, true}},
             {"p2", {false, true, true, true, true, true}}};
  const BuiltModel model = BuildModel(Mesh{}, d);
  const StructuralSystem& s = model.system;
  ASSERT_EQ(s.dof_count, 12);
  EXPECT_EQ(s.fixed_dofs.size(), 10u);
  // m1 m2 l^2 - (m1 k2 + m2 (k1 + k2)) l + k1 k2 = 0.
  const double b = m1 * k2 + m2 * (k1 + k2), disc = std::sqrt(b * b - 4 * m1 * m2 * k1 * k2);
  const std::vector<double> ev = test::LowestEigenvalues(s, 2);
  EXPECT_NEAR(ev[0], (b - disc) / (2 * m1 * m2), 1e-9 * ev[0]);
  EXPECT_NEAR(ev[1], (b + disc) / (2 * m1 * m2), 1e-9 * ev[1]);
  // Hysteretic part: eta k1 on the grounded spring only.
  EXPECT_DOUBLE_EQ(s.damping_stiffness.coeff(0, 0), eta * k1);
  EXPECT_DOUBLE_EQ(s.damping_stiffness.coeff(6, 6), 0.0);
  EXPECT_DOUBLE_EQ(s.stiffness.coeff(0, 6), -k2);
  EXPECT_EQ(ExpectedRigidModes(model), 0);
}

TEST(ModelBuilder, FrequencyDependentSpringsListTheirDofs) {
  ModelDescription d;
  d.points = {{"a", {0, 0, 0}, true, 0}, {"b", {0, 0, 1}, true, 0}};
  SpringSpec s{"mount", "a", "b", {}, {}, {}, {}, {}};
  s.laws[2] = std::make_shared<ConstantStiffness>(1e6, 0.1);
  s.stiffness[0] = 1e5;
  d.springs = {s};
  const StructuralSystem sys = BuildModel(Mesh{}, d).system;
  ASSERT_EQ(sys.fd_springs.size(), 1u);
  EXPECT_EQ(sys.fd_springs[0].dof1, 2);
  EXPECT_EQ(sys.fd_springs[0].dof2, 8);
  EXPECT_EQ(sys.fd_springs[0].name, "mount/uz");
  // The law's direction stays out of the constant stiffness.
  EXPECT_EQ(sys.stiffness.coeff(2, 2), 0.0);
  EXPECT_EQ(sys.stiffness.coeff(0, 0), 1e5);
}

TEST(ModelBuilder, FreeClosedBoxHasExactlySixRigidModes) {
  const StructuralSystem s = BuildModel(test::BoxMesh(0.5, 0.4, 0.3, 4),
                                        [] {
                                          ModelDescription d;
                                          d.parts["box"] = {kSteel, 0.005};
                                          return d;
                                        }())
                                 .system;
  const std::vector<double> ev = test::LowestEigenvalues(s, 8);
  // Rigid modes are round-off (|lambda| ~ 1e-6 of the first elastic one at most).
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(ev[i]), 1e-6 * ev[6]) << i;
  // ...and the first elastic mode is a genuine one, not a near-zero mechanism.
  EXPECT_GT(ev[6], 1e-3 * ev[7]);
}

TEST(ModelBuilder, FreePlateHasExactlySixRigidModes) {
  // The flat plate is the hard case for drilling rotations: nothing but the membrane's own
  // drilling stiffness resists them.
  const StructuralSystem s =
      BuildModel(test::RectangleMesh(0.6, 0.4, 6, 4), PlateDescription()).system;
  EXPECT_EQ(ZeroModes(s, 8), 6);
}

// ShellJunction::kReleased on a closed box (4 x 4 cells a face): every node on the box's 12
// edges gets a drilling node per face direction (2 on an edge, 3 at a corner), the body keeps
// exactly six rigid modes, and since the shared model is the released one with the extra
// constraints rho = n . r, its eigenvalues can only be higher (Rayleigh; the released model's
// extra rotary inertia on rho lowers them further).
TEST(ModelBuilder, ReleasedJunctionsOnABox) {
  ModelDescription d;
  d.parts["box"] = {kSteel, 0.005};
  const Mesh box = test::BoxMesh(0.5, 0.4, 0.3, 4);
  const BuiltModel shared = BuildModel(box, d);
  d.shell_junction = ShellJunction::kReleased;
  const BuiltModel released = BuildModel(box, d);
  // 12 edges with 3 inner nodes each (2 clusters) plus 8 corners (3 clusters).
  EXPECT_EQ(released.junction_drilling_nodes, 12 * 3 * 2 + 8 * 3);
  EXPECT_EQ(released.system.dof_count,
            shared.system.dof_count + 6 * released.junction_drilling_nodes);
  const std::vector<double> es = test::LowestEigenvalues(shared.system, 10);
  const std::vector<double> er = test::LowestEigenvalues(released.system, 10);
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(er[i]), 1e-6 * er[6]) << i;
  EXPECT_GT(er[6], 1e-3 * er[7]);
  for (int i = 6; i < 10; ++i) {
    EXPECT_LT(er[i], es[i]) << "mode " << i;
    EXPECT_GT(er[i], 0.8 * es[i]) << "mode " << i;  // a release of the joints, not a mechanism
  }
}

// A flat plate has no junctions: kReleased changes nothing, bit for bit.
TEST(ModelBuilder, ReleasedJunctionsLeaveAFlatPlateAlone) {
  ModelDescription d = PlateDescription();
  const Mesh plate = test::RectangleMesh(0.6, 0.4, 6, 4);
  const BuiltModel shared = BuildModel(plate, d);
  d.shell_junction = ShellJunction::kReleased;
  const BuiltModel released = BuildModel(plate, d);
  EXPECT_EQ(released.junction_drilling_nodes, 0);
  EXPECT_EQ((released.system.stiffness - shared.system.stiffness).norm(), 0.0);
  EXPECT_EQ((released.system.mass - shared.system.mass).norm(), 0.0);
}

TEST(ModelBuilder, SpiderTiesPlateRigidlyToItsPoint) {
  ModelDescription d = PlateDescription();
  d.points = {{"hub", {0.3, 0.2, 0.05}, true, 0}};
  d.spiders = {{"hub_spider", "hub", 0.12, {}}};
  d.masses = {{"hub_mass", "hub", 5.0, {0.01, 0.02, 0.03}}};
  d.spider_method = SpiderMethod::kConstraint;
  const BuiltModel model = BuildModel(test::RectangleMesh(0.6, 0.4, 6, 4), d);
  const StructuralSystem& s = model.system;
  EXPECT_FALSE(s.constraints.empty());
  EXPECT_EQ(s.constraints.size() % 6, 0u);
  // Wrong lever arms in the constraint would strain rigid rotations: still six zero modes.
  EXPECT_EQ(ZeroModes(s, 8), 6);
  // Rigid x translation through the reduction carries the plate mass plus the point mass.
  const ReducedBasis basis = ReductionBasis(s);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(basis.transform.cols());
  for (size_t c = 0; c < basis.independent_dofs.size(); ++c)
    if (basis.independent_dofs[c] % 6 == 0) q(c) = 1;
  const Eigen::VectorXd u = basis.transform * q;
  const double plate_mass = kSteel.density * 0.01 * 0.6 * 0.4;
  EXPECT_NEAR(u.dot(s.mass * u), plate_mass + 5.0, 1e-9 * plate_mass);
  ASSERT_EQ(model.components.size(), 1u);
  EXPECT_FALSE(model.components[0].grounded);
}

TEST(ModelBuilder, PenaltySpiderAgreesWithConstraintSpider) {
  ModelDescription d = PlateDescription();
  d.points = {{"hub", {0.3, 0.2, 0.05}, true, 0}};
  d.spiders = {{"hub_spider", "hub", 0.12, {}}};
  d.masses = {{"hub_mass", "hub", 5.0, {0.01, 0.02, 0.03}}};
  const Mesh mesh = test::RectangleMesh(0.6, 0.4, 6, 4);
  d.spider_method = SpiderMethod::kConstraint;
  const std::vector<double> exact = test::LowestEigenvalues(BuildModel(mesh, d).system, 12);
  d.spider_method = SpiderMethod::kPenalty;
  const StructuralSystem penalty = BuildModel(mesh, d).system;
  EXPECT_TRUE(penalty.constraints.empty());
  const std::vector<double> got = test::LowestEigenvalues(penalty, 12);
  // Rigid motions leave the penalty links unstrained: still six zero modes.
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(got[i]), 1e-6 * got[6]) << i;
  // Links 1e4 times stiffer than the stiffest element entry: elastic eigenvalues agree with the
  // exact constraint to about 1e-4 (they are slightly lower: the links are not quite rigid).
  for (int i = 6; i < 12; ++i) EXPECT_NEAR(got[i] / exact[i], 1.0, 1e-3) << i;
}

// Two springs between coincident points, behind a rigid link from one master point (a CBUSH
// pair on rigid connectors, as [metro-suspension] models its primary suspension): the master
// sees K_A = sum_i T_i^T K_s T_i, T_i = [[I, -[r_i]x], [0, I]] the rigid map to spring end i.
Eigen::Matrix<double, 6, 6> RigidMap(const Vec3& r) {
  Eigen::Matrix<double, 6, 6> t = Eigen::Matrix<double, 6, 6>::Identity();
  t.block<3, 3>(0, 3) << 0, r.z, -r.y, -r.z, 0, r.x, r.y, -r.x, 0;
  return t;
}

ModelDescription SpringPairBehindRigidLink(SpiderMethod method) {
  ModelDescription d;
  const double a = 0.2, h = 0.3;  // m: half spacing of the pair, height of the master above it
  d.points = {{"master", {0, 0, h}, true, 0},
              {"end_1", {a, 0, 0}, true, 0},
              {"end_2", {-a, 0, 0}, true, 0},
              {"ground_1", {a, 0, 0}, true, 0},
              {"ground_2", {-a, 0, 0}, true, 0}};
  for (int i : {1, 2}) {
    SpringSpec k{"spring_" + std::to_string(i),
                 "end_" + std::to_string(i),
                 "ground_" + std::to_string(i),
                 {},
                 {},
                 {},
                 {},
                 {}};
    k.stiffness = {2e6, 5e6, 1e6, 1e3, 2e3, 3e3};
    d.springs.push_back(k);
    d.fixed.push_back({"ground_" + std::to_string(i), {true, true, true, true, true, true}});
  }
  d.rigids = {{"seat", "master", {"end_1", "end_2"}}};
  d.spider_method = method;
  return d;
}

// Static response to a load at the master: u (all DOFs) and the reactions K u - f.
struct StaticSolution {
  Eigen::VectorXd u, reaction;
};
StaticSolution SolveStatic(const StructuralSystem& s, const Eigen::VectorXd& f) {
  const ReducedBasis b = ReductionBasis(s);  // eliminates fixed DOFs and constraint slaves
  const Eigen::MatrixXd t = Eigen::MatrixXd(b.transform);
  const Eigen::MatrixXd k = Eigen::MatrixXd(s.stiffness);
  const Eigen::MatrixXd kr = t.transpose() * k * t;
  StaticSolution out;
  out.u = t * kr.ldlt().solve(t.transpose() * f);
  out.reaction = k * out.u - f;
  return out;
}

TEST(ModelBuilder, SpringPairBehindRigidLinkMatchesClosedFormAndBalancesMoments) {
  const Vec3 master{0, 0, 0.3};
  Eigen::Matrix<double, 6, 6> ks = Eigen::Matrix<double, 6, 6>::Zero();
  ks.diagonal() << 2e6, 5e6, 1e6, 1e3, 2e3, 3e3;
  Eigen::Matrix<double, 6, 6> ka = Eigen::Matrix<double, 6, 6>::Zero();
  for (const Vec3& end : {Vec3{0.2, 0, 0}, Vec3{-0.2, 0, 0}}) {
    const Eigen::Matrix<double, 6, 6> t = RigidMap(end - master);
    ka += t.transpose() * ks * t;
  }
  Eigen::Matrix<double, 6, 1> load;
  load << 1e3, -2e3, 5e4, 40.0, -300.0, 25.0;  // N and N m at the master
  const Eigen::Matrix<double, 6, 1> expected = ka.ldlt().solve(load);
  // Exact constraints: to rounding. Penalty links (1e4 x the stiffest entry): to a few 1e-4.
  for (auto [method, tol] :
       {std::pair{SpiderMethod::kConstraint, 1e-9}, std::pair{SpiderMethod::kPenalty, 1e-3}}) {
    const BuiltModel model = BuildModel(Mesh{}, SpringPairBehindRigidLink(method));
    const StructuralSystem& s = model.system;
    const int m = model.point_node.at("master");
    Eigen::VectorXd f = Eigen::VectorXd::Zero(s.dof_count);
    f.segment<6>(6 * m) = load;
    const StaticSolution sol = SolveStatic(s, f);
    for (int d = 0; d < 6; ++d)
      EXPECT_NEAR(sol.u[6 * m + d], expected[d], tol * expected.cwiseAbs().maxCoeff())
          << (method == SpiderMethod::kConstraint ? "constraint" : "penalty") << " dof " << d;
    // Equilibrium of the whole: the support reactions at the two grounds balance the load, in
    // force and in moment about the master (moments of the reaction forces through their lever
    // arms plus the reaction moments).
    Eigen::Vector3d force = load.head<3>(), moment = load.tail<3>();
    for (const char* g : {"ground_1", "ground_2"}) {
      const int n = model.point_node.at(g);
      const Eigen::Vector3d r_f = sol.reaction.segment<3>(6 * n);
      const Vec3 arm = model.system.node_positions[static_cast<size_t>(n)] - master;
      force += r_f;
      moment +=
          Eigen::Vector3d(arm.x, arm.y, arm.z).cross(r_f) + sol.reaction.segment<3>(6 * n + 3);
    }
    EXPECT_LT(force.norm(), 1e-9 * load.head<3>().norm());
    EXPECT_LT(moment.norm(), 1e-9 * load.head<3>().norm());
  }
}

TEST(ModelBuilder, RigidLinkErrorsNameTheLink) {
  ModelDescription d = SpringPairBehindRigidLink(SpiderMethod::kPenalty);
  d.rigids = {{"seat", "master", {}}};
  EXPECT_THROW(BuildModel(Mesh{}, d), InputError);
  d.rigids = {{"seat", "master", {"end_1"}}, {"seat_2", "ground_1", {"end_1"}}};
  try {
    BuildModel(Mesh{}, d);
    ADD_FAILURE() << "a node held by two rigid links was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rigid link 'seat_2'"), std::string::npos) << e.what();
  }
  d.rigids = {{"seat", "master", {"end_1"}}, {"seat_2", "end_1", {"end_2"}}};
  EXPECT_THROW(BuildModel(Mesh{}, d), InputError);  // a chain
}

TEST(ModelBuilder, DisconnectedPartsAreReported) {
  Mesh mesh = test::RectangleMesh(1, 1, 2, 2, "left");
  const Mesh right = test::RectangleMesh(1, 1, 2, 2, "right");
  const int offset = static_cast<int>(mesh.nodes.size());
  for (Vec3 p : right.nodes) mesh.nodes.push_back(p + Vec3{2, 0, 0});
  for (auto t : right.triangles)
    mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  mesh.part_names.push_back("right");
  mesh.triangle_part.resize(mesh.triangles.size(), 1);
  ModelDescription d;
  d.parts["left"] = {kSteel, 0.01};
  d.parts["right"] = {kSteel, 0.01};
  d.points = {{"anchor", {0, 0, 0}, false, 1e-6}};
  d.fixed = {{"anchor"}};
  const BuiltModel model = BuildModel(mesh, d);
  ASSERT_EQ(model.components.size(), 2u);
  EXPECT_EQ(model.components[0].parts, std::vector<std::string>{"left"});
  EXPECT_TRUE(model.components[0].grounded);
  EXPECT_EQ(model.components[1].parts, std::vector<std::string>{"right"});
  EXPECT_FALSE(model.components[1].grounded);
  EXPECT_EQ(ExpectedRigidModes(model), 6);
  EXPECT_NE(DescribeComponents(model).find("part 'right'"), std::string::npos);
}

TEST(ModelBuilder, FarPointNamesPointAndDistance) {
  ModelDescription d = PlateDescription();
  d.points = {{"seat", {0.3, 0.2, 0.5}, false, 0.01}};
  try {
    BuildModel(test::RectangleMesh(0.6, 0.4, 6, 4), d);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(e.where().find("seat"), std::string::npos);
    EXPECT_NE(e.problem().find("0.5"), std::string::npos) << e.what();
  }
}

TEST(ModelBuilder, BadInputsAreInputErrors) {
  const Mesh mesh = test::RectangleMesh(0.6, 0.4, 6, 4);
  ModelDescription missing;  // no material for "plate"
  EXPECT_THROW(BuildModel(mesh, missing), InputError);
  ModelDescription empty_spider = PlateDescription();
  empty_spider.points = {{"far", {5, 5, 5}, true, 0}};
  empty_spider.spiders = {{"s", "far", 0.1, {}}};
  EXPECT_THROW(BuildModel(mesh, empty_spider), InputError);
  ModelDescription unknown = PlateDescription();
  unknown.masses = {{"m", "nowhere", 1.0, {}}};
  EXPECT_THROW(BuildModel(mesh, unknown), InputError);
  Mesh degenerate = mesh;
  degenerate.nodes[degenerate.triangles[0][2]] = degenerate.nodes[degenerate.triangles[0][0]];
  EXPECT_THROW(BuildModel(degenerate, PlateDescription()), InputError);
}

TEST(ModelBuilder, AssemblyIsDeterministicAndSymmetric) {
  const Mesh mesh = test::BoxMesh(0.5, 0.4, 0.3, 3);
  ModelDescription d;
  d.parts["box"] = {kSteel, 0.005};
  const StructuralSystem a = BuildModel(mesh, d).system, b = BuildModel(mesh, d).system;
  EXPECT_EQ((a.stiffness - b.stiffness).norm(), 0.0);
  const SparseMatrixR kt = a.stiffness.transpose();
  EXPECT_LT((a.stiffness - kt).norm(), 1e-12 * a.stiffness.norm());
  // Uniform loss factor: the damping matrix is eta K exactly.
  EXPECT_LT((a.damping_stiffness - kSteel.loss_factor * a.stiffness).norm(),
            1e-15 * a.stiffness.norm());
}

}  // namespace model_model_builder_test
}  // namespace nvh
