// Natural modes kept in a ContentStore (core/content_store.h) between runs: the key is a digest
// of everything ComputeModes reads, the value the ModalResult's bytes.
//
// The key covers: the stiffness and mass matrices (pattern and values), the fixed DOFs, the
// constraints, the node positions (effective masses), every frequency-dependent spring's DOFs and
// the real parts of its law at the reference frequency (what enters K), every ModalOptions field,
// the software version, the executable's own fingerprint (core/hash.h: a rebuilt binary never
// takes another build's entries) and the format version below. It leaves out what the modes do not
// depend on: the damping matrices and the DOF owners' names. A change to any covered input gives
// another key, so an entry is never stale; a change elsewhere (a figure key) reuses the entry.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/content_store.h"
#include "solve/modes.h"

namespace nvh {

// 32 hex digits.
std::string ModalCacheKey(const StructuralSystem& system, const ModalOptions& options);

// Exact bytes of every field (doubles bit for bit), and back. nullopt: not a ModalResult of this
// format version (a truncated or foreign payload).
std::string SerializeModes(const ModalResult& modes);
std::optional<ModalResult> DeserializeModes(const std::string& bytes);

// ComputeModes through the store: an intact entry is returned as it was computed (statistics
// included), a miss is computed and stored. `store` may be null (compute). `hit` (optional) says
// which happened.
ModalResult CachedModes(ContentStore* store, const StructuralSystem& system,
                        const ModalOptions& options, bool* hit = nullptr);

}  // namespace nvh
