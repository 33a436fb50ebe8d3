#!/usr/bin/env bash
# Quick start: set up and build, run the default case (a sand bed cut by a blade under
# 30 m of water) on 2 MPI ranks, print a summary and write out/sand_blade_30m/forces.png.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
scripts/setup.sh
source scripts/env.sh

case_dir=cases/sand_blade_30m
out=out/sand_blade_30m/30m
mpirun -np 2 build/bin/kerf run "$case_dir/case.yaml" --out "$out" "$@"
"$KERF_PYTHON" scripts/plot/forces.py "$out" --tool blade --png "$out/forces.png"
