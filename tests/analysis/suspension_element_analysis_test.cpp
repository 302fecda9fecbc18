// Tests of analysis `suspension_element` (the settings-to-result chain; the element's physics
// is tested in suspension_element_test.cpp and preload_test.cpp): the spectra use K_T from the
// settings or, at a preload, interpolated in the K_T table; the laws it publishes are the
// element at that K_T (series static stiffness K_T); the peak ratio is max |K12| over |K12| at
// the first frequency.
#include "analysis/suspension_element_analysis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace nvh {
namespace analysis_suspension_element_analysis_test {

SuspensionElementSettings Metro() {
  SuspensionElementSettings s;
  s.where = "suspension_test.toml:1:analysis[0]";
  s.spec = MetroSuspensionTable1();
  s.target = {1.0e6, 5.0e6};
  s.f_lo_hz = 10;
  s.f_hi_hz = 1000;
  s.df_hz = 10;
  return s;
}

double Static(const StiffnessLawPtr& law) {
  return dynamic_cast<const SuspensionElement&>(*law).StaticStiffness();
}

TEST(SuspensionElementAnalysis, SpectraAndLawsAtTheTargetStiffness) {
  const SuspensionElementResult r = RunSuspensionElement(Metro());
  ASSERT_EQ(r.frequency_hz.size(), 100u);  // 10, 20, ..., 1000 Hz
  EXPECT_EQ(r.frequency_hz.back(), 1000.0);
  EXPECT_FALSE(r.preload_n);
  EXPECT_EQ(r.target.vertical, 1.0e6);
  EXPECT_EQ(r.target.lateral, 5.0e6);
  ASSERT_EQ(r.spectra.size(), 4u);
  ASSERT_EQ(r.peak_to_low_frequency_ratio.size(), 4u);
  for (size_t i = 0; i < r.spectra.size(); ++i) {
    const std::vector<double>& m = r.spectra[i].k12.magnitude;
    EXPECT_EQ(r.peak_to_low_frequency_ratio[i], *std::max_element(m.begin(), m.end()) / m.front());
  }
  for (const SuspensionLaws* l : {&r.mass_spring, &r.wave}) {
    EXPECT_NEAR(Static(l->vertical), 1.0e6, 1e-6 * 1.0e6);
    EXPECT_NEAR(Static(l->lateral), 5.0e6, 1e-6 * 5.0e6);
  }
}

TEST(SuspensionElementAnalysis, PreloadTakesTheInterpolatedTarget) {
  SuspensionElementSettings s = Metro();
  s.target_table = TargetStiffnessTable{"t", {10000, 30000}, {1.0e6, 2.0e6}, {4.0e6, 6.0e6}};
  s.load_deflection = LoadDeflectionTable{"ld", {0.0, 0.002, 0.004}, {0.0, 10000, 30000}};
  s.preload_n = 20000;
  const SuspensionElementResult r = RunSuspensionElement(s);
  ASSERT_TRUE(r.preload_n);
  EXPECT_EQ(*r.preload_n, 20000);
  EXPECT_NEAR(r.target.vertical, 1.5e6, 1e-9 * 1.5e6);  // halfway between 1 and 2 MN/m
  EXPECT_NEAR(r.target.lateral, 5.0e6, 1e-9 * 5.0e6);
  ASSERT_TRUE(r.static_stiffness_at_preload);
  EXPECT_NEAR(*r.static_stiffness_at_preload, 20000 / 0.002, 1e-6);  // slope of [10, 30] kN
  EXPECT_NEAR(Static(r.wave.vertical), 1.5e6, 1e-6 * 1.5e6);
}

}  // namespace analysis_suspension_element_analysis_test
}  // namespace nvh
