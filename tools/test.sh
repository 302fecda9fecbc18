#!/usr/bin/env bash
# The whole test suite: set up (including browser-test tools), build with -Werror, run ctest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/setup.sh" --tests
"$root/tools/format.sh" --check   # every C++ file as .clang-format has it, before the build
"$root/tools/build.sh" -DNVH_WERROR=ON -DNVH_BUILD_TESTS=ON
cd "$root/build"
# The `validation` studies (minutes each, on the shipped meshes) run with `ctest -L validation`.
# ctest already keeps every core busy: one OpenBLAS thread per test avoids oversubscription.
export OPENBLAS_NUM_THREADS=1
ctest --output-on-failure -j"$(nproc)" -LE validation "$@"
