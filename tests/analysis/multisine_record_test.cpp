// Where acoustics' synthesis meets model's input history (the analysis layer sees both): a
// MultisineFunction over SynthesizePsd's lines reproduces the record's samples and exact
// derivatives at the sample times.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "acoustics/synthesis.h"
#include "model/multisine_function.h"

namespace nvh {
namespace analysis_multisine_record_test {

TEST(MultisineFunction, AgreesWithTheSynthesizedRecordAtItsSamples) {
  const PsdSynthesisSettings s{
      {1.0, 4.0, 60.0, 90.0}, {0.0, 1e-4, 1e-5, 0.0}, 512.0, 8.0, 42, true, "track"};
  SynthesizedRecord r = SynthesizePsd(s);
  const std::vector<double> sleeper{2e-6};
  const auto passage = PassageHarmonics(30.0, 0.6, sleeper, {}, "sleepers");  // 50 Hz
  AddLines(r, passage, "sleepers");
  const MultisineFunction f(r.lines, 0.0, 0.0, "track");
  // Scales sum A w^p; agreement to 1e-11 of them (FFT rounding ~ eps log2 N, and the argument's
  // rounding ~ eps 2 pi f t <= 1e-12 rad over this 8 s record).
  double scale[3] = {0.0, 0.0, 0.0};
  for (const auto& l : r.lines) {
    const double w = 2.0 * std::numbers::pi * l.frequency_hz;
    scale[0] += l.amplitude;
    scale[1] += l.amplitude * w;
    scale[2] += l.amplitude * w * w;
  }
  for (std::size_t i = 0; i < r.value.size(); i += 37) {
    const TimeValue y = f.At(static_cast<double>(i) / s.sample_rate_hz);
    EXPECT_NEAR(y.value, r.value[i], 1e-11 * scale[0]) << i;
    EXPECT_NEAR(y.rate, r.rate[i], 1e-11 * scale[1]) << i;
    EXPECT_NEAR(y.acceleration, r.acceleration[i], 1e-11 * scale[2]) << i;
  }
}

}  // namespace analysis_multisine_record_test
}  // namespace nvh
