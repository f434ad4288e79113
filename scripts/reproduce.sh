#!/usr/bin/env bash
# Regenerates the reproduction of Poeschel 1992 (docs/REPRODUCTION.md):
#   1. the baseline figures 3-17 into docs/reproduction/ (CSV with provenance, SVG, PNG, criteria.json),
#   2. the sensitivity study (dt, R, inertia, M_eff of bed contacts; the paper's literal dt = 1 ms) into
#      out/reproduction-sensitivity/, keeping each variant's criteria.json in docs/reproduction/sensitivity/,
#   3. docs/REPRODUCTION.md from those results and docs/reproduction/discussion.md.
# Usage: scripts/reproduce.sh [--figures-only]     (env: BUILD=build dir, SKIP_BUILD=1, SKIP_DEPS=1)
# Runs one simulation at a time under nice -n 10 (about 3 min for the figures, ~25 min in all on 2 cores).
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

# label | options. A variant that blows up still writes its criteria.json (exit code 3 is expected there).
VARIANTS=(
  "dt-1e-3-paper|--dt 1e-3 --allow-unstable-dt"
  "R-5|--radius 5"
  "R-10|--radius 10"
  "dt-2.5e-5|--dt 2.5e-5"
  "inertia-sphere|--inertia sphere"
  "bed-mass-physical|--bed-mass physical"
  "dt-3.5e-5|--dt 3.5e-5"
)
if [ "${1:-}" != "--figures-only" ]; then
  # The literal 1 ms is refused without the override; keep the message.
  "$CLI" reproduce --figure 3 --dt 1e-3 --out "$SENS/refused" -q 2>"$OUT/sensitivity/dt-1e-3-refused.txt" || true
  for v in "${VARIANTS[@]}"; do
    label=${v%%|*}
    read -r -a opts <<<"${v#*|}"
    rc=0
    nice -n 10 "$CLI" reproduce --all --no-images --label "$label" --out "$SENS/$label" "${opts[@]}" || rc=$?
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
