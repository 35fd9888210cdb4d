#!/usr/bin/env bash
# The replay page of `replan run --html` in a real browser (headless Chromium): at two ticks
# the robot's pixels on the canvas sit where the run's trace puts the robot, a contact ring
# appears from the tick of the run's first contact on and not before, and no script error
# is raised. The two screenshots are left in OUT_DIR to look at.
# Usage: tests/browser/view_test.sh REPLAN SOURCE_DIR OUT_DIR   (exit 77: no Chromium, skipped)
set -euo pipefail
replan=${1:?usage: view_test.sh REPLAN SOURCE_DIR OUT_DIR}
source_dir=${2:?usage: view_test.sh REPLAN SOURCE_DIR OUT_DIR}
out_dir=${3:?usage: view_test.sh REPLAN SOURCE_DIR OUT_DIR}

browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "SKIPPED: chromium is not installed (scripts/install-deps.sh installs Debian's chromium)"
  exit 77
fi

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

mkdir -p "$out_dir"
page=$out_dir/replay.html
trace=$out_dir/replay-trace.csv
# Run 2 of dynamic-map1 with rrt-connect touches a moving obstacle early on.
record=$("$replan" run "$source_dir/data/scenarios/dynamic-map1.toml" --planner rrt-connect --run 2 \
  --html "$page" --trace "$trace")
contacts=$(sed -n 's/.*"contacts": *\([0-9]*\).*/\1/p' <<<"$record")
[ "${contacts:-0}" -gt 0 ] || fail "the run no longer has a contact; choose another: $record"
first_contact_time=$(sed -n 's/.*"first_contact_time": *\([0-9.e-]*\).*/\1/p' <<<"$record")
# A contact found during tick k (over [(k-1) dt, k dt], dt = 0.05 s by default) shows from tick k on.
contact_tick=$(awk -v t="$first_contact_time" 'BEGIN { k = t / 0.05; print (k == int(k)) ? k : int(k) + 1 }')

# Self-contained: nothing to fetch.
if grep -Eq '(src|href)=|https?://' "$page"; then fail "the page refers to something outside itself"; fi

# office.rmap is 800 x 600 map units from (0, 0); the canvas scales it to its own size.
map_width=800
map_height=600

state_at() {
  local tick=$1 profile
  profile=$(mktemp -d)
  timeout 60 "$browser" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync --user-data-dir="$profile" \
    --window-size=1200,720 --screenshot="$out_dir/replay-tick-$tick.png" --dump-dom "file://$page#tick=$tick" \
    2>"$out_dir/chromium-tick-$tick.log" | sed -n 's/.*<pre id="replay-state">\([^<]*\)<.*/\1/p'
  rm -rf "$profile"
}

# Prints "x y" of the robot's centre in canvas pixels, from the trace.
expected_robot_pixel() {
  local tick=$1 canvas_width=$2 canvas_height=$3
  awk -F, -v tick="$tick" -v w="$canvas_width" -v h="$canvas_height" \
    -v mw="$map_width" -v mh="$map_height" \
    '!/^#/ && $1 == tick { print $3 * w / mw, $4 * h / mh }' "$trace"
}

check_tick() {
  local tick=$1 state canvas_width canvas_height centroid expected contact_pixels
  state=$(state_at "$tick")
  [ -n "$state" ] || fail "tick $tick: the page wrote no state (see $out_dir/chromium-tick-$tick.log)"
  echo "tick $tick: $state"
  grep -q '"errors":\[\]' <<<"$state" || fail "tick $tick: script error: $state"
  grep -q "\"tick\":$tick," <<<"$state" || fail "tick $tick: the page shows another tick: $state"
  [ -s "$out_dir/replay-tick-$tick.png" ] || fail "tick $tick: no screenshot"
  canvas_width=$(sed -n 's/.*"canvas":\[\([0-9]*\),.*/\1/p' <<<"$state")
  canvas_height=$(sed -n 's/.*"canvas":\[[0-9]*,\([0-9]*\)\].*/\1/p' <<<"$state")
  centroid=$(sed -n 's/.*"robot_pixels":{"count":[1-9][0-9]*,"centroid":\[\([0-9.e-]*\),\([0-9.e-]*\)\]}.*/\1 \2/p' <<<"$state")
  [ -n "$centroid" ] || fail "tick $tick: no robot pixels on the canvas: $state"
  expected=$(expected_robot_pixel "$tick" "$canvas_width" "$canvas_height")
  [ -n "$expected" ] || fail "tick $tick: not in the trace"
  # Within 1.5 pixels: the square's edge pixels are blended, which shifts the centroid a little.
  awk -v c="$centroid" -v e="$expected" 'BEGIN { split(c, a, " "); split(e, b, " ");
    d = sqrt((a[1] - b[1]) ^ 2 + (a[2] - b[2]) ^ 2); exit !(d <= 1.5) }' ||
    fail "tick $tick: robot drawn at $centroid, the trace puts it at $expected"
  contact_pixels=$(sed -n 's/.*"contact_pixels":\([0-9]*\).*/\1/p' <<<"$state")
  if [ "$tick" -ge "$contact_tick" ]; then
    [ "$contact_pixels" -gt 0 ] || fail "tick $tick: no contact ring, though the run touched at tick $contact_tick"
  else
    [ "$contact_pixels" -eq 0 ] || fail "tick $tick: a contact ring before the first contact (tick $contact_tick)"
  fi
  robot_at[$tick]=$centroid
}

declare -A robot_at
early=$((contact_tick - 5))
[ "$early" -ge 0 ] || early=0
late=$((contact_tick + 80))
check_tick "$early"
check_tick "$late"
[ "${robot_at[$early]}" != "${robot_at[$late]}" ] || fail "the robot did not move between ticks $early and $late"
cmp -s "$out_dir/replay-tick-$early.png" "$out_dir/replay-tick-$late.png" && fail "the two screenshots are the same"
echo "PASS: robot moved from (${robot_at[$early]}) to (${robot_at[$late]}); contact ring from tick $contact_tick"
