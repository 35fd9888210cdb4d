#!/usr/bin/env bash
# Installs the Debian packages replan needs that are not installed yet, and nothing else.
# Idempotent: a second run finds everything present and does nothing.
set -euo pipefail

packages=(
  cmake g++ make pkg-config git     # the toolchain
  libcgal-dev libgmp-dev libmpfr-dev # exact geometry (CGAL's filtered predicates, GMP rationals)
  libboost-dev                       # CGAL's dependency
  libcli11-dev                       # the command line
  libtomlplusplus-dev                # scenario files
  nlohmann-json3-dev                 # JSON output (a run's record)
  catch2                             # unit tests
  libbenchmark-dev                   # benchmarks
  libompl-dev ompl-demos             # OMPL's planners to compare with; its benchmark statistics script
  clang-format                       # the layout check
  clang-14 libfuzzer-14-dev          # the fuzz targets (scripts/fuzz.sh): libFuzzer needs clang
  gnuplot-nox                        # the figures (svg and pdfcairo terminals)
  texlive-latex-base texlive-latex-recommended lmodern # the paper: pdflatex, booktabs, caption, microtype
  poppler-utils                      # pdftotext: the paper's test reads it back
  chromium                           # headless browser: the replay page's test opens it
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "replan: installing ${missing[*]}" >&2
sudo_if_needed=()
[ "$(id -u)" -eq 0 ] || sudo_if_needed=(sudo)
"${sudo_if_needed[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_if_needed[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
