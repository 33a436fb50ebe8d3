#!/usr/bin/env python3
"""case_smoke_check.py OUT [COLUMN...]: a case's smoke run wrote series.csv with at least
two rows, every value finite, the named columns present, and run.json."""
import csv
import math
import os
import sys


def main():
    out, columns = sys.argv[1], sys.argv[2:]
    series = os.path.join(out, "series.csv")
    for f in (series, os.path.join(out, "run.json")):
        if not os.path.exists(f):
            print(f"FAIL: {f} missing")
            return 1
    with open(series) as f:
        rows = list(csv.DictReader(f))
    if len(rows) < 2:
        print(f"FAIL: {series} has {len(rows)} rows (want >= 2)")
        return 1
    for c in columns:
        if c not in rows[0]:
            print(f"FAIL: column {c} missing from {series}")
            return 1
    for k, r in enumerate(rows):
        for c, v in r.items():
            if not math.isfinite(float(v)):
                print(f"FAIL: row {k} column {c} = {v}")
                return 1
    print(f"ok: {len(rows)} finite rows, {len(rows[0])} columns")
    return 0


if __name__ == "__main__":
    sys.exit(main())
