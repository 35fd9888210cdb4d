#!/usr/bin/env bash
# Usage: expect_exit.sh STATUS REGEX COMMAND...: passes when COMMAND exits with STATUS and
# its standard output and error together match REGEX (extended grep syntax).
set -uo pipefail
expected_status=$1
expected=$2
shift 2
output=$("$@" 2>&1)
status=$?
if [ "$status" -ne "$expected_status" ]; then
  echo "expected exit status $expected_status, got $status:" >&2
  echo "$output" >&2
  exit 1
fi
if ! grep -Eq -- "$expected" <<<"$output"; then
  echo "output did not match '$expected':" >&2
  echo "$output" >&2
  exit 1
fi
