#!/usr/bin/env bash
# scripts/batch on two jobs (ctest batch_runs, label "regression"): MRPT's simulated one-laser
# log with its ground truth, and a rawlog that does not exist. The batch must run the first,
# report the second as failed (exit 1) and print both in its summary. Exit 77 (skipped) without
# the MRPT dataset. Usage: batch_test.sh BUILD_DIR
set -uo pipefail
build="$1"
sim=/usr/share/mrpt/datasets/graphslam-engine-demos/action_observations_map
if [ ! -f "$sim/simul.rawlog" ]; then
  echo "skipped: $sim/simul.rawlog not installed (Debian package mrpt-common)"
  exit 77
fi
here="$(cd "$(dirname "$0")/../.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cat > "$work/jobs.txt" <<JOBS
# two jobs
simul  $sim/simul.rawlog  $sim/simul.rawlog.GT.txt
broken $work/missing.rawlog -
JOBS
FP_TOPO_SLAM="$build/apps/topo-slam/topo-slam" bash "$here/scripts/batch" "$work/jobs.txt" \
  "$work/out" 2 > "$work/summary.txt" 2>&1
status=$?
cat "$work/summary.txt"
fail() { echo "FAIL: $*"; exit 1; }
[ "$status" -eq 1 ] || fail "exit status $status, expected 1 (one job failed)"
[ -s "$work/out/simul/report.json" ] || fail "no report for the simul job"
[ -s "$work/out/simul/map.png" ] || fail "no map.png for the simul job"
grep -q '^simul .* ok$' "$work/summary.txt" || fail "simul not reported ok"
grep -q '^broken .*failed: .*missing.rawlog: rawlog file not found' "$work/summary.txt" ||
  fail "broken not reported failed with topo-slam's message"
grep -q '^2 jobs, 1 failed' "$work/summary.txt" || fail "no count line"
[ "$(wc -l < "$work/out/joblog.tsv")" -eq 3 ] || fail "parallel's joblog lacks the two jobs"
echo "batch runs: ok"
