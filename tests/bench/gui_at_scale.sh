#!/bin/bash
# SPDX-License-Identifier: MIT
# "The GUI at scale" (issue 5 item 4, issue 15): chute-gui at N = 100,000 or 1,000,000 under Xvfb + Mesa
# llvmpipe, repeated and interleaved with an optional second binary (e.g. an older build) so both see the
# same machine load.
#
#   tests/bench/gui_at_scale.sh [--gui build/release/app/chute-gui] [--cli build/release/app/chute-cli]
#                               [--compare OTHER_GUI] [--repeats 3] [--seconds 8] [--size 1600x1000]
#                               [--lp "default 0"] [--tile 10] [--work /tmp/chute-gui-at-scale]
#
# The state: the wide-chute preset (10,000 disks, the paper's depth) flowing for 1.5 s, tiled --tile times
# along the chute (chute-cli --tile): N = 100,000 (10) or 1,000,000 (100) in a dense flowing state. The
# 100,000-disk state is loaded as an explicit scenario (as in the 2026-12-13 figures); larger ones from the
# checkpoint (a scenario file of a million disks takes longer to parse than the measurement lasts).
# Each run is chute-gui --measure SECONDS: the same state stepped headless on one thread (the reference),
# then displayed (see docs/GUI.md, "Performance"). --lp lists the LP_NUM_THREADS settings to try
# ("default" leaves it unset: llvmpipe then uses one rasteriser thread per core).
set -euo pipefail
gui=build/release/app/chute-gui
cli=build/release/app/chute-cli
compare=""
repeats=3
seconds=8
size=1600x1000
lp="default"
work=/tmp/chute-gui-at-scale
tile=10
while [ $# -gt 0 ]; do
  case "$1" in
    --gui) gui=$2; shift 2 ;;
    --cli) cli=$2; shift 2 ;;
    --compare) compare=$2; shift 2 ;;
    --repeats) repeats=$2; shift 2 ;;
    --seconds) seconds=$2; shift 2 ;;
    --size) size=$2; shift 2 ;;
    --lp) lp=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --tile) tile=$2; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$work"
[ -f "$work/10k/checkpoint.chk" ] || "$cli" --preset wide-chute --time 1.5 --out "$work/10k" -q
if [ "$tile" = 10 ]; then
  [ -f "$work/100k/scenario.json" ] ||
    "$cli" --resume "$work/10k/checkpoint.chk" --tile 10 --steps 1 --out "$work/100k" -q --no-checkpoint
  start=(--scenario "$work/100k/scenario.json")
else
  [ -f "$work/tile$tile/checkpoint.chk" ] ||
    "$cli" --resume "$work/10k/checkpoint.chk" --tile "$tile" --steps 1 --out "$work/tile$tile" -q
  start=(--checkpoint "$work/tile$tile/checkpoint.chk")
fi
w=${size%x*}
h=${size#*x}
run() {  # label, binary, LP_NUM_THREADS or "default"
  echo "=== run $r $1 $(date -u +%H:%M:%S) load $(cut -d' ' -f1-3 /proc/loadavg)"
  if [ "$3" = default ]; then
    xvfb-run -a -s "-screen 0 ${w}x${h}x24" "$2" "${start[@]}" --size "$size" --measure "$seconds" 2>&1 | grep -v XDG_RUNTIME || true
  else
    LP_NUM_THREADS=$3 xvfb-run -a -s "-screen 0 ${w}x${h}x24" "$2" "${start[@]}" --size "$size" --measure "$seconds" 2>&1 | grep -v XDG_RUNTIME || true
  fi
}
for r in $(seq 1 "$repeats"); do
  [ -n "$compare" ] && run compare "$compare" default
  for l in $lp; do run "lp-$l" "$gui" "$l"; done
done
