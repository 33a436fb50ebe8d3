#!/usr/bin/env bash
# Coupled-overhead benchmark: the sand_blade_30m cut with the pore pressure solved every
# 10 steps against the same cut DEM-only (fluid.mode off), from the same submerged bed,
# on 1 and 2 ranks. Prints time per step, the coupled/DEM-only ratio and the shares of
# coarse-graining, pressure solve and force interpolation. Yade (Debian package yade,
# installed first when missing; --no-peer: kerf only) runs its FlowEngine deck from
# ../shared/bench/peers with the flow on and off in the same invocation, and its overhead
# is printed beside ours.
#
# usage: scripts/bench/coupled.sh [--ranks "1 2"] [--steps N] [--interval N] [--repeats N] [--out DIR] [--no-peer]
#        environment: KERF_SHARED (default: ../shared beside the repository)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
ranks="1 2" steps=2000 interval=10 repeats=1 out="$root/out/bench/coupled" no_peer=0
while (($#)); do
  case $1 in
    --ranks) ranks=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --interval) interval=$2; shift 2 ;;
    --repeats) repeats=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --no-peer) no_peer=1; shift ;;
    *) echo "coupled.sh: unknown option '$1' (allowed: --ranks, --steps, --interval, --repeats, --out, --no-peer)" >&2; exit 2 ;;
  esac
done
source "$root/scripts/bench/common.sh"
deck="$root/cases/sand_blade_30m/case.yaml"
mkdir -p "$out"
out=$(cd "$out" && pwd)  # deck paths resolve from the deck's folder
results="$out/results.csv"
echo "code,mode,ranks,repeat,steps,seconds_per_step,coarse_grain_s,solve_s,interpolate_s" > "$results"

# One submerged bed for every run (the case generates and settles it on first use).
if [ ! -f "$out/prep/bed.h5" ]; then
  mpirun --oversubscribe -np 2 "$kerf" run "$deck" --out "$out/prep" -q --set time.steps=1 --set time.duration=0 \
    > "$out/prep.log" 2>&1 || { echo "coupled.sh: bed preparation failed: $out/prep.log" >&2; exit 1; }
fi

run_kerf() {  # mode ranks repeat
  local mode=$1 np=$2 rep=$3 dir="$out/kerf_$1_np$2_r$3"
  mpirun --oversubscribe -np "$np" "$kerf" run "$deck" --out "$dir" -q --warmup 200 \
    --set particles.source=file --set particles.file="$out/prep/bed.h5" --set time.duration=0 \
    --set time.steps=$((steps + 200)) --set fluid.mode="$mode" --set fluid.coupling_interval="$interval" \
    --set output.vtk_interval=0 > "$dir.log" 2>&1 || { echo "kerf $mode np$np failed: $dir.log" >&2; exit 1; }
  "$KERF_PYTHON" - "$dir/run.json" "$mode" "$np" "$rep" "$steps" >> "$results" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
f = j["model"]["fluid"]
t = j["run"]["timed_seconds"] / int(sys.argv[5])
print(f"kerf,{sys.argv[2]},{sys.argv[3]},{sys.argv[4]},{sys.argv[5]},{t:.6g},"
      f"{f.get('seconds_coarse_grain', 0):.4g},{f.get('seconds_solve', 0):.4g},{f.get('seconds_interpolate', 0):.4g}")
PY
}

run_yade() {  # flow(0|1) repeat
  local flow=$1 rep=$2 peers="$shared/bench/peers"
  (cd "$peers" && FLOW=$flow NSTEPS=400 yade -j1 -n -x yade_flow.py) > "$out/yade_flow$1_r$2.log" 2>&1 ||
    { echo "yade flow=$flow failed: $out/yade_flow$1_r$2.log" >&2; return 1; }
  local loop
  loop=$(grep -o 'loop_s=[0-9.e+-]*' "$out/yade_flow$1_r$2.log" | tail -n 1 | cut -d= -f2)
  echo "yade,$([ "$flow" = 1 ] && echo flow || echo dem),1,$rep,400,$(awk -v l="$loop" 'BEGIN{print l / 400}'),,," >> "$results"
}

have_yade=0
peer_ready yade yade && have_yade=1

for rep in $(seq 1 "$repeats"); do
  for np in $ranks; do
    run_kerf off "$np" "$rep"   # DEM-only and coupled interleaved, so drift hits both
    run_kerf darcy "$np" "$rep"
  done
  if ((have_yade)); then
    run_yade 0 "$rep" && run_yade 1 "$rep" || true
  fi
done

"$KERF_PYTHON" - "$results" "$interval" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
def med(code, mode, ranks):
    v = [float(r["seconds_per_step"]) for r in rows if r["code"] == code and r["mode"] == mode and r["ranks"] == ranks]
    return statistics.median(v) if v else None
print(f"\ncoupled overhead, pressure solved every {sys.argv[2]} steps (median of repeats)")
print(f"{'code':6} {'ranks':>5} {'DEM-only s/step':>16} {'coupled s/step':>15} {'ratio':>7}  shares of the coupled run")
for ranks in sorted({r["ranks"] for r in rows if r["code"] == "kerf"}):
    a, b = med("kerf", "off", ranks), med("kerf", "darcy", ranks)
    c = [r for r in rows if r["code"] == "kerf" and r["mode"] == "darcy" and r["ranks"] == ranks][-1]
    total = b * int(c["steps"])
    shares = ", ".join(f"{k} {100 * float(c[k + '_s']) / total:.1f}%" for k in ("coarse_grain", "solve", "interpolate"))
    print(f"{'kerf':6} {ranks:>5} {a:16.4e} {b:15.4e} {b / a:7.3f}  {shares} (rank 0, all exchanges)")
a, b = med("yade", "dem", "1"), med("yade", "flow", "1")
if a and b:
    print(f"{'yade':6} {'1':>5} {a:16.4e} {b:15.4e} {b / a:7.3f}  FlowEngine every step, 10k spheres (its own scene)")
else:
    print("yade: not installed (Debian package yade) or failed: no peer ratio this run")
PY
