#!/usr/bin/env bash
# Installs what is missing, then configures and builds replan.
# Usage: scripts/build.sh [--target TARGET] BUILD_DIR [extra CMake arguments...]
# Without --target it builds everything (the program, the tests, the benchmarks);
# ./replan builds the program alone.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
target=()
if [ "${1:-}" = "--target" ]; then
  target=(--target "${2:?usage: scripts/build.sh [--target TARGET] BUILD_DIR [cmake arguments...]}")
  shift 2
fi
build_dir=${1:?usage: scripts/build.sh [--target TARGET] BUILD_DIR [cmake arguments...]}
shift
"$root/scripts/install-deps.sh"
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build_dir" -j"$(nproc)" "${target[@]}"
