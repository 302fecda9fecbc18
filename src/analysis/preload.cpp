#include "analysis/preload.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/format.h"

namespace nvh {
namespace {

std::string Entry(const std::string& where, const char* column, size_t i) {
  return where + "." + column + "[" + std::to_string(i) + "]";
}

// Finite, strictly increasing; `positive` additionally requires every value > 0.
void RequireColumn(const std::string& where, const char* column, const std::vector<double>& v,
                   bool increasing, bool positive, const char* unit) {
  for (size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      throw InputError(Entry(where, column, i), std::string("expected a finite value in ") + unit);
    }
    if (positive && !(v[i] > 0.0)) {
      throw InputError(Entry(where, column, i), std::string("expected a positive value in ") +
                                                    unit + ", got " + Fmt(v[i], "%.6g"));
    }
    if (increasing && i > 0 && !(v[i] > v[i - 1])) {
      throw InputError(Entry(where, column, i),
                       std::string("expected strictly increasing values (monotonic table), got ") +
                           Fmt(v[i], "%.6g") + " " + unit + " after " + Fmt(v[i - 1], "%.6g") +
                           " " + unit);
    }
  }
}

void RequireInRange(const std::string& where, const std::vector<double>& preload, double p) {
  if (!(std::isfinite(p) && p >= preload.front() && p <= preload.back())) {
    throw InputError(where + ".preload",
                     "preload " + Fmt(p, "%.6g") + " N is outside the table's range [" +
                         Fmt(preload.front(), "%.6g") + ", " + Fmt(preload.back(), "%.6g") + "] N");
  }
}

}  // namespace

void ValidateLoadDeflection(const LoadDeflectionTable& table) {
  if (table.load_n.size() != table.deflection_m.size()) {
    throw InputError(table.where, "expected as many loads as deflections, got " +
                                      std::to_string(table.load_n.size()) + " and " +
                                      std::to_string(table.deflection_m.size()));
  }
  if (table.load_n.size() < 2) {
    throw InputError(table.where, "expected at least two load-deflection points");
  }
  RequireColumn(table.where, "deflection", table.deflection_m, true, false, "m");
  RequireColumn(table.where, "load", table.load_n, true, false, "N");
}

std::vector<StaticStiffnessSegment> StaticStiffnessSegments(const LoadDeflectionTable& table) {
  ValidateLoadDeflection(table);
  std::vector<StaticStiffnessSegment> out;
  for (size_t i = 0; i + 1 < table.load_n.size(); ++i) {
    const double df = table.load_n[i + 1] - table.load_n[i];
    const double du = table.deflection_m[i + 1] - table.deflection_m[i];
    out.push_back({table.load_n[i], table.load_n[i + 1], df / du});
  }
  return out;
}

double StaticStiffnessAt(const LoadDeflectionTable& table, double preload_n) {
  const std::vector<StaticStiffnessSegment> segments = StaticStiffnessSegments(table);
  RequireInRange(table.where, table.load_n, preload_n);
  for (const StaticStiffnessSegment& s : segments) {
    if (preload_n < s.load_hi_n) return s.stiffness;
  }
  return segments.back().stiffness;  // preload at the table's last point
}

void ValidateTargetStiffness(const TargetStiffnessTable& table) {
  const size_t n = table.preload_n.size();
  if (n == 0) throw InputError(table.where, "expected at least one preload");
  if (table.vertical.size() != n || table.lateral.size() != n) {
    throw InputError(table.where, "expected one vertical and one lateral stiffness per preload (" +
                                      std::to_string(n) + "), got " +
                                      std::to_string(table.vertical.size()) + " and " +
                                      std::to_string(table.lateral.size()));
  }
  RequireColumn(table.where, "preload", table.preload_n, true, false, "N");
  RequireColumn(table.where, "vertical", table.vertical, false, true, "N/m");
  RequireColumn(table.where, "lateral", table.lateral, false, true, "N/m");
}

TargetStiffness TargetStiffnessAt(const TargetStiffnessTable& table, double preload_n) {
  ValidateTargetStiffness(table);
  const std::vector<double>& p = table.preload_n;
  RequireInRange(table.where, p, preload_n);
  if (p.size() == 1) return {table.vertical[0], table.lateral[0]};
  // The interval [p_i, p_(i+1)] holding the preload; linear in between.
  const size_t hi = std::min<size_t>(
      p.size() - 1,
      std::max<size_t>(1, std::upper_bound(p.begin(), p.end(), preload_n) - p.begin()));
  const size_t lo = hi - 1;
  const double t = (preload_n - p[lo]) / (p[hi] - p[lo]);
  return {table.vertical[lo] + t * (table.vertical[hi] - table.vertical[lo]),
          table.lateral[lo] + t * (table.lateral[hi] - table.lateral[lo])};
}

PreloadState EvaluatePreload(const LoadDeflectionTable& load_deflection,
                             const TargetStiffnessTable& target, double preload_n) {
  PreloadState s;
  s.preload_n = preload_n;
  s.static_stiffness = StaticStiffnessAt(load_deflection, preload_n);
  s.target = TargetStiffnessAt(target, preload_n);
  return s;
}

SuspensionLaws MakeSuspensionLawsAtPreload(const LayeredElementSpec& spec,
                                           const TargetStiffnessTable& target, double preload_n,
                                           ElementModel model) {
  return MakeSuspensionLaws(spec, TargetStiffnessAt(target, preload_n), model);
}

std::vector<ElementSpectrum> ComputeElementSpectraAtPreload(
    const LayeredElementSpec& spec, const TargetStiffnessTable& target, double preload_n,
    const std::vector<double>& frequency_hz) {
  return ComputeElementSpectra(spec, TargetStiffnessAt(target, preload_n), frequency_hz);
}

}  // namespace nvh
