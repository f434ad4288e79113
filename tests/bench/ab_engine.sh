#!/usr/bin/env bash
# A/B speed of two chute-cli builds (e.g. a git tag and HEAD) on the same dense flowing state, interleaved
# (A B A B ...) so that a change in the machine's load hits both alike. Prints every run (wall seconds from
# the CLI's own "ran ... in" line, and user CPU seconds of the process) and the medians per build, N and
# scheme, with B/A ratios of atom-steps per second.
#
# Usage: tests/bench/ab_engine.sh CLI_A CLI_B [options]
#   --ns "N1 N2 ..."   particle counts, multiples of 400 (default "400 4000 40000")
#   --schemes "..."    schemes (default "gear6 verlet")
#   --repeats R        runs of each build per case (default 5)
#   --atom-steps W     work per run in atom-steps (default 2e7): steps = max(50, W / N)
#   --threads T        threads of both builds (default 1); --threads-a / --threads-b set one side's only, so
#                      CLI_A = CLI_B with --threads-b 2 measures two threads against one, interleaved
# The state: the paper's 400 disks (rough bed, 20 degrees, dt = 5e-5 s) flowing for 4 s with velocity
# Verlet (built by CLI_A), tiled N/400 times along the chute (as tests/bench/lammps_side_by_side.sh).
set -euo pipefail
[ $# -ge 2 ] || { sed -n '2,15p' "$0"; exit 2; }
A=$1; B=$2; shift 2
NS="400 4000 40000"; SCHEMES="gear6 verlet"; REPEATS=5; WORK=2e7; TA=1; TB=1
while [ $# -gt 0 ]; do
  case "$1" in
    --ns) NS=$2; shift 2 ;;
    --schemes) SCHEMES=$2; shift 2 ;;
    --repeats) REPEATS=$2; shift 2 ;;
    --atom-steps) WORK=$2; shift 2 ;;
    --threads) TA=$2; TB=$2; shift 2 ;;
    --threads-a) TA=$2; shift 2 ;;
    --threads-b) TB=$2; shift 2 ;;
    *) echo "error: unknown option $1" >&2; exit 2 ;;
  esac
done
for c in "$A" "$B"; do [ -x "$c" ] || { echo "error: $c is not an executable" >&2; exit 2; }; done
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
"$A" --preset paper-rough-20 --scheme verlet --time 4 --window 0 --energy-interval 1 -q --out "$W/base"

median() { sort -g | awk '{a[NR]=$1} END {if (NR == 0) print "nan"; else if (NR % 2) print a[(NR+1)/2]; else print (a[NR/2]+a[NR/2+1])/2}'; }

one() {  # CLI N scheme steps threads -> "wall user"
  local cli=$1 n=$2 scheme=$3 steps=$4 threads=$5
  /usr/bin/time -f "user %U" -o "$W/time" "$cli" --resume "$W/base/checkpoint.chk" --tile $(( n / 400 )) \
    --scheme "$scheme" --threads "$threads" --steps "$steps" --window 0 --energy-interval 1e9 --no-checkpoint \
    --out "$W/run" > "$W/out" 2>&1
  local wall user
  wall=$(sed -n 's/^ran [0-9]* steps in \([0-9.e+-]*\) s.*/\1/p' "$W/out")
  user=$(sed -n 's/^user \([0-9.]*\)/\1/p' "$W/time")
  echo "$wall $user"
}

echo "# A = $A"
echo "# B = $B"
echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); start $(date -u +%Y-%m-%dT%H:%M:%SZ); load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "# repeats $REPEATS, atom-steps per run $WORK, threads A $TA, B $TB"
echo "case build run wall_s user_s"
SUMMARY=""
for n in $NS; do
  steps=$(awk -v w="$WORK" -v n="$n" 'BEGIN { s = int(w / n); if (s < 50) s = 50; print s }')
  for scheme in $SCHEMES; do
    : > "$W/a"; : > "$W/b"
    for r in $(seq "$REPEATS"); do
      ra=$(one "$A" "$n" "$scheme" "$steps" "$TA"); echo "$n/$scheme A $r $ra"; echo "$ra" >> "$W/a"
      rb=$(one "$B" "$n" "$scheme" "$steps" "$TB"); echo "$n/$scheme B $r $rb"; echo "$rb" >> "$W/b"
    done
    wa=$(cut -d' ' -f1 "$W/a" | median); wb=$(cut -d' ' -f1 "$W/b" | median)
    ua=$(cut -d' ' -f2 "$W/a" | median); ub=$(cut -d' ' -f2 "$W/b" | median)
    SUMMARY+=$(awk -v n="$n" -v s="$scheme" -v st="$steps" -v wa="$wa" -v wb="$wb" -v ua="$ua" -v ub="$ub" 'BEGIN {
      printf "%6d %-7s %6d  %10.4g %10.4g  %6.3f   %7.3f %7.3f  %6.3f\n", n, s, st, n*st/wa, n*st/wb, wa/wb, ua, ub, ua/ub }')$'\n'
  done
done
echo "# end $(date -u +%Y-%m-%dT%H:%M:%SZ); load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "# medians: atom-steps/s from wall time (A, B), B/A speed from wall time; user CPU s (A, B), B/A speed from CPU time"
echo "#     N scheme  steps    A_wall_as  B_wall_as  B/A_wall  A_user  B_user  B/A_user"
printf "%s" "$SUMMARY"
