#!/usr/bin/env bash
# run_compare.sh NP OUT REFERENCE KERF COMPARE DECK [kerf args...]
# Runs DECK on NP ranks into OUT and requires its final checkpoint to be bit-identical
# to REFERENCE (a checkpoint file). With REFERENCE "-" only runs (a fixture).
set -euo pipefail
np=$1 out=$2 ref=$3 kerf=$4 compare=$5 deck=$6
shift 6
rm -rf "$out"
mpirun --oversubscribe -np "$np" "$kerf" run "$deck" --out "$out" -q "$@"
[ "$ref" = "-" ] && exit 0
final=$(ls "$out"/checkpoint/ckpt_*.h5 | sort | tail -n 1)
"$compare" "$ref" "$final"
