#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (clang, ASan and UBSan) in build/sanitize and runs
# each for SECONDS_PER_TARGET (default 30) over a copy of its seeds, tests/fuzz/corpus/TARGET.
# Prints the executions and crashes of each; exits non-zero on any crash, sanitizer report,
# leak or hang, whose input is kept in build/sanitize/findings/TARGET/.
# Usage: scripts/fuzz.sh [--keep] [SECONDS_PER_TARGET] [TARGET...]
#   --keep  merges the inputs that reached new code into tests/fuzz/corpus/TARGET (-merge=1).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
keep=false
if [ "${1:-}" = --keep ]; then
  keep=true
  shift
fi
seconds=${1:-30}
[ $# -gt 0 ] && shift
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for corpus in "$root"/tests/fuzz/corpus/*/; do targets+=("$(basename "$corpus")"); done
fi
build_dir=$root/build/sanitize
"$root/scripts/sanitize-build.sh" --target replan_fuzzers

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
for target in "${targets[@]}"; do
  program=$build_dir/tests/fuzz/${target}_fuzz
  seeds=$root/tests/fuzz/corpus/$target
  [ -x "$program" ] && [ -d "$seeds" ] || { echo "fuzz: no target '$target'" >&2; exit 2; }
  corpus=$work/$target/corpus
  artifacts=$work/$target/artifacts
  mkdir -p "$corpus" "$artifacts"
  cp -R "$seeds/." "$corpus"
  dictionary=()
  [ -f "$root/tests/fuzz/$target.dict" ] && dictionary=(-dict="$root/tests/fuzz/$target.dict")
  log=$work/$target/log
  status=0
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$program" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" "${dictionary[@]}" "$corpus" >"$log" 2>&1 || status=$?
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  crashes=$(find "$artifacts" -type f | wc -l)
  printf '%-18s executions %10s   crashes %s\n' "$target" "${executions:-?}" "$crashes"
  if [ "$status" -ne 0 ] || [ "$crashes" -ne 0 ]; then
    failed=1
    findings=$build_dir/findings/$target
    mkdir -p "$findings"
    cp -R "$artifacts/." "$findings"
    cp "$log" "$findings/log"
    grep -m1 -A20 -E '^==[0-9]+==|runtime error|deadly signal|timeout' "$log" >&2 || tail -20 "$log" >&2
    echo "fuzz: $target failed (exit $status); its inputs and log are in $findings" >&2
  fi
  if $keep; then
    "$program" -merge=1 "$seeds" "$corpus" >"$work/$target/merge.log" 2>&1
  fi
done
exit "$failed"
