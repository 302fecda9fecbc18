#!/bin/sh
# Browser test of the ODS player. Exit 77 (CTest: skipped) when Debian's chromium is absent or
# playwright-core cannot be installed (offline machine); otherwise the test's own exit code.
# Usage: run.sh [output dir]
set -u
here=$(cd "$(dirname "$0")" && pwd)
if [ ! -x /usr/bin/chromium ]; then
  echo "skipped: /usr/bin/chromium not installed (apt-get install chromium)"
  exit 77
fi
if ! command -v node >/dev/null 2>&1; then
  echo "skipped: node not installed"
  exit 77
fi
# The five browser_player tests run side by side under ctest -j and share node_modules/: one
# installs it while the others wait on the lock (two concurrent `npm ci` runs delete each other's
# files). The marker is written only after a complete install.
exec 9>"$here/.npm-install.lock"
flock 9
if [ ! -f "$here/node_modules/.nvh-installed" ]; then
  (cd "$here" && npm ci --no-audit --no-fund) || { echo "skipped: npm ci failed"; exit 77; }
  touch "$here/node_modules/.nvh-installed"
fi
exec 9>&-
# With a report: run.sh --report REPORT_INDEX_HTML OUT_DIR tests a generated report instead.
if [ "${1:-}" = "--report" ]; then
  exec node "$here/report_test.js" "$2" "${3:-$here/out}"
fi
# run.sh --page REPORT_INDEX_HTML OUT_DIR tests a report without an ODS player.
if [ "${1:-}" = "--page" ]; then
  exec node "$here/page_test.js" "$2" "${3:-$here/out}"
fi
exec node "$here/player_test.js" "${1:-$here/out}"
