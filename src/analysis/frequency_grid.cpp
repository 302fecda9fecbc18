// Resonance-refined frequency grids and the resolution check of sampled peaks.
#include "analysis/frequency_grid.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace nvh {
namespace {

// Lines per half-power bandwidth in the band (spacing B/4) and the skirts' growth ratio.
constexpr double kLinesPerBandwidth = 4.0;
constexpr double kSkirtStepRatio = 0.25;

// Offsets s >= 0 from f_n: 0, h, 2h, ... up to B, then s += s/4, while the step stays below the
// base spacing; none when h already is at least the base spacing.
std::vector<double> Offsets(double bandwidth_hz, double base_step_hz) {
  const double h = bandwidth_hz / kLinesPerBandwidth;
  if (h >= base_step_hz) return {};  // the base grid resolves it already
  std::vector<double> s{0.0};
  for (;;) {
    const double step = std::max(h, kSkirtStepRatio * s.back());
    if (step >= base_step_hz) break;
    s.push_back(s.back() + step);
  }
  return s;
}

}  // namespace

std::vector<double> RefineAroundResonances(const std::vector<double>& base, double base_step_hz,
                                           const std::vector<GridResonance>& resonances) {
  NVH_CHECK(!base.empty() && std::is_sorted(base.begin(), base.end()), "an ascending base grid");
  NVH_CHECK(base_step_hz > 0, "a positive base spacing");
  const double lo = base.front(), hi = base.back();
  std::vector<double> f = base;
  for (const GridResonance& r : resonances) {
    if (!(r.loss_factor > 0) || !(r.frequency_hz > 0)) continue;
    const double bandwidth = r.frequency_hz * r.loss_factor;
    // Only resonances whose refined region reaches into the sweep.
    const double reach = 4.0 * base_step_hz + bandwidth;
    if (r.frequency_hz + reach < lo || r.frequency_hz - reach > hi) continue;
    for (double s : Offsets(bandwidth, base_step_hz))
      for (double x : {r.frequency_hz - s, r.frequency_hz + s})
        if (x >= lo && x <= hi) f.push_back(x);
  }
  std::sort(f.begin(), f.end());
  std::vector<double> out;
  out.reserve(f.size());
  for (double x : f)
    if (out.empty() || x - out.back() > 1e-9) out.push_back(x);
  return out;
}

int LinesInHalfPowerBand(const std::vector<double>& f, const GridResonance& r) {
  const double lo = r.frequency_hz * (1 - 0.5 * r.loss_factor);
  const double hi = r.frequency_hz * (1 + 0.5 * r.loss_factor);
  return static_cast<int>(
      std::count_if(f.begin(), f.end(), [&](double x) { return x >= lo && x <= hi; }));
}

std::vector<SampledPeak> UnderResolvedPeaks(const std::vector<double>& l, int min_lines) {
  std::vector<SampledPeak> out;
  const size_t n = l.size();
  for (size_t i = 1; i + 1 < n; ++i) {
    if (!std::isfinite(l[i - 1]) || !std::isfinite(l[i]) || !std::isfinite(l[i + 1])) continue;
    if (!(l[i] > l[i - 1] && l[i] >= l[i + 1])) continue;
    const double floor = l[i] - kHalfPowerDb;
    size_t a = i, b = i;
    while (a > 0 && std::isfinite(l[a - 1]) && l[a - 1] >= floor) --a;
    while (b + 1 < n && std::isfinite(l[b + 1]) && l[b + 1] >= floor) ++b;
    // The run must end on a finite sample below the half-power level on both sides.
    if (a == 0 || b + 1 == n || !std::isfinite(l[a - 1]) || !std::isfinite(l[b + 1])) continue;
    const int count = static_cast<int>(b - a + 1);
    if (count < min_lines) out.push_back({i, count});
  }
  return out;
}

std::vector<double> LogSpacedLines(double lo, double hi, int n) {
  std::vector<double> f(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    f[static_cast<size_t>(i)] = lo * std::pow(hi / lo, n > 1 ? double(i) / (n - 1) : 0.0);
  return f;
}

}  // namespace nvh
