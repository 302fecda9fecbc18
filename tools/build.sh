#!/usr/bin/env bash
# Configures and builds nvhreport into build/ (Release).
#   tools/build.sh [--product] [cmake configure arguments...]
# --product builds only what `nvhreport run` needs (the executable, shaders/, templates/): no
# test suite, no benchmarks. A fresh build/ uses Ninja when it is installed (objects of a library
# compile while the libraries below it still link); an existing build/ keeps its generator.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
targets=()
if [[ "${1:-}" == "--product" ]]; then
  shift
  targets=(--target nvhreport nvh_resources)
  set -- -DNVH_BUILD_TESTS=OFF "$@"
fi
generator=()
if [[ ! -f "$root/build/CMakeCache.txt" ]] && command -v ninja >/dev/null 2>&1; then
  generator=(-G Ninja)
fi
cmake -S "$root" -B "$root/build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
# One job more than cores: a compile waiting on the disk leaves a core idle otherwise.
cmake --build "$root/build" -j"$(( $(nproc) + 1 ))" "${targets[@]}"
