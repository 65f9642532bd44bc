#!/bin/bash
# Issue 3 "Done when": from every plan in ../shared/datasets/floorplans a 7x11 places rawlog and a
# path rawlog, from every CARMEN log a replayed rawlog, each checked with `rawlog-edit --info`.
# Usage: scripts/simulate_shared_datasets.sh [BUILD_DIR] [OUT_DIR]   (defaults: build, /tmp/fp-sim)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
sim=${1:-$here/build}/apps/fp-simulate/fp-simulate
out=${2:-/tmp/fp-sim}
shared=$here/../shared/datasets
mkdir -p "$out"
run() {  # name, then fp-simulate arguments
  local name=$1; shift
  local start=$SECONDS
  "$sim" "$@" --seed 1 -o "$out/$name.rawlog" --truth-out "$out/$name.truth" 2>"$out/$name.log"
  local frames
  frames=$(rawlog-edit --info -i "$out/$name.rawlog" 2>&1 | sed -n 's/^Overall number of objects *: //p')
  printf '%-28s %6s objects %9s bytes %4ss\n' "$name" "$frames" \
    "$(stat -c %s "$out/$name.rawlog")" $((SECONDS - start))
}
for plan in "$shared"/floorplans/*_gt_segmentation.png; do
  name=$(basename "$plan" _gt_segmentation.png)
  for mode in places path; do
    run "$name.$mode" -f "$shared/floorplans/$name.png" --rooms-image "$plan" -w $mode
  done
done
for log in "$shared"/carmen/*.log.gz; do
  run "$(basename "$log" .log.gz)" --carmen "$log"
done
