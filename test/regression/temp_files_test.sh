#!/usr/bin/env bash
# The tests leave nothing in the temporary folder (test/support temp_paths.h): a unit-test
# binary that writes rawlogs, image lists and tool outputs, run with TMPDIR set to an empty
# folder, leaves it empty; with FP_KEEP_TEST_FILES it keeps its files and says where.
# Usage: temp_files_test.sh BUILD_DIR
set -euo pipefail
build="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
for binary in fp_sensors_tests fp_tools_tests; do
  rm -rf "$work/tmp" && mkdir "$work/tmp"
  TMPDIR="$work/tmp" "$build/test/unit/$binary" > "$work/log" 2>&1 ||
    { tail -20 "$work/log"; fail "$binary failed"; }
  left="$(ls -A "$work/tmp")"
  [ -z "$left" ] || fail "$binary left in TMPDIR: $left"
done
rm -rf "$work/tmp" && mkdir "$work/tmp"
TMPDIR="$work/tmp" FP_KEEP_TEST_FILES=1 "$build/test/unit/fp_sensors_tests" \
  --gtest_filter='RawlogReader.*' > "$work/log" 2>&1 || { tail -20 "$work/log"; fail "kept run failed"; }
kept="$(sed -n 's/^test files kept in //p' "$work/log")"
[ -n "$kept" ] && [ -d "$kept" ] || fail "FP_KEEP_TEST_FILES: no folder kept and named"
case "$kept" in "$work/tmp/fp_tests_"*) ;; *) fail "kept folder $kept is not under TMPDIR" ;; esac
[ -n "$(ls -A "$kept")" ] || fail "the kept folder $kept is empty"
echo "nothing left behind; kept on request in $kept"
