#include "app/console_progress.h"

#include <cstdio>

namespace nvh {

double StderrProgress::ElapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string TerminalSafe(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out;
}

void StderrProgress::Line(const std::string& scope, std::string_view text) {
  if (quiet_) return;
  const std::string safe_scope = TerminalSafe(scope), safe_text = TerminalSafe(text);
  std::lock_guard<std::mutex> lock(mutex_);
  std::fprintf(stderr, "[%7.2f s] %s: %s\n", ElapsedSeconds(), safe_scope.c_str(),
               safe_text.c_str());
}

}  // namespace nvh
