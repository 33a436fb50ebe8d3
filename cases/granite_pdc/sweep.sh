#!/bin/bash
# The granite_pdc runs of README.md, one after another on NP ranks (default 1):
#   cases/granite_pdc/sweep.sh [OUT=out/granite_pdc] [NP=1]
# Depth of cut 1.5 and 1.0 mm at 20 deg back rake; 10 and 30 deg at 1.5 mm (0.6 mm, less
# than a grain: not run for README.md); the default on another packing (seed 4) for the
# scatter between packings; 30 and 20 deg on a block twice as long. The tip
# heights are the settled surface (5.30 mm; plot.py measures it in each run) less d.
set -e
OUT=${1:-out/granite_pdc}
NP=${2:-1}
HERE=$(dirname "$0")
KERF=${KERF:-build/bin/kerf}
run() { mpirun -np "$NP" "$KERF" run "$HERE/case.yaml" --out "$OUT/$1" -q "${@:2}"; }
run r20_d1.5
run r20_d1.0 --set tools[0].position=[-0.0015,0.008,0.0043]
run r10_d1.5 --set tools[0].back_rake=10
run r30_d1.5 --set tools[0].back_rake=30
run r20_d1.5_seed4 --set particles.generate.seed=4
run r20_d0.6 --set tools[0].position=[-0.0015,0.008,0.0047]
# A block twice as long (28 mm: the back wall 21.5 mm ahead of the cut's end, not 7.5 mm),
# where the 30 deg cut jammed the 14 mm block against its back wall; 20 deg on it for the
# rake trend. The longer packing settles to its own surface (plot.py measures d).
LONG=(--set "particles.generate.region_hi=[0.028,0.016,0.0055]" --set "domain.hi=[0.030,0.018,0.03]"
      --set "walls[1].point=[0.028,0,0]")
run r30_d1.5_long --set tools[0].back_rake=30 "${LONG[@]}"
run r20_d1.5_long "${LONG[@]}"
