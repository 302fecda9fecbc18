// nvhreport-bench: parse flags, pick the sub-benchmark (or all, in table order), run, exit code.
// A separate executable from nvhreport: it reads meshes/ and tests/data/ from the source tree.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "bench/benchmarks.h"

namespace nvh::bench {
namespace {

struct Benchmark {
  const char* name;
  const char* help;
  int (*run)(const BenchOptions&);
};

const std::vector<Benchmark>& Benchmarks() {
  static const std::vector<Benchmark> benchmarks = {
      {"fe", "assembly, eigen solve and sweep at two mesh densities, then CalculiX", RunFeBench},
      {"render", "ODS frames per second, ms per chart type, WebP encode", RunRenderBench},
      {"compare", "ms per 1280x720 image pair against rendering the same chart", RunCompareBench},
      {"structure_borne_noise", "the structure-borne noise chain of --scenario, per stage",
       RunStructureBorneNoiseBench},
      {"nightly", "cold and warm runs of scenarios/*.toml (both cores), stages, warm/cold",
       RunNightlyBench},
  };
  return benchmarks;
}

int RunChosen(const std::string& what, const BenchOptions& options) {
  int rc = kExitOk;
  for (const Benchmark& b : Benchmarks()) {
    if (what != "all" && what != b.name) continue;
    try {
      if (b.run(options) != kExitOk) rc = kExitFailed;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "nvhreport-bench %s: %s\n", b.name, e.what());
      rc = kExitFailed;
    }
    std::fflush(stdout);
  }
  return rc;
}

int RealMain(int argc, char** argv) {
  CLI::App app{
      "nvhreport-bench: speed and memory of the FE engine, the renderer, the image "
      "comparison and the structure-borne noise chain (times, ratios, peak memory)",
      "nvhreport-bench"};
  std::vector<std::string> names;
  std::string what_help = "Sub-benchmark:";
  for (const Benchmark& b : Benchmarks()) {
    names.push_back(b.name);
    what_help += std::string("\n  ") + b.name + ": " + b.help;
  }
  names.push_back("all");
  what_help += "\n  all: each of the above in turn";
  std::string what = "all";
  BenchOptions options;
  app.add_option("what", what, what_help)->check(CLI::IsMember(names))->capture_default_str();
  app.add_option("--max-frequency", options.max_frequency_hz, "Eigen solve limit of fe (Hz)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--step", options.step_hz, "Sweep resolution of fe (Hz)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--scenario", options.scenario, "Scenario for structure_borne_noise")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitUsage;
  }
  return RunChosen(what, options);
}

}  // namespace
}  // namespace nvh::bench

int main(int argc, char** argv) {
  return nvh::bench::RealMain(argc, argv);
}
