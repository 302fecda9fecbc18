#include "model/tabulated_stiffness.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace nvh {
namespace model_tabulated_stiffness_test {

TEST(TabulatedStiffness, InterpolatesLinearlyBetweenRows) {
  // Two rows: k goes from 1e6(1+0.1i) at 10 Hz to 3e6(1+0.2i) at 30 Hz; at 15 Hz a quarter of
  // the way: 1.5e6 + i (1e5 + 0.25 (6e5 - 1e5)) = 1.5e6 + 2.25e5 i (hand arithmetic).
  const std::complex<double> a(1e6, 1e5), b(3e6, 6e5);
  const TabulatedStiffness law("t.csv", {10, 30}, {{a, a, a}, {b, 2.0 * b, b}});
  const TwoPortStiffness k = law.At(15);
  EXPECT_NEAR(k.k11.real(), 1.5e6, 1e-6);
  EXPECT_NEAR(k.k11.imag(), 2.25e5, 1e-6);
  EXPECT_NEAR(k.k22.real(), 1e6 + 0.25 * (6e6 - 1e6), 1e-6);
  EXPECT_EQ(law.At(10).k12, a);
  EXPECT_EQ(law.At(30).k12, b);
}

TEST(TabulatedStiffness, HoldsEndValuesOutsideAndRejectsBadTables) {
  const std::complex<double> a(1e6, 0), b(2e6, 0);
  const TabulatedStiffness law("k_table.csv", {10, 30}, {{a, a, a}, {b, b, b}});
  EXPECT_EQ(law.At(0).k12, a);
  EXPECT_EQ(law.At(500).k12, b);
  EXPECT_THROW(TabulatedStiffness("x", {10, 10}, {{a, a, a}, {a, a, a}}), InputError);
  EXPECT_THROW(TabulatedStiffness("x", {10}, {{a, a, a}}), InputError);
}

}  // namespace model_tabulated_stiffness_test
}  // namespace nvh
