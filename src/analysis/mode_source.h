// Where the FE analyses take the natural modes of a model from. A ModeSource answers a request
// (ModalOptions on a StructuralSystem) with modes it computes or already has: SharedModes gives
// the analyses of one scenario run one eigen solve per model, since the modes up to a lower
// frequency are a prefix of those up to a higher one.
//
// The modes' reference frequency (where frequency-dependent springs enter K with their real
// part) may then differ from the request's: a shared solve takes the lowest of its requests. The
// reduced models built on the modes use the modes' own reference frequency and the springs'
// exact dynamic stiffness at every frequency, so the basis is a Ritz basis either way; only the
// modal frequencies listed by an analysis depend on the choice.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "core/content_store.h"
#include "solve/modes.h"

namespace nvh {

class ModeSource {
 public:
  virtual ~ModeSource() = default;
  // The modes of `system` with every mode up to options.max_frequency_hz (and no more).
  virtual std::shared_ptr<const ModalResult> Modes(const StructuralSystem& system,
                                                   const ModalOptions& options) = 0;
  // Where work derived from the modes (reduced bases) is kept between runs; null: nowhere.
  virtual ContentStore* store() { return nullptr; }
};

// Computes every request on its own.
class DirectModes final : public ModeSource {
 public:
  std::shared_ptr<const ModalResult> Modes(const StructuralSystem& system,
                                           const ModalOptions& options) override;
};

// One eigen solve per model. Models are named by a key; Expect() announces the requests to come
// (before any is made), Bind() names the system a key's model was built as. The first request
// of a model computes the union of everything expected of it: the highest frequency limit and
// the lowest reference frequency. A request that asks for more than was computed (or with other
// solver settings) is solved again, and that larger result is kept. With a store
// (solve/modal_cache.h), each solve is first looked up there and a computed one is kept there.
class SharedModes final : public ModeSource {
 public:
  explicit SharedModes(ContentStore* store = nullptr) : store_(store) {}
  void Expect(const std::string& key, const ModalOptions& options);
  void Bind(const std::string& key, const StructuralSystem& system);
  std::shared_ptr<const ModalResult> Modes(const StructuralSystem& system,
                                           const ModalOptions& options) override;
  ContentStore* store() override { return store_; }
  int solves() const { return solves_; }          // eigen solves done so far
  int cache_hits() const { return cache_hits_; }  // solves the store answered instead

 private:
  std::shared_ptr<const ModalResult> Solve(const StructuralSystem& system,
                                           const ModalOptions& options);
  struct Entry {
    bool expected = false;
    ModalOptions merged;  // the union of the expected requests
    std::shared_ptr<const ModalResult> modes;
    ModalOptions computed;  // the options `modes` were computed with
  };
  std::map<std::string, Entry> entries_;
  std::map<const StructuralSystem*, std::string> keys_;
  ContentStore* store_ = nullptr;
  int solves_ = 0;
  int cache_hits_ = 0;
};

}  // namespace nvh
