#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The built-in scenarios end to end on both back ends in lockstep, from RGB565 and from raw sensor
# data: every frame bit-exact.
set -u
helios=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

for scenario in hover track; do
  "$helios" run --scenario "$scenario" --backend both --frames 12 --out "$tmp/$scenario" \
    >"$tmp/$scenario.log" 2>&1 || { cat "$tmp/$scenario.log"; fail "$scenario: exit code $?"; }
  grep -q '"bit_exact": true' "$tmp/$scenario/summary.json" || fail "$scenario: not bit-exact"
  grep -q '"frames": 12' "$tmp/$scenario/summary.json" || fail "$scenario: not 12 frames"
  grep -q '"backend": "both"' "$tmp/$scenario/summary.json" || fail "$scenario: backend"
  echo "$scenario: 12 frames bit-exact"
done

# Raw sensor data: the frames mosaiced and sent over the sensor bus through the camera front end.
"$helios" run --scenario hover --raw --backend both --frames 4 --out "$tmp/raw" \
  >"$tmp/raw.log" 2>&1 || { cat "$tmp/raw.log"; fail "raw: exit code $?"; }
grep -q '"bit_exact": true' "$tmp/raw/summary.json" || fail "raw: not bit-exact"
grep -q '"raw": true' "$tmp/raw/summary.json" || fail "raw: not raw"
echo "raw: 4 frames bit-exact"
