#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The helios command's contract: a real photograph works and is bit-exact; bad input is one line, non-zero, and harmless.
set -u
helios=$1
vectors=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# A color photograph: RGB565-to-gray core, then the Harris core, both bit-exact.
"$helios" harris "$vectors/fruits_160x120.png" --out "$tmp/ok" --nms >"$tmp/ok.log" 2>&1 || { cat "$tmp/ok.log"; fail "harris on a real photograph"; }
grep -q "bit-exact" "$tmp/ok.log" || fail "no bit-exact line"
for f in features.csv strength.png strength16.png overlay.png summary.json; do
  [ -s "$tmp/ok/$f" ] || fail "missing $f"
done
[ "$(head -n1 "$tmp/ok/features.csv")" = "strength,x,y" ] || fail "csv header"
n=$(($(wc -l <"$tmp/ok/features.csv") - 1))
grep -q "\"features\": $n," "$tmp/ok/summary.json" || fail "summary and csv disagree ($n rows)"
[ "$n" -gt 0 ] || fail "no features on a real photograph"

# A grayscale crop with a trace: the FST file is written.
"$helios" harris "$vectors/aero1_crop_61x23.png" --out "$tmp/gray" --trace "$tmp/t.fst" >"$tmp/gray.log" 2>&1 || { cat "$tmp/gray.log"; fail "harris on a grayscale crop"; }
[ -s "$tmp/t.fst" ] || fail "no trace"

# Bad input: one line on stderr, exit code 2, and the earlier results untouched.
before=$(md5sum "$tmp/ok/features.csv")
printf 'not an image' >"$tmp/bad.png"
check_bad() {
  local what=$1; shift
  "$helios" "$@" >"$tmp/bad.out" 2>"$tmp/bad.err"
  local rc=$?
  [ $rc -eq 2 ] || fail "$what: exit $rc, expected 2"
  [ "$(wc -l <"$tmp/bad.err")" -eq 1 ] || { cat "$tmp/bad.err"; fail "$what: not one line"; }
  grep -q "^helios: error: " "$tmp/bad.err" || fail "$what: message"
}
check_bad "not an image" harris "$tmp/bad.png" --out "$tmp/ok"
check_bad "missing file" harris "$tmp/none.png" --out "$tmp/ok"
"$helios" harris "$vectors/aero1_640x480.png" --out "$tmp/x" --threshold 9000 >/dev/null 2>"$tmp/bad.err"; [ $? -eq 2 ] || fail "threshold range"
# Larger than the core's 640x480 (an 868x600 photograph from Debian's opencv-doc).
big=/usr/share/doc/opencv-doc/examples/data/building.jpg
[ -f "$big" ] || fail "missing $big (scripts/install-deps installs opencv-doc)"
check_bad "too large" harris "$big" --out "$tmp/ok"
[ "$(md5sum "$tmp/ok/features.csv")" = "$before" ] || fail "a failed run changed earlier output"
echo "helios_cli: all checks passed"
