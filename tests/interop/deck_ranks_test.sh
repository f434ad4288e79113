#!/usr/bin/env bash
# An exported deck runs in LAMMPS with its run.sh on 1 and 2 MPI ranks, and both give the same number of
# atoms and a finite kinetic energy at the end (issue 6, "Done when").
set -euo pipefail
CLI=$1
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
"$CLI" --preset demo --export-lammps "$W/deck" --steps 400 --energy-interval 0.005 -q
FLAGS="--oversubscribe"; [ "$(id -u)" -eq 0 ] && FLAGS="$FLAGS --allow-run-as-root"
for p in 1 2; do
  MPIRUN_FLAGS="$FLAGS" "$W/deck/run.sh" "$p" > "$W/out$p.txt" 2>&1 || { cat "$W/out$p.txt"; exit 1; }
  grep -q "Loop time of .* on $p procs for 400 steps with 430 atoms" "$W/out$p.txt" || { cat "$W/out$p.txt"; exit 1; }
  last=$(awk '/^ *Step/ {t=1; next} /^Loop time/ {t=0} t && NF == 4 {e=$3} END {print e}' "$W/out$p.txt")
  awk -v e="$last" 'BEGIN { exit !(e == e + 0 && e >= 0) }' || { echo "bad final E_tr '$last' on $p ranks"; exit 1; }
  echo "ranks $p: final E_tr = $last J"
done
