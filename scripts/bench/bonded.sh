#!/usr/bin/env bash
# Bonded benchmark (../shared/bench/README.md "The bonded scene"): the settled 50k bed
# bonded into a block and compressed by a platen, 300 timed steps after 50 warm-up steps,
# in kerf (parallel bonds, scripts/bench/decks/bonded.yaml) on 1 and 2 ranks and in Yade
# (CohFrictMat, ../shared/bench/peers/yade_bonded.py, 1 thread; Debian package yade,
# installed first when missing; --no-peer: kerf only) in the same invocation. Prints
# particle-steps/s, bonds, the share of the pair pass (contacts and bonds, one pass) and
# the kerf/Yade ratio per core: of the medians, and the median of the repeats' own ratios
# (each repeat runs kerf and Yade back to back, so a shared machine's slow spells cancel
# in its ratio).
#
# usage: scripts/bench/bonded.sh [--ranks "1 2"] [--repeats N] [--out DIR] [--no-peer]
#        environment: KERF_SHARED (default: ../shared beside the repository)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
ranks="1 2" repeats=1 out="$root/out/bench/bonded" no_peer=0
while (($#)); do
  case $1 in
    --ranks) ranks=$2; shift 2 ;;
    --repeats) repeats=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --no-peer) no_peer=1; shift ;;
    *) echo "bonded.sh: unknown option '$1' (allowed: --ranks, --repeats, --out, --no-peer)" >&2; exit 2 ;;
  esac
done
source "$root/scripts/bench/common.sh"
bed="$shared/bench/bed_50k.csv"
mkdir -p "$out"
out=$(cd "$out" && pwd)
results="$out/results.csv"
echo "code,ranks,repeat,particles,bonds,timed_steps,particle_steps_per_s,pair_pass_share" > "$results"
# The platen starts on the highest particle, as in the Yade deck.
zmax=$("$KERF_PYTHON" -c "
import csv, sys
print(repr(max(float(r['z']) + float(r['radius']) for r in csv.DictReader(open(sys.argv[1])))))" "$bed")

run_kerf() {  # ranks repeat
  local np=$1 rep=$2 dir="$out/kerf_np$1_r$2"
  mpirun --oversubscribe -np "$np" "$kerf" run "$root/scripts/bench/decks/bonded.yaml" --out "$dir" -q --warmup 50 \
    --set particles.file="$bed" --set "walls[1].point=[0, 0, $zmax]" > "$dir.log" 2>&1 ||
    { echo "kerf np$np failed: $dir.log" >&2; exit 1; }
  "$KERF_PYTHON" - "$dir" "$np" "$rep" >> "$results" <<'PY'
import csv, json, sys
d = sys.argv[1]
j = json.load(open(d + "/run.json"))
rows = list(csv.DictReader(open(d + "/series.csv")))
t = j["timings_rank0"]
share = t["force"] / sum(t.values())
steps = j["run"]["final_step"] - 50
print(f"kerf,{sys.argv[2]},{sys.argv[3]},{j['run']['particles']},{rows[1]['bonds']},{steps},"
      f"{j['run']['particle_steps_per_second']:.4g},{share:.3f}")
PY
}

run_yade() {  # repeat
  local rep=$1 log="$out/yade_r$1.log"
  (cd "$shared/bench/peers" && NSTEPS=300 BED="$bed" yade -j1 -n -x yade_bonded.py) > "$log" 2>&1 ||
    { echo "yade failed: $log" >&2; return 1; }
  local line
  line=$(grep YADE_RESULT "$log" | tail -n 1)
  field() { echo "$line" | grep -o "$1=[0-9.e+-]*" | cut -d= -f2; }
  echo "yade,1,$rep,$(field N),$(field bonds_start),$(field steps),$(field pss)," >> "$results"
}

have_yade=0
peer_ready yade yade && have_yade=1

for rep in $(seq 1 "$repeats"); do
  for np in $ranks; do run_kerf "$np" "$rep"; done
  if ((have_yade)); then run_yade "$rep" || true; fi
done

"$KERF_PYTHON" - "$results" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
def med(code, ranks):
    v = [float(r["particle_steps_per_s"]) for r in rows if r["code"] == code and r["ranks"] == ranks]
    return statistics.median(v) if v else None
yade = med("yade", "1")
print("\nbonded scene: 50k bonded spheres under a platen, 300 timed steps (median of repeats)")
print(f"{'code':6} {'ranks':>5} {'bonds':>8} {'particle-steps/s':>17} {'per core':>10} {'vs Yade/core':>13}"
      f" {'paired':>7}")
def paired(ranks):
    """Median over repeats of kerf's per-core rate over Yade's in the same repeat."""
    y = {r["repeat"]: float(r["particle_steps_per_s"]) for r in rows if r["code"] == "yade"}
    v = [float(r["particle_steps_per_s"]) / int(ranks) / y[r["repeat"]] for r in rows
         if r["code"] == "kerf" and r["ranks"] == ranks and r["repeat"] in y]
    return f"{statistics.median(v):7.2f}" if v else f"{'-':>7}"
for code in ("kerf", "yade"):
    for ranks in sorted({r["ranks"] for r in rows if r["code"] == code}):
        pss = med(code, ranks)
        bonds = [r["bonds"] for r in rows if r["code"] == code and r["ranks"] == ranks][0]
        per_core = pss / int(ranks)
        ratio = f"{per_core / yade:13.2f}" if yade else f"{'-':>13}"
        pair = paired(ranks) if code == "kerf" else f"{'-':>7}"
        print(f"{code:6} {ranks:>5} {bonds:>8} {pss:17.4g} {per_core:10.4g} {ratio} {pair}")
if not yade:
    print("yade: not installed (Debian package yade) or failed: no peer figure this run")
kerf1 = [r for r in rows if r["code"] == "kerf" and r["ranks"] == "1"]
if kerf1:
    print(f"kerf pair pass (contacts and bonds) share of the step (1 rank): "
          f"{100 * float(kerf1[-1]['pair_pass_share']):.0f}%")
PY
