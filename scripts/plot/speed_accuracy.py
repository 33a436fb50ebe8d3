#!/usr/bin/env python3
"""Speed against accuracy on the sand_blade and rock_linear_cut cuts, and the stability map.

    speed_accuracy.py [--case sand|rock] [--size small|full] [--runs out/speed_accuracy] [--reuse]
                      [--np 1] [--doc doc/speed_accuracy.md]

Runs a ladder of model resolutions (time step fraction, coupling interval, fluid cell
size, particle size) of the wet sand_blade cut under the real atmosphere and charts the
wall time of each against its error: the mean -F_x over the second half of the travel
against the finest run's. Then probes the limits of each method (time step past the
contact law's stable fraction, coupling interval past the stability limit, cells below
two diameters) and records what kerf does there. --size small is a 40 x 12 x 25 mm bed
cut 10 mm deep (about 1,700 grains, minutes in all); full is the case itself.
--case rock does the same on rock_linear_cut under 0 m of water (1,525 bonded grains,
16 mm of the blade's travel; --size small and full are the same bed there), with its own
page template (speed_accuracy_rock_head.md).
Writes RUNS/ladder.json, RUNS/speed_accuracy.png and, with --doc, the page and its chart beside it.
"""
import argparse
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "scripts", "validation"))
import cut_runs  # noqa: E402

SMALL = {
    "domain.lo": "[-0.04, 0, 0]", "domain.hi": "[0.04, 0.012, 0.045]",
    "particles.generate.region_hi": "[0.04, 0.012, 0.025]", "particles.generate.settle_time": 0.02,
    "walls[1].point": "[0.04, 0, 0]", "tools[0].edge": "[-0.001, 0.006, 0.015]", "tools[0].width": 0.014,
    "tools[0].height": 0.02, "output.series_interval": 20,
}
SIZES = {"small": {"sets": SMALL, "travel": 0.012}, "full": {"sets": {}, "travel": 0.02}}
# (name, overrides, bed): the first is the reference (the finest of every ladder).
LADDER = [
    ("reference: dt 0.1, coupling 1, cells 3 d", {"time.dt_fraction": 0.1, "fluid.coupling_interval": 1}, "fine"),
    ("dt 0.2 (default), coupling 1", {"fluid.coupling_interval": 1}, "fine"),
    ("dt 0.3 (stable limit), coupling 1", {"time.dt_fraction": 0.3, "fluid.coupling_interval": 1}, "fine"),
    ("dt 0.2, coupling 4", {"fluid.coupling_interval": 4}, "fine"),
    ("dt 0.2, coupling 10 (the case)", {"fluid.coupling_interval": 10}, "fine"),
    ("dt 0.2, coupling 10, cells 2 d", {"fluid.coupling_interval": 10, "fluid.cell_size": 0.004}, "fine"),
    ("dt 0.2, coupling 10, cells 4 d", {"fluid.coupling_interval": 10, "fluid.cell_size": 0.008}, "fine"),
    ("dt 0.2, coupling 10, grains 1.5x", {"fluid.coupling_interval": 10}, "other"),
]
COARSE = {"particles.generate.radius_min": 1.35e-3, "particles.generate.radius_max": 1.65e-3}
# The stability map: each probe and the method it stresses.
PROBES = [
    ("time step past the stable fraction", "contact law (explicit Verlet)", {"time.dt_fraction": 0.4}),
    ("the same, forced (dry, so that the coupling limit does not refuse it first)", "contact law (explicit Verlet)",
     {"time.dt_fraction": 1.0, "time.allow_unstable_dt": True, "fluid.mode": "off"}),
    ("coupling interval past the limit", "solid-fluid exchange", {"fluid.coupling_interval": 200}),
    ("the same, forced", "solid-fluid exchange",
     {"fluid.coupling_interval": 200, "fluid.allow_unstable_coupling": True}),
    ("cells below 2 diameters", "coarse graining", {"fluid.cell_size": 0.003}),
]


# rock_linear_cut: the case's bed and deck, 16 mm of travel. Its defaults: dt 0.25 of the
# bond time (stable limit 0.4), coupling every 10 steps (limit 40), 5 mm cells
# (2 grain diameters, the least allowed).
ROCK_LADDER = [
    ("reference: dt 0.15, coupling 1, cells 5 mm", {"time.dt_fraction": 0.15, "fluid.coupling_interval": 1}, "fine"),
    ("dt 0.25 (the case), coupling 1", {"fluid.coupling_interval": 1}, "fine"),
    ("dt 0.35, coupling 1", {"time.dt_fraction": 0.35, "fluid.coupling_interval": 1}, "fine"),
    ("dt 0.25, coupling 10 (the case)", {}, "fine"),
    ("dt 0.25, coupling 30", {"fluid.coupling_interval": 30}, "fine"),
    ("dt 0.25, coupling 10, cells 7.5 mm (3 d)", {"fluid.cell_size": 0.0075}, "fine"),
    # Coarser grains do not fit: 3 interaction ranges across the 10 mm period allow at most
    # about 1.1x. The grain-size row goes finer instead (cells 2.5 diameters).
    ("dt 0.25, coupling 10, grains 0.8x (2 mm)", {}, "other"),
]
ROCK_PROBES = [
    ("time step past the stable fraction", "bond and contact laws (explicit Verlet)", {"time.dt_fraction": 0.45}),
    ("coupling interval past the limit", "solid-fluid exchange", {"fluid.coupling_interval": 400}),
    ("cells below 2 diameters", "coarse graining", {"fluid.cell_size": 0.004}),
]
CASES = {
    "sand": {"deck": os.path.join(ROOT, "cases", "sand_blade", "case.yaml"), "sizes": SIZES, "speed": 0.4,
             "ladder": LADDER, "other_grains": COARSE, "probes": PROBES, "head": "speed_accuracy_head.md",
             "png": "speed_accuracy.png", "title": "sand_blade ({size}), wet, 0.4 m/s"},
    "rock": {"deck": os.path.join(ROOT, "cases", "rock_linear_cut", "case.yaml"),
             "sizes": {k: {"sets": {}, "travel": 0.016} for k in SIZES}, "speed": 1.0, "ladder": ROCK_LADDER,
             "other_grains": {"particles.generate.radius_min": 0.9e-3, "particles.generate.radius_max": 1.1e-3},
             "probes": ROCK_PROBES, "head": "speed_accuracy_rock_head.md",
             "png": "speed_accuracy_rock.png", "title": "rock_linear_cut, 0 m, 1 m/s"},
}


def run_one(deck, bed, out, sets, np_, reuse=False):
    """(summary or None, message): a refused or stopped run gives kerf's first error line.
    With reuse, a run that finished before (its run.json written) is read, not run."""
    if reuse and os.path.exists(os.path.join(out, "run.json")):
        return cut_runs.cut_summary(out), "ran"
    try:
        cut_runs.run(deck, out, {**sets, "particles.source": "file", "particles.file": bed}, np_)
    except RuntimeError as e:
        lines = str(e).splitlines()
        for k, line in enumerate(lines):
            if line.startswith("kerf: input error:") and k + 1 < len(lines):
                return None, "refused: " + lines[k + 1]
            if line.startswith("kerf: run stopped:"):
                return None, "stopped: " + line[len("kerf: run stopped: "):]
        return None, str(e)[-300:]
    return cut_runs.cut_summary(out), "ran"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", choices=sorted(CASES), default="sand")
    ap.add_argument("--size", choices=sorted(SIZES), default="small")
    ap.add_argument("--runs", default="out/speed_accuracy")
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--doc", default=None)
    ap.add_argument("--reuse", action="store_true", help="read the ladder runs already in RUNS")
    a = ap.parse_args()
    case = CASES[a.case]
    deck, speed, other = case["deck"], case["speed"], case["other_grains"]
    size = case["sizes"][a.size]
    os.makedirs(a.runs, exist_ok=True)
    base = {**size["sets"], "tools[0].velocity": f"[{speed},0,0]", "time.duration": (size["travel"] + 0.001) / speed}
    beds = {}
    for name, extra in (("fine", {}), ("other", other)):
        beds[name] = os.path.abspath(os.path.join(a.runs, f"bed_{name}.h5"))
        if not os.path.exists(beds[name]):
            cut_runs.run(deck, beds[name], {**size["sets"], **extra}, a.np, command="prepare")
    rows = []
    for k, (name, sets, bed) in enumerate(case["ladder"]):
        out = os.path.join(a.runs, f"ladder{k}")
        s, msg = run_one(deck, beds[bed], out, {**base, **sets, **(other if bed == "other" else {})}, a.np,
                         a.reuse)
        if s:
            info = cut_runs.load(os.path.join(out, "run.json"))["run"]
            s.update(wall=info["wall_seconds"], particles=info["particles"])
        rows.append({"name": name, "summary": s, "message": msg})
        print(f"{name}: {msg}" + (f", -Fx {s['fx']:.4f} N, {s['wall']:.1f} s" if s else ""), flush=True)
    ref = rows[0]["summary"]
    probes = []
    for k, (what, method, sets) in enumerate(case["probes"]):
        s, msg = run_one(deck, beds["fine"], os.path.join(a.runs, f"probe{k}"), {**base, **sets}, a.np)
        probes.append({"what": what, "method": method, "sets": sets, "message": msg,
                       "fx": s["fx"] if s else None})
        print(f"probe {what}: {msg}", flush=True)
    cut_runs.save(os.path.join(a.runs, "ladder.json"), {"rows": rows, "probes": probes})

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for r in rows[1:]:
        s = r["summary"]
        if s:
            err = abs(s["fx"] / ref["fx"] - 1.0) * 100
            ax.plot(s["wall"], err, "o")
            ax.annotate(r["name"], (s["wall"], err), fontsize=7)
    ax.axvline(ref["wall"], ls=":", color="gray")
    ax.set_xlabel("wall time [s]")
    ax.set_ylabel("|mean -F_x / reference - 1| [%]")
    ax.set_title(case["title"].format(size=a.size) + ": cost against error (reference at the dotted line)")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    png = os.path.join(a.runs, "speed_accuracy.png")
    fig.savefig(png, dpi=110)
    table = ["| model | grains at the end | wall time | -F_x | error vs reference |", "|---|---|---|---|---|"]
    for r in rows:
        s = r["summary"]
        if s:
            table.append(f"| {r['name']} | {s['particles']} | {s['wall']:.1f} s | {s['fx']:.4f} N | "
                         f"{100 * (s['fx'] / ref['fx'] - 1):+.1f}% |")
        else:
            table.append(f"| {r['name']} | - | - | - | {r['message']} |")
    stab = ["| probe | method | overrides | what kerf does |", "|---|---|---|---|"]
    for p in probes:
        sets = ", ".join(f"`{k}={v}`" for k, v in p["sets"].items())
        what = p["message"] if p["fx"] is None else f"runs to the end (-F_x {p['fx']:.4f} N)"
        stab.append(f"| {p['what']} | {p['method']} | {sets} | {what.replace('|', '/')} |")
    print("\n".join(table) + "\n\n" + "\n".join(stab))
    if a.doc:
        with open(os.path.join(HERE, case["head"])) as f:
            head = f.read()
        commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                                text=True).stdout.strip()
        with open(a.doc, "w") as f:
            f.write(head.replace("@SIZE@", a.size).replace("@COMMIT@", commit).replace("@NP@", str(a.np))
                    .replace("@LADDER@", "\n".join(table)).replace("@PROBES@", "\n".join(stab)))
        # The chart beside the page, under the name the page shows it by.
        fig.savefig(os.path.join(os.path.dirname(os.path.abspath(a.doc)), case["png"]), dpi=110)
        print(f"wrote {a.doc}")


if __name__ == "__main__":
    main()
