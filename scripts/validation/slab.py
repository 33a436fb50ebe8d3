#!/usr/bin/env python3
"""Plane-strain slabs: a cut on beds periodic across the blade width, from a few grains
thick to several times the case's width; the force per unit width of each against the
widest.

    slab.py [--case sand|rock] [--runs out/slab] [--np 2] [--widths W ...] [--speed V]
            [--travel L] [--set key=value ...]

sand: the sand_blade cut, dry (default widths 7.5, 15, 30 mm, 0.4 m/s, 20 mm of travel);
each width gets its own bed (`kerf prepare`, the case's grains and porosity in a
narrower periodic box), then the same cut.
rock: the rock_linear_cut case as it stands (2000 m of water by default, --set to
change; widths 10, 20, 40, 80 mm); each run generates, settles and bonds its own bed, then
cuts the case's 32 mm.
RUNS/summary.json holds the means over the second half of the travel. The blade spans
the period, so the bed is a slab of a wider cut. Output rows: width, grains, -F_x / w,
its ratio to the widest, wall time.
"""
import argparse
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import cut_runs  # noqa: E402

CASES = os.path.join(HERE, "..", "..", "cases")
APPROACH = 0.001


def sand_sets(w):
    return {"fluid.mode": "off", "domain.hi": f"[0.10, {w}, 0.07]",
            "particles.generate.region_hi": f"[0.10, {w}, 0.045]", "tools[0].edge": f"[-0.001, {w / 2}, 0.025]",
            "tools[0].width": w + 0.006}


def rock_sets(w):
    return {"fluid.water_depth": 2000, "domain.hi": f"[0.07, {w}, 0.07]",
            "particles.generate.region_hi": f"[0.06, {w}, 0.035]", "tools[0].edge": f"[-0.002, {w / 2}, 0.014]",
            "tools[0].width": w + 0.001}


CASE = {"sand": {"deck": os.path.join(CASES, "sand_blade", "case.yaml"), "sets": sand_sets, "prepare": True,
                 "widths": [0.0075, 0.015, 0.03]},
        "rock": {"deck": os.path.join(CASES, "rock_linear_cut", "case.yaml"), "sets": rock_sets, "prepare": False,
                 "widths": [0.01, 0.02, 0.04, 0.08]}}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", choices=sorted(CASE), default="sand")
    ap.add_argument("--runs", default="out/slab")
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--widths", type=float, nargs="+", help="periods [m] (default: the case's)")
    ap.add_argument("--speed", type=float, help="tool speed [m/s] (sand: default 0.4; rock: the case's)")
    ap.add_argument("--travel", type=float, help="cut length [m] (sand: default 0.02; rock: the case's)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    a = ap.parse_args()
    common = dict(s.split("=", 1) for s in a.set)
    os.makedirs(a.runs, exist_ok=True)
    out = {}
    case = CASE[a.case]
    deck = case["deck"]
    if a.case == "sand":
        a.speed = a.speed or 0.4
        a.travel = a.travel or 0.02
    for w in a.widths or case["widths"]:
        name = f"w{w * 1e3:g}mm"
        sets = {**case["sets"](w), **common}
        run_sets = dict(sets)
        if case["prepare"]:
            bed = os.path.abspath(os.path.join(a.runs, f"{name}_bed.h5"))
            cut_runs.prepare_once(deck, bed, sets, a.np)
            run_sets.update({"particles.source": "file", "particles.file": bed})
        if a.speed:
            run_sets["tools[0].velocity"] = f"[{a.speed},0,0]"
        if a.speed and a.travel:
            run_sets["time.duration"] = (a.travel + APPROACH) / a.speed
        folder = os.path.join(a.runs, name)
        t0 = time.time()
        s = cut_runs.cut_once(deck, folder, run_sets, a.np)
        s.update(width=w, fx_per_width=s["fx"] / w)
        if a.case == "rock":  # chips of 3-5 mm: also the mean past the first 2 mm, as the case's README gives
            s["fx_past_2mm_per_width"] = cut_runs.cut_summary(folder, start=0.002 / s["travel"])["fx"] / w
        out[name] = s
        print(f"{name}: {s['fx_per_width']:.2f} N/m ({time.time() - t0:.0f} s)", flush=True)
    widest = max(out.values(), key=lambda r: r["width"])
    for r in out.values():
        r["ratio_to_widest"] = r["fx_per_width"] / widest["fx_per_width"]
    cut_runs.save(os.path.join(a.runs, "summary.json"), out)
    for name, r in out.items():
        print(f"{name}: -F_x/w {r['fx_per_width']:.2f} N/m, ratio to the widest {r['ratio_to_widest']:.3f}, "
              f"wall {r['wall_seconds']:.0f} s")


if __name__ == "__main__":
    main()
