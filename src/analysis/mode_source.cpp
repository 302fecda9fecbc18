#include "analysis/mode_source.h"

#include <algorithm>

#include "core/error.h"
#include "solve/modal_cache.h"

namespace nvh {
namespace {

// Settings other than the range and the reference frequency must agree for modes to be shared.
bool SameSolverSettings(const ModalOptions& a, const ModalOptions& b) {
  return a.rigid_threshold_hz == b.rigid_threshold_hz && a.rigid_relative == b.rigid_relative &&
         a.slice_size == b.slice_size && a.dense_threshold == b.dense_threshold &&
         a.tolerance == b.tolerance;
}

ModalOptions Union(const ModalOptions& a, const ModalOptions& b) {
  ModalOptions u = a;
  u.max_frequency_hz = std::max(a.max_frequency_hz, b.max_frequency_hz);
  u.reference_frequency_hz = std::min(a.reference_frequency_hz, b.reference_frequency_hz);
  return u;
}

std::shared_ptr<const ModalResult> Prefix(const std::shared_ptr<const ModalResult>& modes,
                                          double max_frequency_hz) {
  if (modes->frequencies_hz.empty() || modes->frequencies_hz.back() <= max_frequency_hz)
    return modes;
  return std::make_shared<const ModalResult>(ModesUpTo(*modes, max_frequency_hz));
}

}  // namespace

std::shared_ptr<const ModalResult> DirectModes::Modes(const StructuralSystem& system,
                                                      const ModalOptions& options) {
  return std::make_shared<const ModalResult>(ComputeModes(system, options));
}

std::shared_ptr<const ModalResult> SharedModes::Solve(const StructuralSystem& system,
                                                      const ModalOptions& options) {
  bool hit = false;
  auto modes = std::make_shared<const ModalResult>(CachedModes(store_, system, options, &hit));
  ++(hit ? cache_hits_ : solves_);
  return modes;
}

void SharedModes::Expect(const std::string& key, const ModalOptions& options) {
  Entry& e = entries_[key];
  NVH_CHECK(!e.modes, "modes are expected before any is computed");
  e.merged = e.expected ? Union(e.merged, options) : options;
  e.expected = true;
}

void SharedModes::Bind(const std::string& key, const StructuralSystem& system) {
  keys_[&system] = key;
}

std::shared_ptr<const ModalResult> SharedModes::Modes(const StructuralSystem& system,
                                                      const ModalOptions& options) {
  const auto key = keys_.find(&system);
  if (key == keys_.end())  // a model nobody announced: nothing to share within the run
    return Solve(system, options);
  Entry& e = entries_[key->second];
  const bool covered = e.modes && SameSolverSettings(e.computed, options) &&
                       e.computed.max_frequency_hz >= options.max_frequency_hz;
  if (!covered) {
    ModalOptions want = options;
    if (e.expected && SameSolverSettings(e.merged, options)) want = Union(e.merged, options);
    if (e.modes && SameSolverSettings(e.computed, options)) want = Union(want, e.computed);
    e.modes = Solve(system, want);
    e.computed = want;
  }
  return Prefix(e.modes, options.max_frequency_hz);
}

}  // namespace nvh
