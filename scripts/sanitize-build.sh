#!/usr/bin/env bash
# Configures and builds replan with clang, AddressSanitizer and UndefinedBehaviorSanitizer in
# build/sanitize. The sanitized tests and the libFuzzer targets (which need clang) share this
# one build, so the test suite compiles the code twice, not three times.
# Usage: scripts/sanitize-build.sh [--target TARGET]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
target=()
if [ "${1:-}" = "--target" ]; then
  target=(--target "${2:?usage: scripts/sanitize-build.sh [--target TARGET]}")
fi
"$root/scripts/build.sh" "${target[@]}" "$root/build/sanitize" -DCMAKE_CXX_COMPILER=clang++-14 \
  -DREPLAN_SANITIZE=ON -DREPLAN_FUZZ=ON -DREPLAN_WERROR=ON -DREPLAN_BENCHMARKS=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo
