#!/usr/bin/env python3
"""bonded_coupling_check.py KERF DECK OUT [--set KEY=VALUE ...]: in a bonded bed kerf
advises half the coupling limit it estimates (on bonded rock the true limit was measured
at 0.57-0.70 of it, doc/pore_water.md), takes that for fluid.coupling_interval 0 (at most
10 steps) and warns of an explicit interval between the two; without bonds it advises
the limit itself. One step of each run: only the start-up is checked."""
import json
import subprocess
import sys
from pathlib import Path

CAP = 10  # kCouplingIntervalFromLimitCap


def run(kerf, deck, out, sets):
    args = [kerf, "run", deck, "--out", str(out), "--set", "time.duration=0", "--set", "time.steps=1"]
    for s in sets:
        args += ["--set", s]
    done = subprocess.run(args, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"FAIL: {' '.join(args)} exited {done.returncode}:\n{done.stdout}{done.stderr}")
    fluid = json.loads((out / "run.json").read_text())["model"]["fluid"]
    return fluid, done.stdout + done.stderr


def main():
    kerf, deck, out = sys.argv[1], sys.argv[2], Path(sys.argv[3])
    sets = [a for a in sys.argv[4:] if a != "--set"]
    failures = []

    def expect(ok, what):
        print(("ok:   " if ok else "FAIL: ") + what)
        if not ok:
            failures.append(what)

    auto, _ = run(kerf, deck, out / "bonded_auto", sets + ["fluid.coupling_interval=0"])
    limit, advised = auto["coupling_interval_limit"], auto["coupling_interval_advised"]
    expect(limit >= 4, f"the scene has a limit to halve ({limit} steps)")
    expect(advised == max(1, int(0.5 * limit)), f"bonded: advised {advised} is half the limit {limit}")
    expect(auto["coupling_interval"] == min(advised, CAP),
           f"coupling_interval 0 takes the advised interval, at most {CAP}: {auto['coupling_interval']}")
    expect(auto["coupling_interval"] < limit, "and less than the estimate itself")

    between = advised + 1
    if between <= limit:
        explicit, log = run(kerf, deck, out / "bonded_between", sets + [f"fluid.coupling_interval={between}"])
        expect(explicit["coupling_interval"] == between, f"an explicit {between} steps is run as asked")
        expect("above half the estimated limit" in log and "bonded bed" in log,
               f"and warned of: {between} lies between the advised {advised} and the limit {limit}")
        quiet, log = run(kerf, deck, out / "bonded_advised", sets + [f"fluid.coupling_interval={advised}"])
        expect("above half the estimated limit" not in log, f"the advised {advised} steps draw no warning")

    unbonded, _ = run(kerf, deck, out / "unbonded", sets + ["fluid.coupling_interval=0", "bonds.model=none"])
    expect(unbonded["coupling_interval_advised"] == unbonded["coupling_interval_limit"],
           f"without bonds the advised interval is the limit ({unbonded['coupling_interval_limit']})")
    if failures:
        sys.exit(1)


if __name__ == "__main__":
    main()
