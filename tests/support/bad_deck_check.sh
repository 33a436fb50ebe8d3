#!/usr/bin/env bash
# bad_deck_check.sh KERF DECK OUT [kerf args...]
# A bad deck must stop before any compute with exit code 2 and an error message that
# matches the deck's first line "# expect: REGEX"; output already in OUT must survive.
set -uo pipefail
kerf=$1 deck=$2 out=$3
shift 3
expect=$(sed -n '1s/^# expect: //p' "$deck")
[ -n "$expect" ] || { echo "no '# expect:' line in $deck"; exit 1; }
rm -rf "$out" && mkdir -p "$out"
echo "earlier results" > "$out/series.csv"
# KERF_LAUNCH (e.g. "mpirun -np 2") runs it on several ranks: no rank may be left waiting.
# shellcheck disable=SC2086
stderr=$(timeout 60 ${KERF_LAUNCH:-} "$kerf" run "$deck" --out "$out" -q "$@" 2>&1 >/dev/null)
rc=$?
echo "$stderr"
[ "$rc" -eq 2 ] || { echo "FAIL: exit code $rc, expected 2 (input error)"; exit 1; }
grep -Eq -- "$expect" <<<"$stderr" || { echo "FAIL: message does not match '$expect'"; exit 1; }
[ "$(cat "$out/series.csv")" = "earlier results" ] || { echo "FAIL: earlier output in $out was changed"; exit 1; }
[ ! -e "$out/run.json" ] || { echo "FAIL: a run.json was written for a rejected deck"; exit 1; }
echo "ok: exit 2, message matches '$expect'"
