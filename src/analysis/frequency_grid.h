// Frequency lines that resolve lightly damped resonances, and checks of how well a sampled level
// curve resolves its peaks.
//
// A mode at f_n with (effective) loss factor eta has the half-power bandwidth B = f_n eta: for
// hysteretic damping |H|^2 = 1 / ((1 - r^2)^2 + eta^2), r = f / f_n, falls to half its peak at
// r^2 = 1 +- eta, i.e. f = f_n (1 +- eta/2) to first order. A grid of spacing df misses the peak
// level by up to 10 lg(1 + (df / B)^2) dB when a line sits df/2 from it: 1 Hz lines on a
// 532 Hz mode with eta = 0.001 (B = 0.53 Hz) can read 6 dB low.
//
// The refinement rule (RefineAroundResonances): within each half-power band
// [f_n (1 - eta/2), f_n (1 + eta/2)] lines every h = B/4 (the peak is then sampled within h/2 =
// B/8 of its top, at most 10 lg(1 + 1/16) = 0.26 dB low), out to +-B; beyond, on the skirts, the
// spacing grows with the distance s from f_n as s/4 (there |H| falls as 1/s, so adjacent lines
// differ by at most 20 lg(1.25) = 1.9 dB) until it reaches the base spacing. A mode whose
// B/4 is already at least the base spacing adds nothing. The lines are merged with the base grid,
// sorted and deduplicated; the base lines are all kept.
//
// Units: Hz, dB.
#pragma once

#include <cstddef>
#include <vector>

namespace nvh {

// Half power below a peak: 10 lg 2 dB.
inline constexpr double kHalfPowerDb = 3.0102999566398120;

// n lines from lo to hi (both kept), equally spaced on a log axis; n = 1 gives {lo}. 0 < lo < hi.
std::vector<double> LogSpacedLines(double lo, double hi, int n);

struct GridResonance {
  double frequency_hz = 0;  // f_n
  double loss_factor = 0;   // eta_n (modal, effective); <= 0: an undamped mode, not refined
};

// `base` (ascending) with the lines of the rule above for every resonance, kept inside
// [base.front(), base.back()]; base_step_hz is the spacing the base grid has (where the skirts
// stop). Sorted, no two lines closer than 1e-9 Hz.
std::vector<double> RefineAroundResonances(const std::vector<double>& base, double base_step_hz,
                                           const std::vector<GridResonance>& resonances);

// Lines of `frequency_hz` inside the half-power band [f_n (1 - eta/2), f_n (1 + eta/2)].
int LinesInHalfPowerBand(const std::vector<double>& frequency_hz, const GridResonance& r);

// A local maximum of a sampled level curve and how many contiguous lines around it lie within
// kHalfPowerDb of it.
struct SampledPeak {
  size_t line = 0;
  int lines_within_half_power = 0;
};

// The interior local maxima of `level_db` (L[i] > L[i-1], L[i] >= L[i+1]) that fewer than
// `min_lines` contiguous lines within kHalfPowerDb of the maximum resolve. A maximum whose
// half-power run reaches either end of the curve, or a sample that is not finite (a cancelled
// response left out as NaN), is not judged.
std::vector<SampledPeak> UnderResolvedPeaks(const std::vector<double>& level_db, int min_lines = 3);

}  // namespace nvh
