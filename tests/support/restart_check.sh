#!/usr/bin/env bash
# restart_check.sh NP FULL OUT STEP KERF COMPARE DECK [kerf args...]
# FULL is the folder of an uninterrupted run that wrote a checkpoint at STEP and ended
# later. Copies FULL to OUT as if that run had been killed after STEP (later checkpoints
# gone, later series rows and VTK entries still there), restarts on NP ranks from the
# STEP checkpoint and requires: the final state bit-identical to FULL's, and series.csv
# (and cracks.csv) and every .pvd identical to FULL's (nothing lost, nothing written twice).
set -euo pipefail
np=$1 full=$2 out=$3 step=$4 kerf=$5 compare=$6 deck=$7
shift 7
ckpt=$(printf "ckpt_%012d.h5" "$step")
rm -rf "$out"
cp -r "$full" "$out"
for f in "$out"/checkpoint/ckpt_*.h5; do
  [ "$(basename "$f")" \> "$ckpt" ] && rm "$f"
done
mpirun --oversubscribe -np "$np" "$kerf" run "$deck" --out "$out" -q --restart "$out/checkpoint/$ckpt" "$@"
final=$(ls "$full"/checkpoint/ckpt_*.h5 | sort | tail -n 1)
"$compare" "$final" "$out/checkpoint/$(basename "$final")"
cmp "$full/series.csv" "$out/series.csv"
if [ -e "$full/cracks.csv" ]; then cmp "$full/cracks.csv" "$out/cracks.csv"; fi
for pvd in "$full"/vtk/*.pvd; do
  [ -e "$pvd" ] || continue
  cmp "$pvd" "$out/vtk/$(basename "$pvd")"
done
echo "restart from step $step on $np rank(s): state, series.csv and .pvd files identical"
