// A multisine input history with exact derivatives (model/multisine_function.h).
#include "model/multisine_function.h"

#include <cmath>
#include <numbers>
#include <utility>

#include "core/constants.h"
#include "core/error.h"

namespace nvh {
MultisineFunction::MultisineFunction(std::vector<MultisineLine> lines, double start_time,
                                     double fade_time, const std::string& where)
    : lines_(std::move(lines)), start_(start_time), fade_(fade_time) {
  for (std::size_t j = 0; j < lines_.size(); ++j) {
    const MultisineLine& l = lines_[j];
    const std::string at = "multisine line " + std::to_string(j) + ": ";
    if (!std::isfinite(l.frequency_hz) || l.frequency_hz < 0.0)
      throw InputError(where, at + "frequency must be finite and >= 0 Hz");
    if (!std::isfinite(l.amplitude)) throw InputError(where, at + "amplitude must be finite");
    if (!std::isfinite(l.phase_rad)) throw InputError(where, at + "phase must be finite");
  }
  if (!std::isfinite(start_time)) throw InputError(where, "start time (s) must be finite");
  if (!(fade_time >= 0.0) || !std::isfinite(fade_time))
    throw InputError(where, "fade time must be a finite value >= 0 s");
}

TimeValue MultisineFunction::Sum(double tau) const {
  TimeValue y;
  for (const MultisineLine& l : lines_) {
    // Whole cycles removed before the argument is formed: it stays within a few radians for
    // any tau, so long histories keep the accuracy of short ones.
    const double cycles = l.frequency_hz * tau;
    const double arg = 2.0 * kPi * (cycles - std::floor(cycles)) + l.phase_rad;
    const double c = std::cos(arg), s = std::sin(arg), w = 2.0 * kPi * l.frequency_hz;
    y.value += l.amplitude * c;
    y.rate -= l.amplitude * w * s;
    y.acceleration -= l.amplitude * w * w * c;
  }
  return y;
}

TimeValue MultisineFunction::At(double t) const {
  const double tau = t - start_;
  if (tau < 0.0) return {};
  const TimeValue y = Sum(tau);
  if (fade_ == 0.0 || tau >= fade_) return y;
  const double p = kPi / fade_, c = std::cos(p * tau), s = std::sin(p * tau);
  const double w = 0.5 * (1.0 - c), w1 = 0.5 * p * s, w2 = 0.5 * p * p * c;
  return {w * y.value, w1 * y.value + w * y.rate,
          w2 * y.value + 2.0 * w1 * y.rate + w * y.acceleration};
}

}  // namespace nvh
