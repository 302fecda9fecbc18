#pragma once
// Mathematical constants shared by every layer (one definition, so no file carries its own).

#include <complex>
#include <numbers>

namespace nvh {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;
inline constexpr std::complex<double> kI{0.0, 1.0};  // the imaginary unit

}  // namespace nvh
