#!/usr/bin/env python3
"""overlap_warning_check.py LIMIT OUT [OTHER...]: the run in OUT passed guards.warn_overlap
= LIMIT and ran on; its run.json names the warning once (the step, the overlap past LIMIT,
both particles) with the run's deepest overlap at or above it; OTHER runs (other rank
counts) record the same warning and the same deepest overlap, to the digit."""
import json
import sys
from pathlib import Path


def record(out):
    with open(Path(out) / "run.json") as f:
        return json.load(f)["run"]["max_overlap"]


def main():
    limit, out, others = float(sys.argv[1]), sys.argv[2], sys.argv[3:]
    r = record(out)
    problems = []
    if r["warned_step"] <= 0:
        problems.append(f"{out}: no warning past {limit} (deepest overlap {r['value']})")
    if r["warn_limit"] != limit:
        problems.append(f"{out}: warn limit {r['warn_limit']}, expected {limit}")
    if not r["value"] > limit:
        problems.append(f"{out}: deepest overlap {r['value']} not past the limit {limit}")
    if r["step"] < r["warned_step"]:
        problems.append(f"{out}: deepest overlap at step {r['step']} before the warning's {r['warned_step']}")
    text = r["warning"]
    for part in (f"step {r['warned_step']} ", f"(guards.warn_overlap = {limit:g})", "between particle ", "and particle "):
        if part not in text:
            problems.append(f"{out}: the warning lacks '{part}': {text}")
    for other in others:
        o = record(other)
        for key in ("value", "step", "warned_step", "warning"):
            if o[key] != r[key]:
                problems.append(f"{other}: {key} {o[key]!r} differs from {out}'s {r[key]!r}")
    if problems:
        print("\n".join(problems))
        return 1
    print(f"warned once at step {r['warned_step']}, deepest overlap {r['value']:.6g} at step {r['step']}; "
          f"{len(others)} other run(s) the same")
    return 0


if __name__ == "__main__":
    sys.exit(main())
