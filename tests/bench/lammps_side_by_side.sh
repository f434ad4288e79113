#!/usr/bin/env bash
# Side-by-side benchmark: chute (Gear-6 and velocity Verlet, 1 and 2 threads) against LAMMPS (pair granular,
# velocity Verlet, 1 and 2 MPI ranks) on the same dense flowing state, same N, same dt, same number of steps.
# Prints atom-steps per second (median of repeats) and the ratios, and writes a CSV into tests/bench/results/.
#
# Usage: tests/bench/lammps_side_by_side.sh [options]
#   --cli PATH         chute-cli (default build/release/app/chute-cli, else build/headless/...)
#   --ns "N1 N2 ..."   particle counts, multiples of 400 (default "400 4000 40000 160000 1000000")
#   --lammps-max N     largest N run with LAMMPS (default 160000; 1,000,000 takes minutes per repeat)
#   --repeats R        repeats per measurement, the median is reported (default 3)
#   --atom-steps A     work per run in atom-steps (default 2e7): steps = max(50, A / N)
#   --out FILE         CSV output (default tests/bench/results/side_by_side_<date>.csv)
# The state: the paper's 400 disks (R = 20 m, rough bed, 20 degrees, dt = 5e-5 s) settled and flowing for 4 s
# with velocity Verlet, then tiled N/400 times along the chute (same depth), exported to LAMMPS with
# `chute-cli --export-lammps` (hertz with k_N/sqrt(R_eff), damping velocity eta = gamma_N M/2, linear_nohistory
# x_gammat = 0.3, mu = 0.5, frozen bed, nve/sphere disc) and run by both codes from the same positions and
# velocities.
set -euo pipefail
cd "$(dirname "$0")/../.."
CLI=""
NS="400 4000 40000 160000 1000000"
LMAX=160000
REPEATS=3
WORK=2e7
OUT="tests/bench/results/side_by_side_$(date +%Y-%m-%d).csv"
while [ $# -gt 0 ]; do
  case "$1" in
    --cli) CLI=$2; shift 2 ;;
    --ns) NS=$2; shift 2 ;;
    --lammps-max) LMAX=$2; shift 2 ;;
    --repeats) REPEATS=$2; shift 2 ;;
    --atom-steps) WORK=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    *) echo "error: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
if [ -z "$CLI" ]; then
  for c in build/release/app/chute-cli build/ci/app/chute-cli build/headless/app/chute-cli; do
    [ -x "$c" ] && CLI=$c && break
  done
fi
[ -x "$CLI" ] || { echo "error: chute-cli not found; build first (cmake --preset release && cmake --build --preset release)" >&2; exit 2; }
if ! command -v lmp > /dev/null; then
  echo "LAMMPS not found: installing Debian's lammps package" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -q && $SUDO apt-get install -y -q lammps openmpi-bin
fi
MPIFLAGS="--oversubscribe"; [ "$(id -u)" -eq 0 ] && MPIFLAGS="$MPIFLAGS --allow-run-as-root"
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT

echo "# building the flowing state (400 disks, 4 s of velocity Verlet at dt = 5e-5 s)" >&2
"$CLI" --preset paper-rough-20 --scheme verlet --time 4 --window 0 --energy-interval 1 -q --out "$W/base"

median() { sort -g | awk '{a[NR]=$1} END {if (NR == 0) print "nan"; else if (NR % 2) print a[(NR+1)/2]; else print (a[NR/2]+a[NR/2+1])/2}'; }

ours() {  # N scheme threads steps -> atom-steps/s
  local n=$1 scheme=$2 threads=$3 steps=$4 k=$(( $1 / 400 ))
  for r in $(seq "$REPEATS"); do
    "$CLI" --resume "$W/base/checkpoint.chk" --tile "$k" --scheme "$scheme" --threads "$threads" --steps "$steps" \
      --window 0 --energy-interval 1e9 --no-checkpoint --out "$W/ours" 2>&1 |
      sed -n 's/^ran \([0-9]*\) steps in \([0-9.e+-]*\) s.*/\1 \2/p' | awk -v n="$n" '{ printf "%.6g\n", n * $1 / $2 }'
  done | median
}

lammps() {  # N ranks steps -> atom-steps/s
  local n=$1 ranks=$2 steps=$3 k=$(( $1 / 400 ))
  rm -rf "$W/deck"
  "$CLI" --resume "$W/base/checkpoint.chk" --tile "$k" --scheme verlet --steps "$steps" --energy-interval 1e9 -q \
    --export-lammps "$W/deck"
  sed -i 's/^fix prof .*//; s/^compute bins .*//' "$W/deck/in.chute"   # time the dynamics, not the profile output
  for r in $(seq "$REPEATS"); do
    MPIRUN_FLAGS="$MPIFLAGS" "$W/deck/run.sh" "$ranks" > "$W/lmp.out" 2>&1 || { echo nan; continue; }
    sed -n 's/^Loop time of \([0-9.e+-]*\) on [0-9]* procs for \([0-9]*\) steps with \([0-9]*\) atoms.*/\1 \2 \3/p' "$W/lmp.out" |
      awk -v n="$n" '{ printf "%.6g\n", n * $2 / $1 }'
  done | median
}

mkdir -p "$(dirname "$OUT")"
{
  echo "# chute vs LAMMPS side by side; machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); date: $(date -u +%Y-%m-%dT%H:%MZ)"
  echo "# LAMMPS: $(lmp -h | grep -m1 -i 'Large-scale' | sed 's/^ *//'); repeats: $REPEATS (medians); atom-steps per run: $WORK"
  echo "N,steps,gear6_1t,verlet_1t,gear6_2t,verlet_2t,lammps_1r,lammps_2r,verlet_1t_over_lammps_1r,gear6_1t_over_lammps_1r,verlet_2t_over_1t"
} > "$OUT"
printf "%9s %7s %12s %12s %12s %12s %12s %12s %8s %8s %8s\n" N steps gear6-1t verlet-1t gear6-2t verlet-2t lammps-1r lammps-2r VV/LMP G6/LMP VV2/VV1
for n in $NS; do
  steps=$(awk -v w="$WORK" -v n="$n" 'BEGIN { s = int(w / n); if (s < 50) s = 50; print s }')
  g1=$(ours "$n" gear6 1 "$steps"); v1=$(ours "$n" verlet 1 "$steps")
  g2=$(ours "$n" gear6 2 "$steps"); v2=$(ours "$n" verlet 2 "$steps")
  if [ "$n" -le "$LMAX" ]; then l1=$(lammps "$n" 1 "$steps"); l2=$(lammps "$n" 2 "$steps"); else l1=nan; l2=nan; fi
  rv=$(awk -v a="$v1" -v b="$l1" 'BEGIN { print (b == "nan" || b == 0) ? "nan" : sprintf("%.2f", a / b) }')
  rg=$(awk -v a="$g1" -v b="$l1" 'BEGIN { print (b == "nan" || b == 0) ? "nan" : sprintf("%.2f", a / b) }')
  rt=$(awk -v a="$v2" -v b="$v1" 'BEGIN { print (b == 0) ? "nan" : sprintf("%.2f", a / b) }')
  echo "$n,$steps,$g1,$v1,$g2,$v2,$l1,$l2,$rv,$rg,$rt" >> "$OUT"
  printf "%9s %7s %12.4g %12.4g %12.4g %12.4g %12s %12s %8s %8s %8s\n" "$n" "$steps" "$g1" "$v1" "$g2" "$v2" "$l1" "$l2" "$rv" "$rg" "$rt"
done
echo "wrote $OUT" >&2
