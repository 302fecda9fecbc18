// A content-addressed cache on disk. Entries are named by a key, the hex digest of everything
// that determines them (core/hash.h), and hold opaque bytes that the caller serialises.
//
// Layout: <dir>/<first two key digits>/<key>.nvhc, each file a header (magic "NVHCACHE1\n",
// payload size, XXH3-64 checksum of the payload; 8-byte integers in machine order) followed by
// the payload. The store only ever creates, reads and removes files with its own suffixes
// (.nvhc and .nvhc.tmp) under `dir`.
//
// - Atomic: Put writes a temporary file in the entry's folder and renames it into place, so a
//   concurrent reader (another thread or nvhreport process) sees the old entry, the new one or
//   none, never a part. Two writers of one key write the same bytes; the last rename wins.
// - Verified: Get checks the magic, the size and the checksum; an entry that fails is removed and
//   reported as a miss (the caller recomputes and puts it again).
// - Bounded: a Get refreshes the entry's modification time; after a Put the least recently used
//   entries are removed while the store holds more than max_bytes. Temporary files older than an
//   hour (left by a killed run) go too.
// - Never fatal: a cache that cannot be written (permissions, full disk) makes Put return false
//   and last_error() say why; the caller carries on without it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>

namespace nvh {

struct ContentStoreStats {
  int hits = 0;
  int misses = 0;
  int corrupt = 0;  // entries that failed their check (counted in misses too), removed
  int writes = 0;
  int write_failures = 0;
  int evictions = 0;
};

class ContentStore {
 public:
  // max_bytes > 0. The folder is created on the first Put.
  ContentStore(std::filesystem::path dir, std::uint64_t max_bytes);

  // The payload stored under `key` (hex digits only), or nullopt.
  std::optional<std::string> Get(const std::string& key);
  bool Put(const std::string& key, const std::string& payload);

  const std::filesystem::path& dir() const { return dir_; }
  std::uint64_t max_bytes() const { return max_bytes_; }
  ContentStoreStats stats() const;
  std::string last_error() const;

 private:
  std::filesystem::path EntryPath(const std::string& key) const;
  void Evict();

  std::filesystem::path dir_;
  std::uint64_t max_bytes_;
  mutable std::mutex mutex_;  // guards stats_ and last_error_, and serialises eviction
  ContentStoreStats stats_;
  std::string last_error_;
};

// The default cache folder: $XDG_CACHE_HOME/nvhreport, else $HOME/.cache/nvhreport; empty when
// neither variable is set.
std::filesystem::path DefaultCacheDir();

}  // namespace nvh
