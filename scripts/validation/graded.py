#!/usr/bin/env python3
"""Graded beds against fully fine ones: the same cut on a bed of the case's grains
everywhere and on a bed whose grains are coarse below a fine band the tool passes
through (`particles.generate.fine`, doc/physics.md "Graded beds").

    graded.py [--case sand|rock] [--runs out/graded_<case>] [--seeds N ...] [--np 1]
              [--jobs 2] [--variants fine banded graded] [--conditions C ...]
              [--set key=value ...]

Per packing seed, three beds (rock: banded and graded by default, the banded bed being its
fully fine one):
  fine     the case's grains everywhere (what the graded bed is measured against);
  banded   the same grains, but placed band first, as the graded bed is: its band starts
           from the graded bed's very spheres, so the pair differs only in the layer
           below (the generator draws the band's spheres first, from the same seed);
  graded   coarse grains (twice the radius) below the band.
sand: the sand_blade bed (45 mm deep), the band from z = 15 mm (10 mm below the case's
cutting edge) up, dry and wet (water at 0 m), 0.4 m/s over 20 mm.
rock: the rock_linear_cut bed deepened to 55 mm so that the cut (20 mm, at 2000 m)
leaves a layer alone: the crushed zone reaches 12.7 mm below the cutting line on the
case's 35 mm bed (its README), the band starts 17 mm below it. The slab is 20 mm wide, not
the case's 10 mm: a periodic axis must hold 3 interaction ranges of the coarse grains.
The bonds are made at the start of each cut, as when the case generates its bed in the
run; the cut is the case's 32 mm.
Each bed is prepared first (`kerf prepare`) and the cutting edge set the case's cut depth
below that bed's own surface (`bed_surface`): graded rock beds settled up to 2.9 mm
higher than their banded twins, where a fixed edge would cut them deeper. Every run keeps the fully fine
bed's pressure cells and kernel, so the beds differ in their grains only.
RUNS/summary.json holds the means over the second half of the travel; the rows give
grains, -F_x and its change against the banded and the fine bed of the same seed and
condition, and the wall time. RUNS/means.json and the last lines give, per condition
and bed, the mean over the seeds run with its standard error, and the graded (and
banded) bed's change against the fully fine beds: of the means, and paired seed by seed.
Runs already in RUNS are read, not run again.
"""
import argparse
import concurrent.futures
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import cut_runs  # noqa: E402

sys.path.insert(0, os.path.join(HERE, "..", "plot"))
from cut_series import breaks_below, solid_layers  # noqa: E402

CASES = os.path.join(HERE, "..", "..", "cases")
APPROACH = 0.001
VARIANTS = ("fine", "banded", "graded")


def vec(v):
    return "[{}, {}, {}]".format(*v)


def band_sets(lo, hi, rmin, rmax):
    return {"particles.generate.fine.region_lo": vec(lo), "particles.generate.fine.region_hi": vec(hi),
            "particles.generate.fine.radius_min": rmin, "particles.generate.fine.radius_max": rmax}


CASE = {
    "sand": {
        "deck": os.path.join(CASES, "sand_blade", "case.yaml"), "seeds": list(range(7, 15)),
        "edge": (-0.001, 0.015), "cut_depth": 0.02, "region_hi": (0.10, 0.03, 0.045),
        "radii": (0.9e-3, 1.1e-3), "band": ((0, 0, 0.015), (0.10, 0.03, 0.045)),
        # the fine bed's cells (3 diameters) and kernel (2 diameters)
        "sets": {"fluid.cell_size": 0.006, "fluid.kernel_width": 0.004, "tools[0].velocity": "[0.4,0,0]",
                 "time.duration": (0.02 + APPROACH) / 0.4},
        # wet: the coupling interval is each bed's stability limit, at most the case's 10
        # steps (fluid.coupling_interval 0): the fine grains settled into the coarse layer's
        # pores make a graded bed's top cells denser (porosity 0.30), and its limit (6 to 8
        # steps) follows the packing; the fully fine and banded beds' limits are 12-13
        "conditions": {"dry": {"fluid.mode": "off"}, "wet": {"fluid.coupling_interval": 0}},
    },
    "rock": {
        "deck": os.path.join(CASES, "rock_linear_cut", "case.yaml"), "seeds": list(range(3, 9)),
        "edge": (-0.002, 0.01), "cut_depth": 0.02, "region_hi": (0.06, 0.02, 0.055),
        "radii": (1.125e-3, 1.375e-3), "band": ((0, 0, 0.017), (0.06, 0.02, 0.055)),
        # cells of at least 2 of the graded bed's mean diameters (5.25 mm), the same in all
        # three: 5.6 x 6.7 x 5.6 mm; the kernel of the fine bed (2 diameters)
        "sets": {"fluid.water_depth": 2000, "domain.hi": "[0.07, 0.02, 0.09]", "tools[0].width": 0.021,
                 "fluid.cell_size": 0.0053, "fluid.kernel_width": 0.005},
        "conditions": {"2000m": {}},
        # the banded bed is the fully fine one here (cases/rock_linear_cut/README.md)
        "variants": ["banded", "graded"],
        "crushed_zone": True,
    },
}


def crushed_zone(folder, travel, cut_line, band_lo):
    """The second half's breaks below the cutting line (cut_series.breaks_below, as the
    case's plot.py counts them): depth95, the deepest, and how many lie below the band's
    floor (in the coarse layer when graded)."""
    below = breaks_below(folder, cut_line, travel / 2, travel)
    return {"crushed_depth95": float(np.percentile(below, 95)) if len(below) else 0.0,
            "crushed_deepest": float(below.max()) if len(below) else 0.0,
            "breaks_below_band": int((below > cut_line - band_lo).sum())}


def variant_sets(case, variant):
    rmin, rmax = case["radii"]
    if variant == "fine":
        return {}
    band = band_sets(*case["band"], rmin, rmax)
    if variant == "banded":
        return band
    # contact.skin as a bed generated in the run would get it (0.1 of the region's radii);
    # read from a file, the default would be the least that holds the coarse pairs' bonds
    return {**band, "particles.generate.radius_min": 2 * rmin, "particles.generate.radius_max": 2 * rmax,
            "contact.skin": 0.2 * (rmin + rmax)}


def bed_surface(bed, band_lo, region_top):
    """Height of a flat bed at the band's bulk solid fraction holding the same solid above
    the band's middle z0 (layers of 0.5 mm by grain centres; the bulk from 3 mm above the
    band's floor to z0; grains more than 5 mm above the region, flung in the settling, left
    out). A mean over the surface's roughness, where a threshold on the layers' profile
    would pick one rough layer."""
    lower, layer, _ = solid_layers(bed, 5e-4)
    z0 = 0.5 * (band_lo + region_top)
    bulk = [v for z, v in zip(lower, layer) if band_lo + 0.003 <= z < z0]
    above = sum(v for z, v in zip(lower, layer) if z0 <= z < region_top + 0.005)
    return float(z0 + above / (sum(bulk) / len(bulk)) * 5e-4)


def one_run(case, runs, seed, variant, condition, common, ranks):
    """Prepares the bed unless RUNS holds it, sets the edge the cut depth below its
    surface, runs the cut unless RUNS holds it, and returns (name, summary)."""
    bed_sets = {"particles.generate.seed": seed, "particles.generate.region_hi": vec(case["region_hi"]),
                **variant_sets(case, variant)}
    bed = os.path.abspath(os.path.join(runs, f"s{seed}_{variant}_bed.h5"))
    cut_runs.prepare_once(case["deck"], bed, {**case["sets"], **bed_sets, **common}, ranks)
    band_lo = case["band"][0][2]
    surface = bed_surface(bed, band_lo, case["region_hi"][2])
    edge = (*case["edge"], surface - case["cut_depth"])
    run_sets = {**case["sets"], **bed_sets, **case["conditions"][condition],
                **common,
                "particles.source": "file", "particles.file": bed, "tools[0].edge": vec(edge)}
    name = f"s{seed}_{variant}_{condition}"
    folder = os.path.join(runs, name)
    s = cut_runs.cut_once(case["deck"], folder, run_sets, ranks)
    # the mean past the first 2 mm too (as slab.py gives it): the rock's chips are 3-5 mm
    s["fx_past_2mm"] = cut_runs.cut_summary(folder, start=0.002 / s["travel"])["fx"]
    s.update(seed=seed, variant=variant, condition=condition, bed_surface=surface, cutting_line=edge[2])
    fluid = cut_runs.load(os.path.join(folder, "run.json"))["model"].get("fluid", {})
    if "coupling_interval" in fluid:
        s.update({k: fluid[k] for k in ("coupling_interval", "coupling_interval_limit", "coupling_interval_limit_min")
                  if k in fluid})
    if case.get("crushed_zone"):
        s.update(crushed_zone(folder, s["travel"], edge[2], band_lo))
    return name, s


def seed_means(out):
    """Per condition and bed variant, the mean -F_x over the seeds run and its standard
    error; for graded (and banded), the change of that mean against the fully fine beds'
    mean and the mean of the per-seed changes (paired), each with its standard error.
    One packing moves a 20 mm cut's mean by several per cent, so a change is read
    against these errors, not from one pair."""
    def stats(values):
        v = np.asarray(values, dtype=float)
        se = float(v.std(ddof=1) / np.sqrt(len(v))) if len(v) > 1 else float("nan")
        return float(v.mean()), se
    means = {}
    for condition in sorted({s["condition"] for s in out.values()}):
        rows = {}
        for variant in VARIANTS:
            runs = {s["seed"]: s["fx"] for s in out.values() if s["condition"] == condition and s["variant"] == variant}
            if not runs:
                continue
            mean, se = stats(list(runs.values()))
            rows[variant] = {"seeds": len(runs), "fx": mean, "fx_standard_error": se,
                             "fx_min": min(runs.values()), "fx_max": max(runs.values()), "by_seed": runs}
        for variant, m in rows.items():
            for ref in ("banded", "fine"):
                if ref == variant or ref not in rows or variant == "fine":
                    continue
                base = rows[ref]["by_seed"]
                common = sorted(set(m["by_seed"]) & set(base))
                if not common:
                    continue
                m[f"change_vs_{ref}"] = m["fx"] / rows[ref]["fx"] - 1.0
                paired, paired_se = stats([m["by_seed"][k] / base[k] - 1.0 for k in common])
                m[f"paired_change_vs_{ref}"] = paired
                m[f"paired_change_vs_{ref}_standard_error"] = paired_se
        means[condition] = rows
    return means


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", choices=sorted(CASE), default="rock")
    ap.add_argument("--runs")
    ap.add_argument("--seeds", type=int, nargs="+")
    ap.add_argument("--np", type=int, default=1, help="ranks per run")
    ap.add_argument("--jobs", type=int, default=2, help="runs at once")
    ap.add_argument("--variants", nargs="+", choices=VARIANTS,
                    help="default: the case's (sand: fine banded graded; rock: banded graded)")
    ap.add_argument("--conditions", nargs="+", help="of the case's (sand: dry wet; rock: 2000m); default all")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    a = ap.parse_args()
    case = CASE[a.case]
    runs = a.runs or os.path.join("out", f"graded_{a.case}")
    os.makedirs(runs, exist_ok=True)
    common = dict(s.split("=", 1) for s in a.set)
    conditions = a.conditions or list(case["conditions"])
    unknown = sorted(set(conditions) - set(case["conditions"]))
    if unknown:
        ap.error(f"--conditions {' '.join(unknown)}: {a.case} has {', '.join(case['conditions'])}")
    variants = a.variants or case.get("variants", list(VARIANTS))
    jobs = [(seed, v, c) for seed in a.seeds or case["seeds"] for c in conditions for v in variants]
    out = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        futures = [pool.submit(one_run, case, runs, *j, common, a.np) for j in jobs]
        failed = []
        for f in concurrent.futures.as_completed(futures):
            try:
                name, s = f.result()
            except RuntimeError as e:  # the others go on; the script fails at the end
                failed.append(str(e))
                print(e, file=sys.stderr, flush=True)
                continue
            out[name] = s
            print(f"{name}: -F_x {s['fx']:.4g} N, {s['particles']} grains, {s['wall_seconds']:.0f} s", flush=True)
    for s in out.values():
        for ref_variant in ("banded", "fine"):
            ref = out.get(f"s{s['seed']}_{ref_variant}_{s['condition']}")
            if ref and ref is not s:
                for key in ("fx", "fx_past_2mm", "particles", "wall_seconds"):
                    s[f"{key}_change_vs_{ref_variant}"] = s[key] / ref[key] - 1.0
    means = seed_means(out)
    cut_runs.save(os.path.join(runs, "summary.json"), dict(sorted(out.items())))
    cut_runs.save(os.path.join(runs, "means.json"), means)
    for name, s in sorted(out.items()):
        change = "".join(f", {100 * s[f'fx_change_vs_{v}']:+.1f}% against {v}" for v in ("banded", "fine")
                         if f"fx_change_vs_{v}" in s)
        print(f"{name}: {s['particles']} grains, surface {1e3 * s['bed_surface']:.2f} mm, -F_x {s['fx']:.4g} N"
              f"{change}, wall {s['wall_seconds']:.0f} s")
    for condition, rows in sorted(means.items()):
        for variant, m in rows.items():
            line = (f"{condition}, {variant}: {m['seeds']} seeds, mean -F_x {m['fx']:.4g} N"
                    f" +- {m['fx_standard_error']:.2g} (standard error), spread {m['fx_min']:.4g}-{m['fx_max']:.4g}")
            for ref in ("banded", "fine"):
                if f"change_vs_{ref}" in m:
                    line += (f"; against {ref}: mean of the means {100 * m[f'change_vs_{ref}']:+.1f}%,"
                             f" paired {100 * m[f'paired_change_vs_{ref}']:+.1f}%"
                             f" +- {100 * m[f'paired_change_vs_{ref}_standard_error']:.1f}%")
            print(line)
    if failed:
        sys.exit(f"{len(failed)} of {len(jobs)} runs failed")


if __name__ == "__main__":
    main()
