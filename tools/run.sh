#!/usr/bin/env bash
# The main job: set up, build, and run every shipped scenario into out/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/setup.sh"
"$root/tools/build.sh" --product
cd "$root"
exec "$root/build/nvhreport" run --out "$root/out" "$@"
