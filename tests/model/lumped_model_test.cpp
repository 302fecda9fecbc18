// Tests of lumped model assembly: the seed 002 builder against the paper's equations of motion
// (eqs. 2a-2k, transcribed coefficient by coefficient), connection vectors with lever arms, and
// input validation.
#include "model/lumped_model.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace nvh {
namespace model_lumped_model_test {

TEST(LumpedModel, Seed002StiffnessMatchesEquations2aTo2k) {
  HalfVehicleParameters p;  // distinct values so that a mixed-up spring shows
  p.k_vb = 1.0e6;
  p.k_bs = 2.0e6;
  p.k_sd = 3.0e6;
  p.k_d = 4.0e6;
  p.k_s = 5.0e6;
  p.k_vg = 6.0e4;
  p.k_gd = 7.0e4;
  p.l1 = 0.4;
  p.l2 = 0.7;
  const AssembledLumped a = AssembleLumped(Seed002HalfVehicle(p));
  auto k = [&](const char* r, const char* c) { return a.stiffness(a.DofIndex(r), a.DofIndex(c)); };
  // Exact: every entry is a sum of at most four products of the inputs (tolerance: rounding).
  const double tol = 1e-6;
  EXPECT_NEAR(k("z_v", "z_v"), 2 * (p.k_vg + p.k_vb), tol);  // 2a
  EXPECT_NEAR(k("z_v", "z_bl"), -p.k_vb, tol);
  EXPECT_NEAR(k("z_v", "z_gr"), -p.k_vg, tol);
  EXPECT_NEAR(k("z_v", "theta_v"), 0.0, tol);  // symmetric arms: no bounce-roll coupling
  EXPECT_NEAR(k("theta_v", "theta_v"), 2 * (p.k_vg * p.l2 * p.l2 + p.k_vb * p.l1 * p.l1),
              tol);  // 2b
  EXPECT_NEAR(k("theta_v", "z_bl"), p.k_vb * p.l1, tol);
  EXPECT_NEAR(k("theta_v", "z_br"), -p.k_vb * p.l1, tol);
  EXPECT_NEAR(k("theta_v", "z_gl"), p.k_vg * p.l2, tol);
  EXPECT_NEAR(k("theta_v", "z_gr"), -p.k_vg * p.l2, tol);
  EXPECT_NEAR(k("z_bl", "z_bl"), p.k_vb + p.k_bs, tol);  // 2c
  EXPECT_NEAR(k("z_bl", "z_sl"), -p.k_bs, tol);
  EXPECT_NEAR(k("z_gl", "z_gl"), p.k_vg + p.k_gd, tol);  // 2e
  EXPECT_NEAR(k("z_gl", "z_dl"), -p.k_gd, tol);
  EXPECT_NEAR(k("z_sl", "z_sl"), p.k_bs + p.k_s + p.k_sd, tol);  // 2g
  EXPECT_NEAR(k("z_sl", "z_sm"), -p.k_s, tol);
  EXPECT_NEAR(k("z_sl", "z_dl"), -p.k_sd, tol);
  EXPECT_NEAR(k("z_sm", "z_sm"), 2 * p.k_s, tol);  // 2h
  EXPECT_NEAR(k("z_sm", "z_sr"), -p.k_s, tol);
  EXPECT_NEAR(k("z_dr", "z_dr"), p.k_sd + p.k_d + p.k_gd, tol);  // 2k
  EXPECT_NEAR(k("z_dr", "z_sr"), -p.k_sd, tol);
  // Right-hand side k_d z_1 of 2j: the coupling to the enforced road input is -k_d.
  EXPECT_NEAR(k("z_dl", "z_1"), -p.k_d, tol);
  EXPECT_NEAR(k("z_dl", "z_2"), 0.0, tol);
  EXPECT_EQ(a.free.size(), 11u);
  EXPECT_EQ(a.enforced.size(), 2u);
  // Loss matrix: eta k per spring (k_s has 0.01).
  EXPECT_NEAR(a.loss(a.DofIndex("z_sm"), a.DofIndex("z_sm")), 2 * 0.01 * p.k_s, tol);
}

TEST(LumpedModel, StiffnessIsSymmetric) {
  const AssembledLumped a = AssembleLumped(Seed002HalfVehicle());
  EXPECT_EQ((a.stiffness - a.stiffness.transpose()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((a.loss - a.loss.transpose()).cwiseAbs().maxCoeff(), 0.0);
}

TEST(LumpedModel, PrintedTable1IsTheTableInNewtonPerMetre) {
  const HalfVehicleParameters p = Seed002PrintedTable1();
  EXPECT_DOUBLE_EQ(p.k_vb, 5e7);  // Table 1: 5 x 10^4 N/mm
  EXPECT_DOUBLE_EQ(p.k_sd, 3e7);  // 3 x 10^4 N/mm
  EXPECT_DOUBLE_EQ(p.k_vg, 5e5);  // 5 x 10^2 N/mm
  EXPECT_DOUBLE_EQ(p.m_v, 240.0);
  EXPECT_DOUBLE_EQ(p.i_v, 194.0);
}

LumpedModel TwoMasses() {
  LumpedModel m;
  m.where = "test";
  m.dofs = {{"a", DofKind::kTranslation, 1.0}, {"b", DofKind::kTranslation, 2.0}};
  m.springs = {{"s", {"a", "", 0.0}, {"b", "", 0.0}, 100.0, 0.1}};
  return m;
}

TEST(LumpedModel, RejectsBadInputNamingTheEntry) {
  LumpedModel m = TwoMasses();
  m.springs[0].b.dof = "c";
  EXPECT_THROW(AssembleLumped(m), InputError);
  m = TwoMasses();
  m.dofs[1].name = "a";
  EXPECT_THROW(AssembleLumped(m), InputError);
  m = TwoMasses();
  m.dofs[0].mass = 0.0;
  EXPECT_THROW(AssembleLumped(m), InputError);
  m = TwoMasses();
  m.springs[0].stiffness = -1.0;
  EXPECT_THROW(AssembleLumped(m), InputError);
  m = TwoMasses();
  m.springs[0].a = {};
  m.springs[0].b = {};
  EXPECT_THROW(AssembleLumped(m), InputError);
  m = TwoMasses();
  m.springs[0].b.dof = "a";  // zero connection vector
  EXPECT_THROW(AssembleLumped(m), InputError);
  m = TwoMasses();
  m.springs[0].a.rotation = "b";  // b is a translation
  m.springs[0].a.lever_arm = 0.2;
  EXPECT_THROW(AssembleLumped(m), InputError);
  m = TwoMasses();
  m.excitations = {{"e", "a", ExcitationKind::kForce}, {"f", "a", ExcitationKind::kForce}};
  EXPECT_THROW(AssembleLumped(m), InputError);
  try {
    m = TwoMasses();
    m.springs[0].stiffness = 0.0;
    AssembleLumped(m);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "test:springs.s");
  }
}

TEST(LumpedModel, EnforcedDofNeedsNoMass) {
  LumpedModel m = TwoMasses();
  m.dofs[0].mass = 0.0;
  m.excitations = {{"base", "a", ExcitationKind::kDisplacement}};
  const AssembledLumped a = AssembleLumped(m);
  ASSERT_EQ(a.free.size(), 1u);
  EXPECT_EQ(a.dof_names[static_cast<size_t>(a.free[0])], "b");
}

}  // namespace model_lumped_model_test
}  // namespace nvh
