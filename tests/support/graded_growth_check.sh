#!/usr/bin/env bash
# Prepares a graded bed and checks that its growth stayed below the overlap guard with a
# margin: graded_growth_check.sh KERF DECK OUT_H5 MAX_PEAK [--set ...]. KERF_LAUNCH (e.g.
# "mpirun -np 2") runs kerf under MPI.
set -uo pipefail
kerf=$1 deck=$2 out=$3 max_peak=$4
shift 4
mkdir -p "$(dirname "$out")"
log=$(${KERF_LAUNCH:-} "$kerf" prepare "$deck" --out "$out" "$@" 2>&1)
rc=$?
echo "$log" | grep -v "KE "
if [ $rc -ne 0 ]; then
  echo "FAIL: kerf prepare exited with $rc"
  exit 1
fi
peak=$(echo "$log" | sed -n 's|.*largest overlap / radius \([0-9.eE+-]*\).*|\1|p' | head -1)
if [ -z "$peak" ]; then
  echo "FAIL: no growth line with the largest overlap in the log"
  exit 1
fi
if ! awk -v p="$peak" -v m="$max_peak" 'BEGIN { exit !(p > 0 && p < m) }'; then
  echo "FAIL: the growth's largest overlap / radius $peak is not in (0, $max_peak)"
  exit 1
fi
echo "PASS: growth peaked at overlap / radius $peak (< $max_peak)"
