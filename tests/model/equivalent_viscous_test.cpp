// Equivalent viscous damping of a hysteretic spring: closed forms c = eta k / (2 pi f_ref) and
// K(f) = k (1 + i eta f / f_ref).
#include "model/equivalent_viscous.h"

#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "core/constants.h"
#include "core/error.h"

namespace nvh {
namespace model_equivalent_viscous_test {

TEST(EquivalentViscous, MatchesTheHystereticLawAtTheReferenceFrequency) {
  const double k = 1.0e6, eta = 0.12, f_ref = 150.0;
  const SpringDashpot law = EquivalentViscous(k, eta, f_ref, "test");
  EXPECT_DOUBLE_EQ(law.stiffness, k);
  EXPECT_NEAR(law.damping, 0.12e6 / (2.0 * kPi * 150.0), 1e-12);  // 127.32 N s/m
  // At f_ref exactly k (1 + i eta), to rounding.
  EXPECT_NEAR(law.At(f_ref).real(), k, 1e-9);
  EXPECT_NEAR(law.At(f_ref).imag(), eta * k, 1e-9);
  // Elsewhere the storage part is unchanged and the loss part scales by f / f_ref.
  for (double f : {1.0, 15.0, 600.0, 3000.0}) {
    EXPECT_DOUBLE_EQ(law.At(f).real(), k);
    EXPECT_NEAR(law.At(f).imag(), eta * k * f / f_ref, 1e-9 * eta * k * f / f_ref) << f;
  }
}

TEST(SpringDashpotElement, ForceAndTangentsAreTheLinearLaw) {
  const SpringDashpot law = EquivalentViscous(2.0e6, 0.1, 50.0, "test");
  SpringDashpotElement e(law, "test");
  const ElementForce f = e.Evaluate(1e-3, 0.02, 1e-4);
  EXPECT_DOUBLE_EQ(f.force, 2.0e6 * 1e-3 + law.damping * 0.02);
  EXPECT_DOUBLE_EQ(f.d_stretch, 2.0e6);
  EXPECT_DOUBLE_EQ(f.d_rate, law.damping);
  e.Commit(1e-3, 0.02, 1e-4);  // stateless: nothing changes
  EXPECT_DOUBLE_EQ(e.Clone()->Evaluate(1e-3, 0.02, 0.0).force, f.force);
}

void ExpectInputError(double k, double eta, double f_ref, const std::string& words) {
  try {
    EquivalentViscous(k, eta, f_ref, "mount.toml:damping");
    FAIL() << "no InputError, expected one mentioning " << words;
  } catch (const InputError& err) {
    EXPECT_EQ(err.where(), "mount.toml:damping");
    EXPECT_NE(std::string(err.what()).find(words), std::string::npos) << err.what();
  }
}

TEST(EquivalentViscous, RejectsNonpositiveStiffnessAndReference) {
  ExpectInputError(0.0, 0.1, 100.0, "stiffness k must be finite and > 0");
  ExpectInputError(-1e6, 0.1, 100.0, "stiffness k must be finite and > 0");
  ExpectInputError(1e6, -0.1, 100.0, "loss factor");
  ExpectInputError(1e6, 0.1, 0.0, "reference frequency");
  EXPECT_THROW(SpringDashpotElement({1e6, -1.0}, "x"), InputError);
}

}  // namespace model_equivalent_viscous_test
}  // namespace nvh
