// The app's progress sink: one line per stage on stderr with the elapsed time since the run
// started, prefixed by the scenario; thread-safe for --jobs; silent under --quiet.
#pragma once

#include <chrono>
#include <mutex>
#include <string>

#include "core/progress.h"

namespace nvh {

// `text` with every ASCII control byte (below 0x20, and 0x7f) written as \xNN, so that scenario
// text (titles, names, file names) cannot move the cursor or recolour the terminal. UTF-8
// sequences (bytes from 0x80) pass unchanged.
std::string TerminalSafe(std::string_view text);

class StderrProgress {
 public:
  explicit StderrProgress(bool quiet) : quiet_(quiet), start_(std::chrono::steady_clock::now()) {}
  void Line(const std::string& scope, std::string_view text);
  double ElapsedSeconds() const;

 private:
  bool quiet_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

// A ProgressSink for one scenario, forwarding to the shared stderr printer.
class ScenarioProgress final : public ProgressSink {
 public:
  ScenarioProgress(StderrProgress& out, std::string scope) : out_(out), scope_(std::move(scope)) {}
  void Stage(std::string_view name) override { out_.Line(scope_, name); }
  void Warning(std::string_view text) override {
    out_.Line(scope_, std::string("warning: ") + std::string(text));
  }

 private:
  StderrProgress& out_;
  std::string scope_;
};

}  // namespace nvh
