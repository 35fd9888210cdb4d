#!/usr/bin/env bash
# Builds replan and runs every test: the layout check, the warnings-as-errors build and
# its tests, then the same tests under AddressSanitizer and UndefinedBehaviorSanitizer
# (but for the `integration` ones, which check scripts around the program: the install
# package and the Slurm recipe, run once, on the release build), then a short run of
# every fuzz target (scripts/fuzz.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
"$root/scripts/install-deps.sh"

echo "== layout (clang-format)"
git ls-files -- '*.h' '*.cpp' | xargs clang-format --dry-run --Werror

echo "== build with -Werror, then the tests"
"$root/scripts/build.sh" "$root/build/test-release" -DREPLAN_WERROR=ON
ctest --test-dir "$root/build/test-release" --output-on-failure -j"$(nproc)"

echo "== the tests under ASan and UBSan (clang), in the build the fuzz targets share"
"$root/scripts/sanitize-build.sh"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir "$root/build/sanitize" --output-on-failure -j"$(nproc)" --label-exclude integration

echo "== fuzzing"
# 8 s a target over the sanitized build above (nothing left to compile), about 90 s in all;
# long runs are scripts/fuzz.sh with more seconds.
"$root/scripts/fuzz.sh" 8
