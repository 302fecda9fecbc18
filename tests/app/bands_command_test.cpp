// `nvhreport bands` flag parsing: the flag text to BandTableOptions, and errors naming the flag.
#include "app/bands_command.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace nvh {
namespace app_bands_command_test {

TEST(BandsCommand, FlagsParseAndNameTheFlagOnError) {
  BandTableFlags flags;
  flags.fraction = "12";
  flags.weighting = "a";
  flags.input = "rms";
  flags.ref = "spl";
  flags.range = "20:20000";
  const BandTableOptions o = ParseBandTableFlags(flags);
  EXPECT_EQ(o.fraction, 12);
  EXPECT_EQ(o.weighting, Weighting::kA);
  EXPECT_EQ(o.input, SpectrumKind::kRms);
  EXPECT_EQ(o.reference, 20e-6);
  ASSERT_TRUE(o.range.has_value());
  EXPECT_EQ(o.range->lo_hz, 20.0);
  EXPECT_EQ(o.range->hi_hz, 20000.0);
  BandTableFlags numeric_ref;
  numeric_ref.ref = "1e-6";
  EXPECT_EQ(ParseBandTableFlags(numeric_ref).reference, 1e-6);

  auto where_of = [](BandTableFlags f) {
    try {
      ParseBandTableFlags(f);
    } catch (const InputError& e) {
      return e.where();
    }
    return std::string("no error");
  };
  BandTableFlags bad;
  bad.range = "200:100";
  EXPECT_EQ(where_of(bad), "--range");
  bad = {};
  bad.range = "abc";
  EXPECT_EQ(where_of(bad), "--range");
  bad = {};
  bad.fraction = "0";
  EXPECT_EQ(where_of(bad), "--fraction");
  bad = {};
  bad.weighting = "B";
  EXPECT_EQ(where_of(bad), "--weighting");
  bad = {};
  bad.input = "power";
  EXPECT_EQ(where_of(bad), "--input");
  bad = {};
  bad.ref = "-1";
  EXPECT_EQ(where_of(bad), "--ref");
}

}  // namespace app_bands_command_test
}  // namespace nvh
