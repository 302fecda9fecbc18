// The sub-benchmarks of nvhreport-bench: speed and memory of the structural engine, the
// renderer, the image comparison and the structure-borne noise chain, printed as times and as
// ratios within the same run (never a timed test). Each prints CSV-like lines to stdout and
// returns an exit code; the table in main.cpp names them.
#pragma once

#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/progress.h"

namespace nvh::bench {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;  // the benchmark could not run to the end
inline constexpr int kExitUsage = 2;   // bad command line

struct BenchOptions {
  double max_frequency_hz = 1500;                                 // eigen solve limit of `fe`
  double step_hz = 0.25;                                          // sweep resolution of `fe`
  std::filesystem::path scenario = "scenarios/metro_bogie.toml";  // for `structure_borne_noise`
};

using Clock = std::chrono::steady_clock;

inline double SecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Records when each progress stage of a run began (a stage lasts until the next one starts).
class StageClock final : public ProgressSink {
 public:
  void Stage(std::string_view name) override {
    stages_.push_back({std::string(name), Clock::now()});
  }
  void Warning(std::string_view) override {}
  struct Entry {
    std::string name;
    Clock::time_point at;
  };
  const std::vector<Entry>& stages() const { return stages_; }

 private:
  std::vector<Entry> stages_;
};

// Peak resident set of this process so far (MB).
inline double PeakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// fe_bench.cpp: assembly, eigen solve and sweep at two mesh densities, then CalculiX.
int RunFeBench(const BenchOptions& options);
// render_bench.cpp: ODS frame rate, ms per chart type, WebP encode.
int RunRenderBench(const BenchOptions& options);
// compare_bench.cpp: ms per 1280x720 image pair against rendering the same chart.
int RunCompareBench(const BenchOptions& options);
// structure_borne_noise_bench.cpp: the chain of options.scenario, per stage.
int RunStructureBorneNoiseBench(const BenchOptions& options);
// nightly_bench.cpp: cold and warm runs of every scenarios/*.toml, stages, memory, warm/cold.
int RunNightlyBench(const BenchOptions& options);

}  // namespace nvh::bench
