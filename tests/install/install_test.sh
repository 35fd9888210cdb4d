#!/usr/bin/env bash
# replan as an outside user meets it: install into a fresh prefix, build the example
# planner plugin with find_package(replan) alone, move the prefix, and use the plugin
# there beside a built-in planner: describe, conform, experiment, report, figures; a
# plugin built for another interface version and a changed plugin on resume are refused.
#
#   tests/install/install_test.sh [BUILD]   # BUILD: a configured, built tree to install
#                                           # (default: configure and build one afresh)
set -euo pipefail

source_tree=$(cd "$(dirname "$0")/../.." && pwd)
scratch=$(mktemp -d "${TMPDIR:-/tmp}/replan-install.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
step() { echo "install_test: $*"; }
fail() { echo "install_test: FAILED: $*" >&2; exit 1; }
# Runs a command with the source tree hidden behind an empty folder (a private mount
# namespace), where the system allows it.
without_source_tree() {
  if [[ $scratch != "$source_tree"/* ]] && unshare -rm true 2>/dev/null; then
    mkdir -p "$scratch/empty"
    unshare -rm sh -c 'mount --bind "$1" "$2" && shift 2 && exec "$@"' sh "$scratch/empty" "$source_tree" "$@"
  else
    echo "install_test: (the source tree stays visible: no private mount namespace here)"
    "$@"
  fi
}

if [[ $# -ge 1 ]]; then
  build=$1
  cmake --build "$build" --target replan >/dev/null
else
  build=$scratch/build
  step "configuring and building replan in $build"
  cmake -S "$source_tree" -B "$build" -DREPLAN_BENCHMARKS=OFF >/dev/null
  cmake --build "$build" --target replan -j "$(nproc)" >/dev/null
fi
step "installing into a fresh prefix"
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null

step "building the example plugin against the prefix alone"
cmake -S "$source_tree/planners/examples/straight-line" -B "$scratch/example" \
  -DCMAKE_PREFIX_PATH="$scratch/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$scratch/example" >/dev/null
plugin=$scratch/example/libstraight_line.so
[[ -f $plugin ]] || fail "the example did not build $plugin"

step "building a plugin for another interface version"
# The example's project around another source: the same build, a wrong version.
mkdir -p "$scratch/broken"
cp "$source_tree/planners/examples/straight-line/CMakeLists.txt" "$scratch/broken/"
cp "$source_tree/tests/install/wrong_version_plugin.cpp" "$scratch/broken/straight_line.cpp"
cmake -S "$scratch/broken" -B "$scratch/broken/build" -DCMAKE_PREFIX_PATH="$scratch/prefix" \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$scratch/broken/build" >/dev/null
broken=$scratch/broken/build/libstraight_line.so

step "a program linking replan::experiments reads an installed experiment file"
mkdir -p "$scratch/reader"
cat >"$scratch/reader/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.22)
project(reader LANGUAGES CXX)
find_package(replan CONFIG REQUIRED)
add_executable(reader reader.cpp)
target_compile_features(reader PRIVATE cxx_std_20)
target_link_libraries(reader PRIVATE replan::experiments)
CMAKE
cat >"$scratch/reader/reader.cpp" <<'CPP'
#include <iostream>
#include "experiments/runner/experiment_file.h"
int main(int, char** argv) {
  const auto experiment = replan::experiments::read_experiment_file(argv[1]);
  std::cout << experiment.name << ": " << experiment.planners.size() << " planners\n";
}
CPP
cmake -S "$scratch/reader" -B "$scratch/reader/build" -DCMAKE_PREFIX_PATH="$scratch/prefix" \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$scratch/reader/build" >/dev/null
"$scratch/reader/build/reader" "$scratch/prefix/share/replan/data/experiments/thesis-dynamic.toml" |
  grep -q "^thesis-dynamic: [1-9][0-9]* planners$" || fail "the reader program"

# From here on only the moved copy is used: what it reads must be found beside it.
mv "$scratch/prefix" "$scratch/moved"
prefix=$scratch/moved
replan=$prefix/bin/replan
cd "$scratch"

step "the moved program finds its data beside itself"
without_source_tree "$replan" report --help | grep -q -- "--thesis-reference TEXT=$prefix/share/replan/data/reference" ||
  fail "replan report does not default to the moved prefix's data"

step "the plugin's planner is listed and described"
"$replan" --plugin "$plugin" list-planners | grep -qx straight-line || fail "list-planners lacks straight-line"
"$replan" describe straight-line --plugin "$plugin" | grep -q "^straight-line: drives straight" ||
  fail "describe straight-line"

step "conformance"
"$replan" --plugin "$plugin" conform straight-line || fail "replan conform straight-line"

step "the broken plugin is refused"
if "$replan" --plugin "$broken" list-planners 2>"$scratch/refused.txt"; then
  fail "a plugin for another interface version was loaded"
fi
grep -q "plugin $broken: built for plugin interface version 3, but this replan has version 2" \
  "$scratch/refused.txt" || fail "unclear refusal: $(cat "$scratch/refused.txt")"

step "a second plugin with a planner name replan has is refused"
cp "$plugin" "$scratch/libsame_names.so"
if "$replan" --plugin "$plugin" --plugin "$scratch/libsame_names.so" list-planners 2>"$scratch/refused.txt" >/dev/null; then
  fail "two plugins registered straight-line"
fi
grep -q "libsame_names.so: registers planner 'straight-line', a name replan already has" "$scratch/refused.txt" ||
  fail "unclear refusal: $(cat "$scratch/refused.txt")"

step "an experiment mixing the plugin with rrt-connect"
mkdir -p "$scratch/experiment"
cp "$plugin" "$scratch/experiment/libstraight_line.so"
cat >"$scratch/experiment/mixed.toml" <<TOML
name = "mixed"
scenarios = ["$prefix/share/replan/data/scenarios/static-map1.toml"]
planners = ["straight-line", "rrt-connect"]
plugins = ["libstraight_line.so"]
runs = 2
TOML
"$replan" experiment "$scratch/experiment/mixed.toml" --out "$scratch/out" --jobs 2 2>/dev/null
grep -q 'hash = "fnv1a64:' "$scratch/out/manifest.toml" || fail "the manifest lacks the plugin's hash"
without_source_tree "$replan" report "$scratch/out" >/dev/null
for planner in straight-line rrt-connect; do
  grep -q "$planner" "$scratch/out/summary.md" || fail "the report does not name $planner"
done
without_source_tree "$replan" --plugin "$plugin" figures "$scratch/out" 2>/dev/null
compgen -G "$scratch/out/figures/*.svg" >/dev/null || fail "replan figures wrote no figure"
grep -q straight-line "$scratch"/out/figures/*.svg || fail "the figures do not show straight-line"

step "a resume with a changed plugin is refused"
printf '\0' >>"$scratch/experiment/libstraight_line.so"
if "$replan" experiment "$scratch/experiment/mixed.toml" --out "$scratch/out" 2>"$scratch/resume.txt"; then
  fail "the resume accepted a changed plugin"
fi
grep -q "planner straight-line was plugin .* with hash fnv1a64:" "$scratch/resume.txt" ||
  fail "unclear refusal: $(cat "$scratch/resume.txt")"

step "passed"
