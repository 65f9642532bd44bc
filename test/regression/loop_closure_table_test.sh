#!/usr/bin/env bash
# scripts/loop-closure-table (ctest loop_closure_table, label "regression") on a folder laid out
# as the datasets are, with one real CARMEN log (freiburg-101) and one plan (Freiburg52_scan)
# from ../shared/datasets: every job runs, the rows carry the figures docs/results.md "Loop closing
# on the real logs and plans" gives for them, and bad arguments get one clear error. Exit 77 (skipped)
# without the shared datasets. Usage: loop_closure_table_test.sh BUILD_DIR SHARED_DATASETS
set -uo pipefail
build="$1"
shared="$2"
log="$shared/carmen/freiburg-101-corrected.log.gz"
plan="$shared/floorplans/Freiburg52_scan"
if [ ! -f "$log" ] || [ ! -f "$plan.png" ] || [ ! -f "${plan}_gt_segmentation.png" ]; then
  echo "skipped: $log or $plan.png and its _gt_segmentation.png not there"
  exit 77
fi
here="$(cd "$(dirname "$0")/../.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$work/datasets/carmen" "$work/datasets/floorplans"
ln -s "$log" "$work/datasets/carmen/"
ln -s "$plan.png" "${plan}_gt_segmentation.png" "$work/datasets/floorplans/"
FP_BUILD_DIR="$build" FP_JOBS=2 bash "$here/scripts/loop-closure-table" "$work/datasets" \
  "$work/out" 1 > "$work/table.txt" 2>&1
status=$?
cat "$work/table.txt"
[ "$status" -eq 0 ] || fail "exit status $status"
for job in freiburg-101_s1 freiburg-101_s1_h1 Freiburg52_scan_s1 Freiburg52_scan_s1_lasers \
           freiburg-101_s1_h2; do
  grep -q "^$job .* ok$" "$work/table.txt" || fail "no ok row for $job"
done
# Recognised revisits as docs/results.md's table has them (seed 1): 31 of 31, 9 of 10 with both sensor
# sets, no false merge.
grep -Eq '^freiburg-101_s1 .* 31 +31 \(100\.0 %\) +0 of ' "$work/table.txt" ||
  fail "freiburg-101: not 31 of 31 revisits without a false merge"
grep -Eq '^Freiburg52_scan_s1 .* 10 +9 \(90\.0 %\) +0 of ' "$work/table.txt" ||
  fail "Freiburg52_scan: not 9 of 10 revisits"
grep -Eq '^freiburg-101_s1_h2 .* [0-9]+ on mapped ground: ' "$work/table.txt" ||
  fail "no global-localization figure for the second half"
# The halves: every non-header line in exactly one of them, the header in both.
body() { gzip -dcf "$1" | grep -v -e '^#' -e '^PARAM'; }
[ "$( (body "$work/out/data/freiburg-101_s1_h1.log"; body "$work/out/data/freiburg-101_s1_h2.log") |
  md5sum)" = "$(body "$log" | md5sum)" ] || fail "the halves do not add up to the log"
# Bad arguments: one clear error, exit 2.
bash "$here/scripts/loop-closure-table" "$work/nowhere" "$work/out2" > "$work/err.txt" 2>&1
[ $? -eq 2 ] && grep -q "nowhere: no such folder" "$work/err.txt" || fail "missing DATASETS: $(cat "$work/err.txt")"
bash "$here/scripts/loop-closure-table" "$work/datasets" "$work/out3" one > "$work/err.txt" 2>&1
[ $? -eq 2 ] && grep -q "seed 'one' is not a whole number" "$work/err.txt" || fail "bad seed: $(cat "$work/err.txt")"
echo "loop-closure table: ok"
