#!/usr/bin/env bash
# coupling_limit_check.sh KERF DECK OUT PYTHON CHECK [DECAY [KEY=VALUE ...]]: both sides of
# the coupling stability limit. A first run reports the limit L (run.json); at L steps per
# pressure solve the disturbance must decay (its kinetic energy below DECAY of the start,
# default 1e-3), past it the deck is refused (exit 2) unless forced, and forced at 4 L it
# must grow (or be stopped by a guard, exit 3). Asked for 0 steps, kerf must take
# min(L, 10) and say so in run.json. KEY=VALUE: deck overrides for every run.
set -euo pipefail
kerf=$1 deck=$2 out=$3 py=$4 check=$5 decay=${6:-1e-3}
shift $(($# < 6 ? $# : 6))
sets=()
for kv in "$@"; do sets+=(--set "$kv"); done
rm -rf "$out" && mkdir -p "$out"
mpirun --oversubscribe -np 1 "$kerf" run "$deck" --out "$out/probe" -q --set time.steps=10 "${sets[@]}" > /dev/null
limit=$("$py" -c "import json,sys; print(json.load(open(sys.argv[1]))['model']['fluid']['coupling_interval_limit'])" "$out/probe/run.json")
echo "coupling stability limit: $limit steps"
[ "$limit" -ge 2 ] && [ "$limit" -lt 1000 ] || { echo "FAIL: limit $limit out of the range this scene needs"; exit 1; }
# Interval 0 on this scene (limit above the cap) and on a less permeable bed (limit below it).
for perm in default 0.05e-3; do
  extra=() && [ "$perm" != default ] && extra=(--set fluid.permeability_diameter="$perm")
  mpirun --oversubscribe -np 1 "$kerf" run "$deck" --out "$out/from_limit_$perm" -q --set time.steps=10 \
    --set fluid.coupling_interval=0 "${extra[@]}" "${sets[@]}" > /dev/null
  "$py" - "$out/from_limit_$perm/run.json" "$perm" <<'PY'
import json, sys
fluid = json.load(open(sys.argv[1]))["model"]["fluid"]
limit, got = fluid["coupling_interval_limit"], fluid["coupling_interval"]
want = min(limit, 10)
if got != want or fluid["coupling_interval_from_limit"] is not True:
    sys.exit(f"FAIL: interval 0 gave {got} steps (from limit: {fluid['coupling_interval_from_limit']}), "
             f"want {want} (limit {limit})")
if (sys.argv[2] == "default") != (limit > 10):
    sys.exit(f"FAIL: permeability diameter {sys.argv[2]}: limit {limit} is not on the side of the cap it tests")
print(f"ok:   interval 0 took {got} steps (limit {limit}, permeability diameter {sys.argv[2]})")
PY
done
mpirun --oversubscribe -np 2 "$kerf" run "$deck" --out "$out/at_limit" -q --set fluid.coupling_interval="$limit" \
  "${sets[@]}" > /dev/null
"$py" "$check" decays "$out/at_limit" "$decay"
set +e
mpirun --oversubscribe -np 2 "$kerf" run "$deck" --out "$out/refused" -q --set fluid.coupling_interval=$((limit + 1)) \
  "${sets[@]}" > "$out/refused.log" 2>&1
code=$?
set -e
[ "$code" -eq 2 ] && grep -q "fluid.coupling_interval" "$out/refused.log" && [ ! -e "$out/refused" ] ||
  { echo "FAIL: interval $((limit + 1)) not refused before any output (exit $code)"; cat "$out/refused.log"; exit 1; }
echo "ok:   interval $((limit + 1)) refused: $(grep -o 'exceeds the coupling stability limit[^:]*' "$out/refused.log")"
set +e
mpirun --oversubscribe -np 2 "$kerf" run "$deck" --out "$out/forced" -q --set fluid.coupling_interval=$((4 * limit)) \
  --set fluid.allow_unstable_coupling=true "${sets[@]}" > "$out/forced.log" 2>&1
code=$?
set -e
if [ "$code" -eq 3 ]; then
  echo "ok:   forced at $((4 * limit)) steps the run went unstable and was stopped: $(grep -o 'run stopped.*' "$out/forced.log" | cut -c1-160)"
elif [ "$code" -eq 0 ]; then
  "$py" "$check" grows "$out/forced"
else
  echo "FAIL: forced run exited $code"; cat "$out/forced.log"; exit 1
fi
