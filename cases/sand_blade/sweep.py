#!/usr/bin/env python3
"""The sand_blade sweep: dry and under several heads at two blade speeds.

    sweep.py [--runs out/sand_blade] [--np 2] [--speeds 0.2 0.4] [--heads real 50 400]
             [--travel 0.04] [--set key=value ...]

A head is the atmosphere above the water: `real` (101325 Pa, at 0 m depth) or a number
X, the atmosphere set to the vapour pressure plus X Pa (fluid.atmospheric_pressure): a
scaled head for the cavitating regime (README.md). Each run records the head at the cut,
the ambient pressure at the middle of the cut layer minus the vapour pressure.

`kerf prepare` makes the settled bed first (RUNS/bed.h5); every run then starts from that settled bed,
so the runs differ only in speed and water. Each run goes to RUNS/v<speed>_<atm or headX>
(RUNS/v<speed>_dry without water, RUNS/v<speed>_drained submerged with the pore pressure
held hydrostatic: buoyancy only); RUNS/summary.json collects the means over the second
half of the travel (scripts/validation/cut_runs.py). --set passes deck overrides to every
run (e.g. a finer bed: see README.md).
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts", "validation"))
import cut_runs  # noqa: E402
import miedema  # noqa: E402

APPROACH = 0.001  # the blade starts 1 mm in front of the bed face
# case.yaml: the water surface is at the top of the domain (z = 0.07 m); the cut layer
# lies between the cutting edge (z = 0.025 m) and the bed surface (about 0.045 m).
Z_TOP, Z_CUT = 0.07, 0.035
P_ATM, P_VAPOUR = 101325.0, 2340.0  # kerf's default fluid.atmospheric_pressure, vapour_pressure


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", default="out/sand_blade")
    ap.add_argument("--deck", default=os.path.join(HERE, "case.yaml"))
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--speeds", type=float, nargs="+", default=[0.2, 0.4])
    ap.add_argument("--heads", nargs="+", default=["real", "50", "400"])
    ap.add_argument("--travel", type=float, default=0.04, help="blade travel into the bed [m]")
    ap.add_argument("--no-dry", action="store_true", help="skip the dry and drained runs")
    ap.add_argument("--z-top", type=float, default=Z_TOP, help="the water surface's height in the deck [m]")
    ap.add_argument("--z-cut", type=float, default=Z_CUT, help="the middle of the cut layer [m]")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--bed", default=None, help="the settled bed to start from, prepared there if missing "
                    "(default RUNS/bed.h5; another sweep's bed for other tools or speeds on the same packing)")
    a = ap.parse_args()
    common = dict(s.split("=", 1) for s in a.set)
    os.makedirs(a.runs, exist_ok=True)

    bed = os.path.abspath(a.bed or os.path.join(a.runs, "bed.h5"))  # a deck resolves relative paths from its folder
    if not os.path.exists(bed):
        print("preparing the bed", flush=True)
        cut_runs.run(a.deck, bed, common, a.np, command="prepare")
    from_bed = {**common, "particles.source": "file", "particles.file": bed}

    summary = {"travel": a.travel, "runs": {}}
    for v in a.speeds:
        cases = []
        for h in a.heads:
            p_atm = P_ATM if h == "real" else P_VAPOUR + float(h)
            head = p_atm + miedema.RHO_W * miedema.G * (a.z_top - a.z_cut) - P_VAPOUR
            cases.append((f"v{v:g}_{'atm' if h == 'real' else 'head' + h}", {"fluid.atmospheric_pressure": p_atm},
                          head, "darcy"))
        if not a.no_dry:
            # The drained run is the reference of the pore part: the same submerged layer
            # (its buoyant weight, as in Miedema's G) without the under-pressure.
            cases[:0] = [(f"v{v:g}_dry", {"fluid.mode": "off"}, None, "dry"),
                         (f"v{v:g}_drained", {"fluid.mode": "drained"}, None, "drained")]
        for name, extra, head, water in cases:
            out = os.path.join(a.runs, name)
            sets = {**from_bed, "tools[0].velocity": f"[{v},0,0]", "time.duration": (a.travel + APPROACH) / v, **extra}
            if os.path.exists(os.path.join(out, "command.txt")):  # finished in an earlier sweep
                print(f"{name}: reusing {out}", flush=True)
            else:
                print(f"{name}: running", flush=True)
                cut_runs.run(a.deck, out, sets, a.np)
            s = cut_runs.cut_summary(out)
            s.update(speed=v, head=head, water=water)
            summary["runs"][name] = s
            print(f"{name}: -Fx {s['fx']:.3f} N" + (f", water {s['water_fx']:.3f} N, p_min {s['pore_p_min'] / 1e3:.1f} kPa"
                                                  if "water_fx" in s else ""), flush=True)
            cut_runs.save(os.path.join(a.runs, "summary.json"), summary)
    print(f"wrote {os.path.join(a.runs, 'summary.json')}")


if __name__ == "__main__":
    main()
