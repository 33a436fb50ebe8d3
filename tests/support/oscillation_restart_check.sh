#!/usr/bin/env bash
# oscillation_restart_check.sh KERF DECK OUT: the oscillation watch's state travels in the
# checkpoint. stability.yaml forced to 92 steps per solve stops at step 2392 (exit 3);
# restarted from its checkpoint at step 2024 (22 exchanges in, the flips already counting)
# it must stop at the same step with the same message on 2 ranks, and at the same step on
# 3. A watch starting afresh at 2024 would need 16 more exchanges, past the run's end.
set -uo pipefail
kerf=$1 deck=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
run() {  # ranks folder [checkpoint]: prints the exit code
  local restart=()
  [ $# -ge 3 ] && restart=(--restart "$3")
  mpirun --oversubscribe -np "$1" "$kerf" run "$deck" --out "$out/$2" -q --set fluid.coupling_interval=92 \
    --set fluid.allow_unstable_coupling=true --set output.checkpoint_interval=2024 "${restart[@]}" \
    > "$out/$2.log" 2>&1
  echo $?
}
message() { grep 'oscillates with growing amplitude' "$out/$1.log"; }
fail() { echo "FAIL: $*"; cat "$out"/*.log; exit 1; }

[ "$(run 2 whole)" -eq 3 ] || fail "the forced run did not stop with exit 3"
message whole | grep -q 'step 2392 ' || fail "the forced run did not stop at step 2392"
for np in 2 3; do
  cp -r "$out/whole" "$out/np$np" && rm -f "$out/np$np"/checkpoint/failed_*.h5
  code=$(run "$np" "np$np" "$out/np$np/checkpoint/ckpt_000000002024.h5")
  [ "$code" -eq 3 ] || fail "restarted on $np ranks at step 2024: exit $code, not 3"
  message "np$np" | grep -q 'step 2392 ' || fail "restarted on $np ranks: not stopped at step 2392"
done
[ "$(message np2)" = "$(message whole)" ] || fail "restarted on 2 ranks: another message than the whole run's"
echo "the restarted runs stop at step 2392 as the whole run does"
