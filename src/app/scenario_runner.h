// Runs one scenario end to end: load meshes and points, run the analyses, render the
// figures, and write the report into a staging folder that replaces out/<stem>/ on success.
#pragma once

#include <filesystem>
#include <mutex>
#include <string>

#include "core/progress.h"
#include "report/report.h"

namespace nvh {

class ContentStore;
class FigureMaker;

struct ScenarioOutcome {
  IndexEntry entry;
};

struct RunContext {
  std::filesystem::path out_root;
  std::filesystem::path template_dir;
  FigureMaker* figures = nullptr;  // shared; its methods serialise GL work internally
  ContentStore* cache = nullptr;   // eigen solves kept between runs; null under --no-cache
};

// Never throws for bad input: failures are returned in the outcome with their message.
ScenarioOutcome RunScenarioFile(const std::filesystem::path& file, const RunContext& ctx,
                                ProgressSink& progress);

}  // namespace nvh
