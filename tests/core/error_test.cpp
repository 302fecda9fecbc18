#include "core/error.h"

#include <gtest/gtest.h>

namespace nvh {
namespace core_error_test {

TEST(InputError, MessageNamesWhereAndWhat) {
  const InputError e("scenarios/a.toml:3:title", "expected a string");
  EXPECT_EQ(std::string(e.what()), "scenarios/a.toml:3:title: expected a string");
  EXPECT_EQ(e.where(), "scenarios/a.toml:3:title");
  EXPECT_EQ(e.problem(), "expected a string");
}

TEST(CheckMacro, AbortsOnBrokenInvariant) {
  EXPECT_DEATH(NVH_CHECK(1 + 1 == 3, "arithmetic"), "internal check failed");
}

}  // namespace core_error_test
}  // namespace nvh
