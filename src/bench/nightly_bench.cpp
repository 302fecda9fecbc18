// `nvhreport-bench nightly`: what a nightly job sees. Every scenarios/*.toml (relative to the
// working directory) runs twice into a temporary folder with a fresh modal-basis cache there: cold
// (empty cache) and warm (the cache the cold run left). Scenarios run on one thread per core, as
// `nvhreport run` does. Printed: each scenario's time per pass, the five longest stages of each
// cold run, the process's peak memory, and the warm/cold ratio of the whole batch, both measured
// in this command.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "app/scenario_runner.h"
#include "bench/benchmarks.h"
#include "core/content_store.h"
#include "core/paths.h"
#include "report/figures.h"

namespace nvh::bench {
namespace {

namespace fs = std::filesystem;

struct Pass {
  double seconds = 0;
  std::vector<double> scenario_seconds;
  std::vector<StageClock> clocks;
  std::vector<Clock::time_point> ends;
  int failed = 0;
};

Pass RunAll(const std::vector<fs::path>& files, const fs::path& out, ContentStore& cache) {
  RunContext ctx;
  ctx.out_root = out;
  FigureMaker figures;
  figures.SetCache(&cache);
  ctx.figures = &figures;
  ctx.template_dir = ResourceDir("templates");
  ctx.cache = &cache;
  Pass p;
  p.scenario_seconds.assign(files.size(), 0);
  p.clocks.resize(files.size());
  p.ends.resize(files.size());
  std::vector<int> ok(files.size(), 0);
  std::atomic<size_t> next{0};
  const Clock::time_point t0 = Clock::now();
  auto worker = [&] {
    for (size_t i = next++; i < files.size(); i = next++) {
      const Clock::time_point s0 = Clock::now();
      const ScenarioOutcome o = RunScenarioFile(files[i], ctx, p.clocks[i]);
      p.ends[i] = Clock::now();
      p.scenario_seconds[i] = SecondsSince(s0);
      ok[i] = o.entry.ok;
      if (!o.entry.ok)
        std::fprintf(stderr, "nvhreport-bench nightly: %s failed: %s\n", files[i].c_str(),
                     o.entry.error.c_str());
    }
  };
  const int jobs = std::max(1, std::min<int>(static_cast<int>(std::thread::hardware_concurrency()),
                                             static_cast<int>(files.size())));
  std::vector<std::thread> pool;
  for (int j = 1; j < jobs; ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  p.seconds = SecondsSince(t0);
  p.failed = static_cast<int>(std::count(ok.begin(), ok.end(), 0));
  return p;
}

void PrintLongestStages(const std::string& stem, const StageClock& clock, Clock::time_point end) {
  struct Stage {
    double seconds;
    std::string name;
  };
  std::vector<Stage> stages;
  const auto& st = clock.stages();
  for (size_t i = 0; i < st.size(); ++i) {
    const Clock::time_point e = i + 1 < st.size() ? st[i + 1].at : end;
    stages.push_back({std::chrono::duration<double>(e - st[i].at).count(), st[i].name});
  }
  std::stable_sort(stages.begin(), stages.end(),
                   [](const Stage& a, const Stage& b) { return a.seconds > b.seconds; });
  for (size_t i = 0; i < std::min<size_t>(5, stages.size()); ++i)
    std::printf("cold_stage,%s,%.2f,\"%s\"\n", stem.c_str(), stages[i].seconds,
                stages[i].name.c_str());
}

}  // namespace

int RunNightlyBench(const BenchOptions&) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("scenarios", ec))
    if (e.is_regular_file() && e.path().extension() == ".toml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::fprintf(stderr, "nvhreport-bench nightly: no scenarios/*.toml in %s\n",
                 fs::current_path().c_str());
    return kExitUsage;
  }
  const fs::path tmp =
      fs::temp_directory_path() / ("nvhreport_bench_nightly_" + std::to_string(::getpid()));
  ContentStore cache(tmp / "cache", std::uint64_t{16} << 30);
  const Pass cold = RunAll(files, tmp / "cold", cache);
  const Pass warm = RunAll(files, tmp / "warm", cache);
  fs::remove_all(tmp, ec);
  std::printf("pass,scenario,seconds\n");
  for (size_t i = 0; i < files.size(); ++i) {
    const std::string stem = files[i].stem().string();
    std::printf("cold,%s,%.2f\nwarm,%s,%.2f\n", stem.c_str(), cold.scenario_seconds[i],
                stem.c_str(), warm.scenario_seconds[i]);
  }
  for (size_t i = 0; i < files.size(); ++i)
    PrintLongestStages(files[i].stem().string(), cold.clocks[i], cold.ends[i]);
  const ContentStoreStats s = cache.stats();
  std::printf(
      "cold_total_s,%.2f\nwarm_total_s,%.2f\nwarm_over_cold,%.3f\ncores,%u\ncache_hits,%d\n"
      "cache_writes,%d\npeak_rss_mb,%.0f\n",
      cold.seconds, warm.seconds, warm.seconds / cold.seconds, std::thread::hardware_concurrency(),
      s.hits, s.writes, PeakRssMb());
  return cold.failed + warm.failed > 0 ? kExitFailed : kExitOk;
}

}  // namespace nvh::bench
