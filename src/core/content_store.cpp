#include "core/content_store.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <system_error>
#include <tuple>
#include <vector>

#include "core/error.h"
#include "core/hash.h"

namespace nvh {
namespace {

namespace fs = std::filesystem;

constexpr char kMagic[] = "NVHCACHE1\n";
constexpr size_t kMagicSize = sizeof kMagic - 1;
constexpr size_t kHeaderSize = kMagicSize + 2 * sizeof(std::uint64_t);
constexpr char kSuffix[] = ".nvhc";
constexpr char kTempSuffix[] = ".nvhc.tmp";

bool ValidKey(const std::string& key) {
  return key.size() >= 8 && key.size() <= 128 && std::all_of(key.begin(), key.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

bool EndsWith(const std::string& s, const char* suffix) {
  const size_t n = std::strlen(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

// The payload of a complete, intact entry file, or nullopt.
std::optional<std::string> Verified(const std::string& bytes) {
  if (bytes.size() < kHeaderSize || bytes.compare(0, kMagicSize, kMagic) != 0) return std::nullopt;
  std::uint64_t size = 0, sum = 0;
  std::memcpy(&size, bytes.data() + kMagicSize, sizeof size);
  std::memcpy(&sum, bytes.data() + kMagicSize + sizeof size, sizeof sum);
  if (size != bytes.size() - kHeaderSize) return std::nullopt;
  if (Checksum64(bytes.data() + kHeaderSize, size) != sum) return std::nullopt;
  return bytes.substr(kHeaderSize);
}

std::string TempName(const std::string& key) {
  static std::atomic<unsigned> counter{0};
  return key + "." + std::to_string(::getpid()) + "." + std::to_string(counter++) + kTempSuffix;
}

}  // namespace

ContentStore::ContentStore(fs::path dir, std::uint64_t max_bytes)
    : dir_(std::move(dir)), max_bytes_(max_bytes) {
  NVH_CHECK(max_bytes_ > 0, "a content store needs a positive size bound");
}

fs::path ContentStore::EntryPath(const std::string& key) const {
  return dir_ / key.substr(0, 2) / (key + kSuffix);
}

std::optional<std::string> ContentStore::Get(const std::string& key) {
  NVH_CHECK(ValidKey(key), "content store keys are lower-case hex digests");
  const fs::path path = EntryPath(key);
  std::ifstream in(path, std::ios::binary);
  std::optional<std::string> payload;
  bool corrupt = false;
  if (in) {
    const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    payload = Verified(bytes);
    corrupt = !payload;
  }
  std::error_code ec;
  if (corrupt) fs::remove(path, ec);
  if (payload) fs::last_write_time(path, fs::file_time_type::clock::now(), ec);  // recently used
  std::lock_guard<std::mutex> lock(mutex_);
  if (payload) {
    ++stats_.hits;
  } else {
    ++stats_.misses;
    if (corrupt) ++stats_.corrupt;
  }
  return payload;
}

bool ContentStore::Put(const std::string& key, const std::string& payload) {
  NVH_CHECK(ValidKey(key), "content store keys are lower-case hex digests");
  const fs::path path = EntryPath(key);
  const fs::path temp = path.parent_path() / TempName(key);
  std::error_code ec;
  std::string failure;
  fs::create_directories(path.parent_path(), ec);
  if (ec) {
    failure = "cannot create " + path.parent_path().string() + ": " + ec.message();
  } else {
    const std::uint64_t size = payload.size(), sum = Checksum64(payload.data(), payload.size());
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out.write(kMagic, kMagicSize);
    out.write(reinterpret_cast<const char*>(&size), sizeof size);
    out.write(reinterpret_cast<const char*>(&sum), sizeof sum);
    out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
    out.close();
    if (!out) {
      failure = "cannot write " + temp.string() + " (disk full or no permission?)";
    } else {
      fs::rename(temp, path, ec);
      if (ec) failure = "cannot move " + temp.string() + " into place: " + ec.message();
    }
    if (!failure.empty()) fs::remove(temp, ec);
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!failure.empty()) {
      ++stats_.write_failures;
      last_error_ = failure;
      return false;
    }
    ++stats_.writes;
  }
  Evict();
  return true;
}

void ContentStore::Evict() {
  std::lock_guard<std::mutex> lock(mutex_);
  struct File {
    fs::file_time_type time;
    std::string path;
    std::uint64_t size;
  };
  std::vector<File> files;
  std::uint64_t total = 0;
  std::error_code ec;
  const auto stale = fs::file_time_type::clock::now() - std::chrono::hours(1);
  for (auto it = fs::recursive_directory_iterator(dir_, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    std::error_code e2;
    if (!it->is_regular_file(e2)) continue;
    const std::string name = it->path().filename().string();
    const auto time = it->last_write_time(e2);
    if (e2) continue;
    if (EndsWith(name, kTempSuffix)) {
      if (time < stale) fs::remove(it->path(), e2);
      continue;
    }
    if (!EndsWith(name, kSuffix)) continue;
    const std::uint64_t size = it->file_size(e2);
    if (e2) continue;
    files.push_back({time, it->path().string(), size});
    total += size;
  }
  std::sort(files.begin(), files.end(), [](const File& a, const File& b) {
    return std::tie(a.time, a.path) < std::tie(b.time, b.path);
  });
  for (const File& f : files) {
    if (total <= max_bytes_) break;
    std::error_code e2;
    if (fs::remove(f.path, e2)) {
      total -= f.size;
      ++stats_.evictions;
    }
  }
}

ContentStoreStats ContentStore::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

std::string ContentStore::last_error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_error_;
}

fs::path DefaultCacheDir() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && *xdg && fs::path(xdg).is_absolute()) return fs::path(xdg) / "nvhreport";
  const char* home = std::getenv("HOME");
  if (home && *home) return fs::path(home) / ".cache" / "nvhreport";
  return {};
}

}  // namespace nvh
