// The on-disk content store: round trip, corruption detected by the checksum and recomputed by
// the caller, least-recently-used eviction under the size bound, concurrent writers of one key,
// and only its own files touched.
#include "core/content_store.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "core/hash.h"

namespace nvh {
namespace core_content_store_test {

namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::path(NVH_TEST_OUTPUT_DIR) / "content_store" / name;
  fs::remove_all(dir);
  return dir;
}

std::string Key(const std::string& text) {
  ContentHasher h;
  h.Add(text);
  return h.Hex128();
}

fs::path EntryFile(const fs::path& dir, const std::string& key) {
  return dir / key.substr(0, 2) / (key + ".nvhc");
}

TEST(ContentHasher, SizesAreHashedSoConcatenationsDiffer) {
  ContentHasher a, b;
  a.Add(std::string_view("ab"));
  a.Add(std::string_view("c"));
  b.Add(std::string_view("a"));
  b.Add(std::string_view("bc"));
  EXPECT_NE(a.Hex128(), b.Hex128());
  EXPECT_EQ(a.Hex128().size(), 32u);
  EXPECT_EQ(Key("same"), Key("same"));
  // -0.0 and 0.0 compare equal but are different inputs: keys go by bits.
  ContentHasher z1, z2;
  z1.Add(0.0);
  z2.Add(-0.0);
  EXPECT_NE(z1.Hex128(), z2.Hex128());
}

TEST(ContentStore, RoundTripAndMiss) {
  const fs::path dir = FreshDir("round_trip");
  ContentStore store(dir, 1 << 20);
  const std::string key = Key("entry"), payload("bytes\0with a zero", 17);
  EXPECT_FALSE(store.Get(key));
  ASSERT_TRUE(store.Put(key, payload));
  const auto got = store.Get(key);
  ASSERT_TRUE(got);
  EXPECT_EQ(*got, payload);
  EXPECT_EQ(store.stats().hits, 1);
  EXPECT_EQ(store.stats().misses, 1);
  EXPECT_EQ(store.stats().writes, 1);
  // A second store on the same folder (another run) sees it.
  ContentStore again(dir, 1 << 20);
  EXPECT_EQ(again.Get(key).value_or(""), payload);
}

TEST(ContentStore, CorruptEntryIsDetectedRemovedAndReplaced) {
  const fs::path dir = FreshDir("corrupt");
  ContentStore store(dir, 1 << 20);
  const std::string key = Key("corrupt");
  const std::string payload(1000, 'x');
  ASSERT_TRUE(store.Put(key, payload));
  const fs::path file = EntryFile(dir, key);
  {  // flip one payload byte in place
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(500);
    f.put('y');
  }
  EXPECT_FALSE(store.Get(key));
  EXPECT_EQ(store.stats().corrupt, 1);
  EXPECT_FALSE(fs::exists(file));
  {  // a truncated file (a copy cut short) is refused too
    ASSERT_TRUE(store.Put(key, payload));
    fs::resize_file(file, fs::file_size(file) - 1);
    EXPECT_FALSE(store.Get(key));
    EXPECT_EQ(store.stats().corrupt, 2);
  }
  ASSERT_TRUE(store.Put(key, payload));
  EXPECT_EQ(store.Get(key).value_or(""), payload);
}

TEST(ContentStore, LeastRecentlyUsedGoesFirstUnderTheBound) {
  const fs::path dir = FreshDir("lru");
  // Each entry is 26 header bytes + 1000: the bound holds two of them, not three.
  ContentStore store(dir, 2 * 1026 + 500);
  const std::string a = Key("a"), b = Key("b"), c = Key("c");
  const std::string payload(1000, 'p');
  ASSERT_TRUE(store.Put(a, payload));
  ASSERT_TRUE(store.Put(b, payload));
  // Make `a` older than `b` on the clock, then use it: b is now the least recently used.
  fs::last_write_time(EntryFile(dir, a), fs::file_time_type::clock::now() - std::chrono::hours(2));
  fs::last_write_time(EntryFile(dir, b), fs::file_time_type::clock::now() - std::chrono::hours(1));
  ASSERT_TRUE(store.Get(a));
  ASSERT_TRUE(store.Put(c, payload));
  EXPECT_TRUE(fs::exists(EntryFile(dir, a)));
  EXPECT_FALSE(fs::exists(EntryFile(dir, b)));
  EXPECT_TRUE(fs::exists(EntryFile(dir, c)));
  EXPECT_EQ(store.stats().evictions, 1);
}

TEST(ContentStore, ConcurrentWritersAndReadersOfOneKey) {
  const fs::path dir = FreshDir("concurrent");
  ContentStore store(dir, 64 << 20);
  const std::string key = Key("shared");
  const std::string payload(1 << 20, 'q');
  std::vector<std::thread> threads;
  std::atomic<int> bad{0};
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 10; ++i) {
        if (!store.Put(key, payload)) ++bad;
        const auto got = store.Get(key);
        if (got && *got != payload) ++bad;  // never a partial entry
      }
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(bad.load(), 0);
  EXPECT_EQ(store.stats().corrupt, 0);
  // No temporary file is left behind.
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
}

TEST(ContentStore, TouchesOnlyItsOwnFiles) {
  const fs::path dir = FreshDir("own_files");
  fs::create_directories(dir / "ab");
  {
    std::ofstream(dir / "notes.txt") << "user file";
    std::ofstream(dir / "ab" / "other.bin") << std::string(10000, 'u');
  }
  ContentStore store(dir, 100);  // a bound below the user's files
  ASSERT_TRUE(store.Put(Key("x"), std::string(10, 'x')));
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));
  EXPECT_TRUE(fs::exists(dir / "ab" / "other.bin"));
}

TEST(ContentStore, UnwritableFolderIsReportedNotThrown) {
  const fs::path dir = FreshDir("unwritable");
  fs::create_directories(dir.parent_path());
  std::ofstream(dir) << "a file where the folder should be";
  ContentStore store(dir, 1 << 20);
  EXPECT_FALSE(store.Put(Key("y"), "payload"));
  EXPECT_EQ(store.stats().write_failures, 1);
  EXPECT_NE(store.last_error().find(dir.string()), std::string::npos) << store.last_error();
  EXPECT_FALSE(store.Get(Key("y")));
  fs::remove(dir);
}

TEST(ContentStore, DefaultFolderFollowsXdg) {
  const char* old_xdg = std::getenv("XDG_CACHE_HOME");
  const std::string saved = old_xdg ? old_xdg : "";
  setenv("XDG_CACHE_HOME", "/tmp/xdg-test", 1);
  EXPECT_EQ(DefaultCacheDir(), fs::path("/tmp/xdg-test/nvhreport"));
  setenv("XDG_CACHE_HOME", "relative/ignored", 1);  // the XDG spec: relative paths are invalid
  const char* home = std::getenv("HOME");
  if (home) {
    EXPECT_EQ(DefaultCacheDir(), fs::path(home) / ".cache" / "nvhreport");
  }
  if (old_xdg) {
    setenv("XDG_CACHE_HOME", saved.c_str(), 1);
  } else {
    unsetenv("XDG_CACHE_HOME");
  }
}

}  // namespace core_content_store_test
}  // namespace nvh
