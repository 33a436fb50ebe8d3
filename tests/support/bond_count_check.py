#!/usr/bin/env python3
"""bond_count_check.py OUT [OTHER...]: in a run that removes no grain, the bonds it lost
(series.csv: intact bonds counted on every rank's pair lists) must be exactly the breaks
it recorded (cracks.csv, one row per break, written by one rank; series.csv's
bonds_broken counts those rows), so no bond vanished in migration or list rebuilds; and
the series and crack files of OTHER runs (other rank counts) must be identical to OUT's."""
import csv
import filecmp
import sys
from pathlib import Path


def main():
    out = Path(sys.argv[1])
    with open(out / "series.csv") as f:
        rows = list(csv.DictReader(f))
    with open(out / "cracks.csv") as f:
        cracks = list(csv.DictReader(f))
    first, last = rows[0], rows[-1]
    initial = float(first["bonds"]) + float(first["bonds_broken"]) + float(first["bonds_removed"])
    ok = True
    if not initial > 0:
        print("FAIL: no bonds were made")
        ok = False
    if float(last["removed"]) != 0:
        print(f"FAIL: {last['removed']} grains left the domain: the scene cannot tell a lost bond from a removed one")
        ok = False
    broken = float(last["bonds_broken"])
    lost = initial - float(last["bonds"])
    if broken != len(cracks) or lost != len(cracks):
        print(f"FAIL: {lost:.0f} bonds lost and {broken:.0f} counted broken, but {len(cracks)} breaks recorded")
        ok = False
    if not broken > 0:
        print("FAIL: no bond broke: the scene tests nothing")
        ok = False
    for row in rows:
        if float(row["bonds"]) + float(row["bonds_broken"]) != initial or float(row["bonds_removed"]) != 0:
            print(f"FAIL: step {row['step']}: bonds + broken != {initial:.0f}, or bonds removed without a grain removed")
            ok = False
            break
    for other in sys.argv[2:]:
        for name in ("series.csv", "cracks.csv"):
            if not filecmp.cmp(out / name, Path(other) / name, shallow=False):
                print(f"FAIL: {other}/{name} differs from {out}/{name}")
                ok = False
    if ok:
        print(f"ok: {initial:.0f} bonds made, {broken:.0f} broken = {len(cracks)} recorded breaks; "
              f"{len(sys.argv) - 2} other run(s) identical")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
