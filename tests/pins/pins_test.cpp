// Regression pins of key results (tests/pins/README.md). Each value was produced by the commit
// named beside it; the comment says which validation tests make it believable.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "analysis/phasing.h"
#include "analysis/structure_borne_noise.h"
#include "analysis/suspension_element.h"
#include "analysis/suspension_element_analysis.h"
#include "analysis/track.h"
#include "app/analysis_types.h"
#include "app/scenario/scenario.h"
#include "model/lumped_model.h"

namespace nvh {
namespace pins_pins_test {

const ElementSpectrum& Spectrum(const SuspensionElementResult& r, Direction d, ElementModel m) {
  for (const ElementSpectrum& s : r.spectra)
    if (s.direction == d && s.model == m) return s;
  ADD_FAILURE() << "no spectrum";
  return r.spectra.front();
}

// A shipped scenario as the product parses it (parsed once per test binary).
const Scenario& ShippedScenario(const std::string& stem) {
  static std::map<std::string, Scenario> loaded;
  auto it = loaded.find(stem);
  if (it == loaded.end())
    it = loaded
             .emplace(stem,
                      LoadScenario(std::string(NVH_SOURCE_DIR) + "/scenarios/" + stem + ".toml"))
             .first;
  return it->second;
}

// The settings of the analysis `name` of a shipped scenario.
template <class Settings>
Settings Shipped(const std::string& stem, const std::string& name) {
  for (const ScenarioAnalysis& a : ShippedScenario(stem).analyses)
    if (a.name == name) return std::any_cast<const Settings&>(a.settings);
  ADD_FAILURE() << stem << " has no analysis " << name;
  return {};
}

// Peak frequencies of |k12|, to the 0.5 Hz grid line. Commit 5155785. Believed right:
// MetroSpectra.PublishedResonanceFrequencies (the paper's "around 200 and 450 Hz" vertical and
// one lateral peak between 400 and 500 Hz), RodTwoPort.* (the wave two-port against its closed
// form and the many-mass limit), MetroSuspension.MassSpringPeaksNearUndampedChainModes.
TEST(PinSuspensionElement, TransferStiffnessPeaksToTheGridLine) {
  const SuspensionElementResult r = RunSuspensionElement(
      Shipped<SuspensionElementSettings>("metro_suspension_element", "primary"));
  const auto peaks = [&](Direction d, ElementModel m) {
    return Spectrum(r, d, m).transfer_peaks_hz;
  };
  EXPECT_EQ(peaks(Direction::kVertical, ElementModel::kWave),
            (std::vector<double>{211.5, 392.5, 545.5}));
  EXPECT_EQ(peaks(Direction::kVertical, ElementModel::kMassSpring),
            (std::vector<double>{271.5, 469.5}));
  EXPECT_EQ(peaks(Direction::kLateral, ElementModel::kWave), (std::vector<double>{473.0, 878.0}));
  EXPECT_EQ(peaks(Direction::kLateral, ElementModel::kMassSpring), (std::vector<double>{607.0}));
}

// The 11-DOF half vehicle (the fitted set) swept as the shipped minivan_subframe scenario does:
// phases 0-180 step 45, 30-600 Hz at 1 Hz, rms. Commit 5155785. Believed right:
// Phasing.NaturalFrequenciesAndLossFactorsMatchTable2 (Table 2's frequencies and loss factors to
// the printed digits), Phasing.ModalForcesFollowTable3, and the closed-form envelope test
// Phasing.EveryPhaseEnvelopeMatchesADensePhaseSweep.
TEST(PinPhasing, ElevenDofLargestDeltaLAndOutOfPhaseCancellation) {
  const PhasingSettings s = Shipped<PhasingSettings>("minivan_subframe", "seed002");
  ASSERT_EQ(s.sweep.response_dofs, (std::vector<std::string>{"z_bl", "z_sl", "z_sm", "z_dl"}));
  const PhaseSweepResult r = RunPhaseSweep(
      AssembleLumped(ShippedScenario("minivan_subframe").lumped_models.at(s.model)), s.sweep);
  ASSERT_EQ(r.points.size(), 4u);
  // The largest physical delta-L: at the left spindle, 31.95 dB at 169 Hz.
  const PointPhasing& dl = r.points[3];
  EXPECT_FALSE(FloorLimited(dl));
  EXPECT_NEAR(dl.all_cases.largest_delta_db, 31.95, 0.01);
  EXPECT_EQ(dl.all_cases.largest_delta_frequency_hz, 169.0);
  EXPECT_NEAR(r.points[0].all_cases.largest_delta_db, 28.72, 0.01);  // z_bl
  EXPECT_EQ(r.points[0].all_cases.largest_delta_frequency_hz, 188.0);
  // The subframe's mid-plane DOF cancels under out-of-phase excitation by symmetry: its 180 deg
  // case sits far below its in-phase level at every line (floor-limited delta-L).
  const PointPhasing& sm = r.points[2];
  EXPECT_TRUE(FloorLimited(sm));
  for (size_t i = 0; i < r.frequency_hz.size(); ++i)
    EXPECT_LT(sm.level_db[4][i], sm.level_db[0][i] - kPhasingCancelledBelowDb) << i;
}

// The pinned-pinned frequencies of the shipped track (scenarios/metro_bogie.toml: the 54E1 rail
// of TrackSettings, pads 800 / 156 MN/m, sleepers 1.0 m apart), closed form of the Timoshenko
// span. Commit 5155785. Believed right: Track.PinnedPinnedPeakMatchesClosedForm puts the discrete
// track's mid-span peak within 0.05 % of the closed form for the 60E1 and the 54E1 rail.
TEST(PinTrack, PinnedPinnedFrequencies) {
  const TrackParameters p =
      ToTrackParameters(Shipped<StructureBorneNoiseSettings>("metro_bogie", "rolling_noise").track);
  EXPECT_EQ(p.sleeper_spacing, 1.0);
  EXPECT_NEAR(PinnedPinnedFrequency(p, RailDirection::kVertical), 421.98, 0.01);
  EXPECT_NEAR(PinnedPinnedFrequency(p, RailDirection::kLateral), 194.62, 0.01);
}

}  // namespace pins_pins_test
}  // namespace nvh
