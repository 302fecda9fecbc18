// `nvhreport-bench structure_borne_noise`: the structure-borne noise chain of a scenario (default
// the shipped metro bogie) run end to end into a temporary folder, timed per stage from the run's
// own progress stages, with the process's peak memory. The ratio line compares the sweep over all
// wheels and both stiffness variants with the one eigen solve it reuses, in the same run.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "app/scenario_runner.h"
#include "bench/benchmarks.h"
#include "core/paths.h"
#include "report/figures.h"

namespace nvh::bench {
namespace {

bool StartsWith(const std::string& s, std::string_view prefix) {
  return s.rfind(prefix, 0) == 0;
}

}  // namespace

int RunStructureBorneNoiseBench(const BenchOptions& options) {
  namespace fs = std::filesystem;
  const fs::path& scenario = options.scenario;
  const fs::path out = fs::temp_directory_path() /
                       ("nvhreport_bench_structure_borne_noise_" + std::to_string(::getpid()));
  RunContext ctx;
  ctx.out_root = out;
  FigureMaker figures;
  ctx.figures = &figures;
  ctx.template_dir = ResourceDir("templates");
  StageClock clock;
  const Clock::time_point t0 = Clock::now();
  const ScenarioOutcome o = RunScenarioFile(scenario, ctx, clock);
  const Clock::time_point t1 = Clock::now();
  fs::remove_all(out);
  if (!o.entry.ok) {
    std::fprintf(stderr, "nvhreport-bench structure_borne_noise: %s failed: %s\n",
                 scenario.string().c_str(), o.entry.error.c_str());
    return kExitFailed;
  }
  // Each stage lasts until the next one starts.
  std::printf("stage,seconds\n");
  const auto& st = clock.stages();
  double eigen = 0, sweep = 0, rail = 0, chain = 0;
  bool in_chain = false;
  for (size_t i = 0; i < st.size(); ++i) {
    const Clock::time_point end = i + 1 < st.size() ? st[i + 1].at : t1;
    const double s = std::chrono::duration<double>(end - st[i].at).count();
    std::printf("\"%s\",%.3f\n", st[i].name.c_str(), s);
    const std::string& n = st[i].name;
    if (StartsWith(n, "analysis structure_borne_noise"))
      in_chain = true;
    else if (StartsWith(n, "analysis ") || StartsWith(n, "rendering") || StartsWith(n, "writing"))
      in_chain = false;
    if (StartsWith(n, "structure_borne_noise")) {
      if (n.find("rail receptance") != std::string::npos)
        rail += s;
      else if (n.find(": modes to") != std::string::npos)
        eigen += s;
      else if (n.find("frequencies x 2 variants") != std::string::npos)
        sweep += s;
    }
    if (in_chain) chain += s;
  }
  std::printf(
      "chain_total_s,%.3f\nrail_receptance_s,%.3f\neigen_and_reduction_s,%.3f\n"
      "sweep_all_wheels_both_variants_s,%.3f\nsweep_over_eigen,%.3f\nwhole_scenario_s,%.3f\npeak_"
      "rss_mb,%.0f\n",
      chain, rail, eigen, sweep, eigen > 0 ? sweep / eigen : 0.0,
      std::chrono::duration<double>(t1 - t0).count(), PeakRssMb());
  return kExitOk;
}

}  // namespace nvh::bench
