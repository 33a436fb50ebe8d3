#!/usr/bin/env bash
# bad_target_check.sh PYTHON CALIBRATE TARGETS OUT: calibrate.py must refuse TARGETS with
# exit code 2 and the message its first line expects, before running anything.
set -uo pipefail
py=$1 calibrate=$2 targets=$3 out=$4
expect=$(head -n 1 "$targets" | sed -n 's/^# expect: //p')
rm -rf "$out"
msg=$("$py" "$calibrate" "$targets" --out "$out" 2>&1)
rc=$?
if [ "$rc" -ne 2 ]; then echo "FAIL: exit code $rc (want 2): $msg"; exit 1; fi
if ! grep -Eq "$expect" <<< "$msg"; then echo "FAIL: message does not match '$expect': $msg"; exit 1; fi
if [ -e "$out/it00" ]; then echo "FAIL: a lab run started before the error"; exit 1; fi
echo "ok: refused with: $msg"
