#!/usr/bin/env bash
# coupling_limit_followed_check.sh KERF DECK OUT PYTHON: a bed whose cells pack during the
# run (press.yaml) must have its coupling stability limit followed after the start.
#  - at 10 steps per solve (inside the packed limit) the run ends, with no warning, and
#    run.json shows the limit fallen from above 40 at the start to 10-39;
#  - at 40 (accepted at the start, past the packed limit) kerf warns, naming the step and
#    the porosity, before any guard stops the run, and says so in run.json if it ends.
set -euo pipefail
kerf=$1 deck=$2 out=$3 py=$4
rm -rf "$out" && mkdir -p "$out"
mpirun --oversubscribe -np 2 "$kerf" run "$deck" --out "$out/inside" -q > "$out/inside.log" 2>&1
! grep -q "coupling stability limit is" "$out/inside.log" ||
  { echo "FAIL: warned at 10 steps per solve"; cat "$out/inside.log"; exit 1; }
"$py" - "$out/inside/run.json" <<'PY'
import json, sys
f = json.load(open(sys.argv[1]))["model"]["fluid"]
start, low = f["coupling_interval_limit"], f["coupling_interval_limit_min"]
if not (start > 40 and 10 <= low < 40 and f["coupling_interval_past_limit_step"] == -1):
    sys.exit(f"FAIL: limit {start} at the start, {low} at least (want above 40, then 10-39), "
             f"past at step {f['coupling_interval_past_limit_step']}")
print(f"ok:   10 steps: limit from {start} to {low} steps (porosity {f['coupling_limit_min_porosity']:.3f} "
      f"at step {f['coupling_limit_min_step']}), no warning")
PY
set +e
mpirun --oversubscribe -np 2 "$kerf" run "$deck" --out "$out/past" -q --set fluid.coupling_interval=40 \
  > "$out/past.log" 2>&1
code=$?
set -e
warned=$(grep -o "warning (rank 0): step [0-9]*: the densest cell has packed to porosity [0-9.]*" "$out/past.log" | head -1)
[ -n "$warned" ] && [ "$(grep -c "coupling stability limit is" "$out/past.log")" -eq 1 ] ||
  { echo "FAIL: no single warning at 40 steps per solve (exit $code)"; cat "$out/past.log"; exit 1; }
warn_step=$(echo "$warned" | sed 's/.*step \([0-9]*\):.*/\1/')
if [ "$code" -eq 3 ]; then
  stop_step=$(grep -o "run stopped: step [0-9]*" "$out/past.log" | grep -o "[0-9]*$")
  [ "$stop_step" -gt "$warn_step" ] || { echo "FAIL: stopped at $stop_step, warned at $warn_step"; exit 1; }
  echo "ok:   40 steps: warned at step $warn_step, the run stopped at step $stop_step"
elif [ "$code" -eq 0 ]; then
  "$py" -c "import json,sys; s=json.load(open(sys.argv[1]))['model']['fluid']['coupling_interval_past_limit_step']; sys.exit(0 if s == int(sys.argv[2]) else 'FAIL: run.json past-limit step ' + str(s))" \
    "$out/past/run.json" "$warn_step"
  echo "ok:   40 steps: warned at step $warn_step, the run ended"
else
  echo "FAIL: exit $code"; cat "$out/past.log"; exit 1
fi
