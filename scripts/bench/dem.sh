#!/usr/bin/env bash
# DEM throughput benchmark: the scenes "bed" and "cut" of ../shared/bench (bench_spec.md)
# on 1 and 2 ranks, in kerf and in LIGGGHTS (Debian package liggghts, installed first when
# missing; --no-peer: kerf only) from the peers' decks in the same invocation. Prints
# particle-steps/s, the kerf/LIGGGHTS ratio, bytes per particle and the mean blade force
# of "cut".
#
# usage: scripts/bench/dem.sh [--ranks "1 2"] [--scenes "bed cut"] [--repeats N] [--out DIR] [--no-peer]
#        environment: KERF_SHARED (default: ../shared beside the repository)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
ranks="1 2" scenes="bed cut" repeats=1 out="$root/out/bench/dem" no_peer=0
while (($#)); do
  case $1 in
    --ranks) ranks=$2; shift 2 ;;
    --scenes) scenes=$2; shift 2 ;;
    --repeats) repeats=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --no-peer) no_peer=1; shift ;;
    *) echo "dem.sh: unknown option '$1' (allowed: --ranks, --scenes, --repeats, --out, --no-peer)" >&2; exit 2 ;;
  esac
done
source "$root/scripts/bench/common.sh"
bed_csv="$shared/bench/bed_50k.csv"
[ -f "$bed_csv" ] || { echo "dem.sh: $bed_csv not found (set KERF_SHARED)" >&2; exit 2; }
mkdir -p "$out"
results="$out/results.csv"
echo "scene,code,ranks,repeat,particle_steps_per_s,bytes_per_particle,mean_fx_N" > "$results"

# Mean of the blade's F_x over steps 10,001-20,000 from kerf's series.csv.
kerf_mean_fx() {
  "$KERF_PYTHON" - "$1" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
sel = [float(r["blade_fx"]) for r in rows if int(r["step"]) > 10000]
print(f"{sum(sel) / len(sel):.4f}" if sel else "nan")
PY
}

run_kerf() {  # scene ranks repeat
  local scene=$1 np=$2 rep=$3 dir="$out/kerf_$1_np$2_r$3" extra=()
  [ "$scene" = bed ] && extra=(--warmup 50)
  mpirun --oversubscribe -np "$np" "$kerf" run "$root/scripts/bench/decks/$scene.yaml" --out "$dir" -q \
    --set particles.file="$bed_csv" "${extra[@]}" > "$dir.log" 2>&1 || { echo "kerf $scene np$np failed: $dir.log" >&2; exit 1; }
  local pss bpp fx=""
  read -r pss bpp < <("$KERF_PYTHON" -c "import json,sys; r=json.load(open(sys.argv[1]))['run']; \
print(r['particle_steps_per_second'], round(r['bytes_per_particle']))" "$dir/run.json")
  [ "$scene" = cut ] && fx=$(kerf_mean_fx "$dir/series.csv")
  echo "$scene,kerf,$np,$rep,$pss,$bpp,$fx" >> "$results"
}

run_liggghts() {  # scene ranks repeat
  local scene=$1 np=$2 rep=$3 tag="$1_np$2_r$3" steps=5000
  [ "$scene" = cut ] && steps=20000
  (cd "$peers" && mpirun --allow-run-as-root --oversubscribe -np "$np" liggghts -in "in.liggghts.$scene" \
     -var nsteps "$steps" -var tag "$tag" -log "log.$tag" > "screen.$tag" 2>&1) ||
    { echo "liggghts $scene np$np failed: $peers/screen.$tag" >&2; exit 1; }
  local loop fx=""
  loop=$(grep "Loop time of" "$peers/log.$tag" | tail -n 1 | awk '{print $4}')
  [ "$scene" = cut ] && fx=$(grep "BLADE_MEAN" "$peers/log.$tag" | tail -n 1 | awk '{print $6}')
  local pss
  pss=$("$KERF_PYTHON" -c "print(50000 * $steps / $loop)")
  echo "$scene,liggghts,$np,$rep,$pss,,$fx" >> "$results"
}

have_liggghts=0
if peer_ready liggghts liggghts; then
  have_liggghts=1
  work="$out/peer_work"
  rm -rf "$work" && mkdir -p "$work/logs"
  cp "$bed_csv" "$work/" && cp -r "$shared/bench/peers" "$work/peers"
  peers="$work/peers"
  (cd "$peers" && "$KERF_PYTHON" make_data.py > /dev/null)
fi

# Interleave the codes so slow drift of a shared machine affects both alike.
for rep in $(seq 1 "$repeats"); do
  for scene in $scenes; do
    for np in $ranks; do
      echo "running $scene on $np rank(s), repeat $rep"
      run_kerf "$scene" "$np" "$rep"
      ((have_liggghts)) && run_liggghts "$scene" "$np" "$rep"
    done
  done
done

"$KERF_PYTHON" - "$results" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
def med(code, scene, np, key):
    v = [float(r[key]) for r in rows if r["code"] == code and r["scene"] == scene and r["ranks"] == np and r[key] not in ("", "nan")]
    return statistics.median(v) if v else None
print(f"\n{'scene':6} {'ranks':>5} {'kerf p-steps/s':>15} {'LIGGGHTS':>12} {'ratio':>7} {'kerf B/particle':>16} {'Fx kerf':>9} {'Fx LIGGGHTS':>12}")
for scene in dict.fromkeys(r["scene"] for r in rows):
    for np in dict.fromkeys(r["ranks"] for r in rows if r["scene"] == scene):
        k, l = med("kerf", scene, np, "particle_steps_per_s"), med("liggghts", scene, np, "particle_steps_per_s")
        b = med("kerf", scene, np, "bytes_per_particle")
        fk, fl = med("kerf", scene, np, "mean_fx_N"), med("liggghts", scene, np, "mean_fx_N")
        fmt = lambda x, f: format(x, f) if x is not None else "-"
        print(f"{scene:6} {np:>5} {fmt(k, '15.3e')} {fmt(l, '12.3e')} {fmt(k / l if k and l else None, '7.2f')} "
              f"{fmt(b, '16.0f')} {fmt(fk, '9.3f')} {fmt(fl, '12.3f')}")
print(f"\n(medians over repeats; all runs in {sys.argv[1]}; bytes/particle = peak RSS of all ranks / particles)")
PY
