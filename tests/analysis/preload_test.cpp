// Tests of the preload tables (seed 000 Fig. 3 and the K_T-per-preload input). The data files
// in tests/data/analysis/ were built from known slopes and values (stated in their headers),
// which are the expected values here.
#include "analysis/preload.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"

namespace nvh {
namespace analysis_preload_test {

// Minimal CSV reader for the test data: '#' comments, one header row, numeric columns.
std::vector<std::vector<double>> ReadColumns(const std::string& name, size_t columns) {
  std::ifstream in(std::string(NVH_TEST_DATA_DIR) + "/analysis/" + name);
  EXPECT_TRUE(in.good()) << name;
  std::vector<std::vector<double>> out(columns);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::stringstream row(line);
    std::string cell;
    for (size_t c = 0; c < columns && std::getline(row, cell, ','); ++c) {
      out[c].push_back(std::stod(cell));
    }
  }
  return out;
}

LoadDeflectionTable MetroLoadDeflection() {
  const auto cols = ReadColumns("metro_load_deflection.csv", 2);
  return {"metro_load_deflection.csv", cols[0], cols[1]};
}

TargetStiffnessTable MetroTarget() {
  const auto cols = ReadColumns("metro_target_stiffness.csv", 3);
  return {"metro_target_stiffness.csv", cols[0], cols[1], cols[2]};
}

TEST(Preload, StaticStiffnessIsTheSlopeBetweenPoints) {
  const LoadDeflectionTable table = MetroLoadDeflection();
  ASSERT_EQ(table.load_n.size(), 18u);
  const std::vector<StaticStiffnessSegment> seg = StaticStiffnessSegments(table);
  ASSERT_EQ(seg.size(), 17u);
  // The slopes the file was built from: 0.5 MN/m for midpoints <= 20 kN, then
  // 0.5 MN/m + 0.9 MN/m (F_mid - 20 kN) / 18.75 kN. Deflections carry 12 decimals (1e-12 m on
  // 2-5 mm steps), so 1e-7 relative.
  for (const StaticStiffnessSegment& s : seg) {
    const double mid = 0.5 * (s.load_lo_n + s.load_hi_n);
    const double want = mid <= 20e3 ? 0.5e6 : 0.5e6 + (mid - 20e3) * 0.9e6 / 18.75e3;
    EXPECT_NEAR(s.stiffness / want, 1.0, 1e-7) << mid;
  }
  // Paper: about 0.5 MN/m up to about 20 kN, about 1.4 MN/m at 39 kN.
  EXPECT_NEAR(StaticStiffnessAt(table, 15e3), 0.5e6, 1.0);
  EXPECT_NEAR(StaticStiffnessAt(table, 39e3), 1.4e6, 1.0);
  EXPECT_NEAR(StaticStiffnessAt(table, 45e3), 1.64e6, 1.0);  // last point: last interval
}

TEST(Preload, TargetStiffnessInterpolatesLinearly) {
  const TargetStiffnessTable table = MetroTarget();
  const TargetStiffness at20 = TargetStiffnessAt(table, 20e3);
  EXPECT_DOUBLE_EQ(at20.vertical, 1.0e6);  // the published point
  EXPECT_DOUBLE_EQ(at20.lateral, 5.0e6);
  // Between 20 kN (1.0, 5.0) and 30 kN (1.1, 5.5): at 23 kN, 1.03 and 5.15 MN/m.
  const TargetStiffness at23 = TargetStiffnessAt(table, 23e3);
  EXPECT_NEAR(at23.vertical, 1.03e6, 1e-6);
  EXPECT_NEAR(at23.lateral, 5.15e6, 1e-6);
  EXPECT_NEAR(TargetStiffnessAt(table, 42.5e3).vertical, 1.2e6, 1e-6);
  EXPECT_NEAR(TargetStiffnessAt(table, 10e3).lateral, 4.8e6, 1e-6);

  // Paper: low-frequency dynamic stiffness about twice the static one near 20 kN. At 19 kN the
  // table gives K_T = 0.995 MN/m and the static slope of [17.5, 20] kN is 0.5 MN/m: 1.99.
  // (At exactly 20 kN, an interior table point, the upper interval's slope applies.)
  const PreloadState state = EvaluatePreload(MetroLoadDeflection(), table, 19e3);
  EXPECT_NEAR(state.target.vertical / state.static_stiffness, 1.99, 1e-6);
}

TEST(Preload, ElementAtPreloadUsesInterpolatedTarget) {
  const LayeredElementSpec spec = MetroSuspensionTable1();
  const SuspensionLaws laws =
      MakeSuspensionLawsAtPreload(spec, MetroTarget(), 23e3, ElementModel::kWave);
  // At f = 0 the transfer stiffness is K_T (1 + i eta) exactly.
  const std::complex<double> k = laws.vertical->At(0.0).k12;
  EXPECT_NEAR(k.real(), 1.03e6, 1e-3);
  EXPECT_NEAR(k.imag(), 0.12 * 1.03e6, 1e-3);
  // Peaks rise with preload (paper conclusion): first vertical wave peak at 30 kN above 20 kN.
  std::vector<double> f;
  for (double x = 100.0; x <= 300.0; x += 0.5) f.push_back(x);
  const auto s20 = ComputeElementSpectraAtPreload(spec, MetroTarget(), 20e3, f);
  const auto s30 = ComputeElementSpectraAtPreload(spec, MetroTarget(), 30e3, f);
  ASSERT_FALSE(s20[1].transfer_peaks_hz.empty());
  ASSERT_FALSE(s30[1].transfer_peaks_hz.empty());
  EXPECT_GT(s30[1].transfer_peaks_hz[0], s20[1].transfer_peaks_hz[0]);
}

TEST(PreloadBadInput, PreloadOutsideTableNamesPreloadAndRange) {
  try {
    TargetStiffnessAt(MetroTarget(), 50e3);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "metro_target_stiffness.csv.preload");
    const std::string what = e.what();
    EXPECT_NE(what.find("50000"), std::string::npos) << what;
    EXPECT_NE(what.find("[10000, 42500]"), std::string::npos) << what;
  }
  EXPECT_THROW(StaticStiffnessAt(MetroLoadDeflection(), 1e3), InputError);
  EXPECT_THROW(MakeSuspensionLawsAtPreload(MetroSuspensionTable1(), MetroTarget(), 5e3,
                                           ElementModel::kMassSpring),
               InputError);
}

TEST(PreloadBadInput, NonMonotonicTablesNameTheEntry) {
  LoadDeflectionTable table = MetroLoadDeflection();
  table.load_n[3] = table.load_n[2];  // a flat step: dF/du = 0 is not a monotonic table
  try {
    StaticStiffnessSegments(table);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "metro_load_deflection.csv.load[3]");
  }
  table = MetroLoadDeflection();
  table.deflection_m[5] = 0.0;
  try {
    ValidateLoadDeflection(table);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "metro_load_deflection.csv.deflection[5]");
  }
  table.deflection_m.pop_back();
  EXPECT_THROW(ValidateLoadDeflection(table), InputError);

  TargetStiffnessTable target = MetroTarget();
  target.preload_n[1] = 5e3;
  try {
    TargetStiffnessAt(target, 10e3);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "metro_target_stiffness.csv.preload[1]");
  }
  target = MetroTarget();
  target.vertical[2] = -1.0;
  try {
    ValidateTargetStiffness(target);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "metro_target_stiffness.csv.vertical[2]");
  }
}

}  // namespace analysis_preload_test
}  // namespace nvh
