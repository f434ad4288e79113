#!/usr/bin/env bash
# Regenerates the reproduction of Poeschel 1992 (docs/REPRODUCTION.md):
#   1. the baseline figures 3-17 into docs/reproduction/ (CSV with provenance, SVG, PNG, criteria.json),
#   2. the sensitivity study (dt, R, inertia, M_eff of bed contacts; the paper's literal dt = 1 ms) into
#      out/reproduction-sensitivity/, keeping each variant's criteria.json in docs/reproduction/sensitivity/,
#   3. docs/REPRODUCTION.md from those results and docs/reproduction/discussion.md.
# Usage: scripts/reproduce.sh [--figures-only]     (env: BUILD=build dir, SKIP_BUILD=1, SKIP_DEPS=1)
# Runs one simulation at a time under nice -n 10 (see docs/REPRODUCTION.md for the times measured here).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build/repro}
if [ "${SKIP_BUILD:-0}" != 1 ]; then
  [ "${SKIP_DEPS:-0}" = 1 ] || scripts/install-deps.sh
  cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DGRAN_BUILD_GUI=OFF -DGRAN_BENCHMARKS=OFF >/dev/null
  cmake --build "$BUILD" --target chute_cli
fi
CLI="$BUILD/app/chute-cli"
OUT=docs/reproduction
SENS=out/reproduction-sensitivity
mkdir -p "$OUT/sensitivity"
t0=$(date +%s)
nice -n 10 "$CLI" reproduce --all --out "$OUT"

# label | figures | options. Variants run the two 20-degree scenarios (Figs. 3-16); the 10-degree run (Fig. 17,
# 4 M steps) only for the baseline, the paper's dt and R = 5, to keep the study practical on 2 shared cores.
# A variant that blows up still writes its criteria.json (exit code 3 is expected there).
SMOOTH_ROUGH=3,4,5,6,7,8,9,10,11,12,13,14,15,16
VARIANTS=(
  "dt-1e-3-paper|all|--dt 1e-3 --allow-unstable-dt"
  "dt-2.5e-5|$SMOOTH_ROUGH|--dt 2.5e-5"
  "dt-3.5e-5|$SMOOTH_ROUGH|--dt 3.5e-5"
  "R-5|all|--radius 5"
  "R-10|$SMOOTH_ROUGH|--radius 10"
  "inertia-sphere|$SMOOTH_ROUGH|--inertia sphere"
  # M_eff = M for bed contacts doubles their damping: dt_max falls to 4.1e-5 s, so this variant needs a smaller
  # dt (5e-5 is refused); compare it with the dt-3.5e-5 column.
  "bed-mass-physical|$SMOOTH_ROUGH|--bed-mass physical --dt 3.5e-5"
)
if [ "${1:-}" != "--figures-only" ]; then
  # The literal 1 ms is refused without the override; keep the message.
  "$CLI" reproduce --figure 3 --dt 1e-3 --out "$SENS/refused" -q 2>"$OUT/sensitivity/dt-1e-3-refused.txt" || true
  for v in "${VARIANTS[@]}"; do
    IFS='|' read -r label figs optstr <<<"$v"
    read -r -a opts <<<"$optstr"
    if [ "$figs" = all ]; then sel=(--all); else sel=(--figure "$figs"); fi
    rc=0
    nice -n 10 "$CLI" reproduce "${sel[@]}" --no-images --label "$label" --out "$SENS/$label" "${opts[@]}" || rc=$?
    [ $rc -eq 0 ] || [ $rc -eq 3 ] || { echo "reproduce.sh: variant $label failed (exit $rc)" >&2; exit $rc; }
    cp "$SENS/$label/criteria.json" "$OUT/sensitivity/$label.json"
  done
fi
files=()
for v in "${VARIANTS[@]}"; do
  f="$OUT/sensitivity/${v%%|*}.json"
  [ -f "$f" ] && files+=("$f")
done
list=$(IFS=,; echo "${files[*]}")
"$CLI" reproduce --report --out "$OUT" ${list:+--variants "$list"} --discussion "$OUT/discussion.md" \
  --doc docs/REPRODUCTION.md
echo "reproduce.sh: done in $(( $(date +%s) - t0 )) s" >&2
