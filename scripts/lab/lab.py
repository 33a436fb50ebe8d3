#!/usr/bin/env python3
"""Virtual lab: UCS, Brazilian, triaxial, angle-of-repose, interface and soil shear tests with kerf.

    lab.py ucs|brazilian MATERIAL.yaml --out DIR [--speed V] [--strain EPS] [--shift DX,DY]
    lab.py triaxial MATERIAL.yaml --confinement S3[,S3,...] --out DIR [--speed V] [--strain EPS]
    lab.py repose MATERIAL.yaml --out DIR
    lab.py shear MATERIAL.yaml --normal SN[,SN,...] --out DIR [--speed V] [--slip S]
                 [--plate steel|soil] [--layer-height H]

MATERIAL.yaml holds a `materials:` entry (the rock or sand, first key) and, for a rock, a
`bonds:` block; both are copied verbatim into the generated deck. The specimen is cut from a settled dense bed
(../shared/bench/bed_50k.csv beside the repository, or $KERF_SHARED/bench/, by default;
--shift moves the specimen in the bed, for the scatter over packings), loaded between two steel platens (plane
walls) under Cundall local damping, and the macro properties are computed from
series.csv (platen forces), checkpoints (lateral strain) and cracks.csv (failure pattern).
Each test writes DIR/curve.csv, DIR/curve.png and DIR/result.json.
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import time

import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
SHARED = os.environ.get("KERF_SHARED", os.path.join(os.path.dirname(REPO), "shared"))
DEFAULT_BED = os.path.join(SHARED, "bench", "bed_50k.csv")
DEFAULT_KERF = os.path.join(REPO, "build", "bin", "kerf")
STEEL = {"density": 7800, "youngs_modulus": 2.0e11, "poisson_ratio": 0.3,
         "restitution": 0.5, "friction": 0.3}
SERIES_ROWS = 400        # rows of series.csv wanted over a test
CHECKPOINTS = 40         # checkpoints wanted over a UCS test (lateral strain)
PARTICLE_RADIUS_MAX = 0.00055   # largest grain of the bed [m] (face layer thickness)

# Specimen sizes [m]: prism 10 x 10 x 20 mm, disc D 20 mm x 5 mm (axis y).
PRISM = {"width": 0.010, "height": 0.020}
DISC = {"diameter": 0.020, "thickness": 0.005}


# --------------------------------------------------------------------------- specimen
def load_bed(path):
    """The settled bed as an (n, 4) array x, y, z, radius."""
    return np.loadtxt(path, delimiter=",", skiprows=1)


def bed_centre(bed):
    """Centre of the bed's bounding box: specimens are cut there, far from its walls."""
    lo = (bed[:, :3] - bed[:, 3:4]).min(axis=0)
    hi = (bed[:, :3] + bed[:, 3:4]).max(axis=0)
    return 0.5 * (lo + hi)


def specimen_centre(bed, shift):
    """Where the specimen is cut: the bed centre moved by shift = (dx, dy)."""
    return bed_centre(bed) + np.array([shift[0], shift[1], 0.0])


def cut_prism(bed, width, height, shift=(0.0, 0.0), flat_sides=False):
    """Spheres lying wholly inside a square prism (axis z) at the specimen centre, ends
    flattened. flat_sides (triaxial: walls bear on the sides too): the sides are cut and
    flattened like the ends instead."""
    c = specimen_centre(bed, shift)
    r = bed[:, 3]
    side = 0.5 * width - (0.0 if flat_sides else r)
    keep = ((np.abs(bed[:, 0] - c[0]) <= side)
            & (np.abs(bed[:, 1] - c[1]) <= side)
            & (np.abs(bed[:, 2] - c[2]) <= 0.5 * height))
    spec = flatten_ends(bed[keep], c[2] - 0.5 * height, c[2] + 0.5 * height)
    if flat_sides:
        for axis in (0, 1):
            spec = flatten_ends(spec, c[axis] - 0.5 * width, c[axis] + 0.5 * width, axis=axis)
    return spec


def cut_disc(bed, diameter, thickness, shift=(0.0, 0.0)):
    """Spheres lying wholly inside a disc (axis y) at the specimen centre."""
    c = specimen_centre(bed, shift)
    r = bed[:, 3]
    rho = np.hypot(bed[:, 0] - c[0], bed[:, 2] - c[2])
    keep = (rho <= 0.5 * diameter - r) & (np.abs(bed[:, 1] - c[1]) <= 0.5 * thickness - r)
    flat = 0.5 * diameter - 0.5 * r.max()
    return flatten_ends(bed[keep], c[2] - flat, c[2] + flat)


def flatten_ends(spec, zlo, zhi, max_cut=0.6, axis=2):
    """Make the loaded faces z = zlo and z = zhi flat so the platens bear on a whole layer
    of grains, not on the one that sticks out most (a rough cut end loads a few grains
    and the test measures their contact, not the rock). A grain crossing a face by p
    shrinks by p/2 and moves p/2 inwards: it touches the face and keeps its far side (and
    so its bonds). Grains that would lose more than max_cut of their radius go. `axis`:
    the faces' normal (z: the ends)."""
    s = spec.copy()
    p_top = s[:, axis] + s[:, 3] - zhi
    p_bot = zlo - (s[:, axis] - s[:, 3])
    keep = (p_top <= max_cut * s[:, 3]) & (p_bot <= max_cut * s[:, 3])
    s = s[keep]
    p_top, p_bot = p_top[keep], p_bot[keep]
    top = p_top > 0
    s[top, 3] -= 0.5 * p_top[top]
    s[top, axis] -= 0.5 * p_top[top]
    bot = p_bot > 0
    s[bot, 3] -= 0.5 * p_bot[bot]
    s[bot, axis] += 0.5 * p_bot[bot]
    return s


def save_specimen(spec, path):
    """Write the specimen as kerf's particle CSV (x,y,z,radius)."""
    np.savetxt(path, spec, delimiter=",", header="x,y,z,radius", comments="", fmt="%.12g")


def z_extent(spec):
    """Lowest and highest particle surface along z: where the platens touch."""
    return float((spec[:, 2] - spec[:, 3]).min()), float((spec[:, 2] + spec[:, 3]).max())


# --------------------------------------------------------------------------- deck / run
def load_material(path):
    """(rock name, materials dict, bonds dict) of a material file; a granular material
    (sand) has no bonds: block and gets {"model": "none"}."""
    with open(path) as f:
        doc = yaml.safe_load(f)
    mats = doc["materials"]
    rock = next(iter(mats))
    return rock, mats, doc.get("bonds", {"model": "none"})


def bonded(bonds):
    return bonds.get("model", "none") != "none"


def make_deck(rock, mats, bonds, spec_file, spec, speed, steps, series_interval,
              checkpoint_interval):
    """A deck: the specimen between a fixed bottom and a moving top platen, no gravity."""
    zlo, zhi = z_extent(spec)
    lo = (spec[:, :3] - spec[:, 3:4]).min(axis=0) - 0.003
    hi = (spec[:, :3] + spec[:, 3:4]).max(axis=0) + 0.003
    materials = dict(mats)
    materials.setdefault("steel", STEEL)
    return {
        "name": "lab",
        "domain": {"lo": lo.tolist(), "hi": hi.tolist()},
        "gravity": [0, 0, 0],
        "time": {"steps": int(steps), "local_damping": 0.7},
        "materials": materials,
        "particles": {"source": "file", "file": os.path.abspath(spec_file), "material": rock},
        "bonds": bonds,
        "walls": [
            {"type": "plane", "name": "bottom", "point": [0, 0, zlo], "normal": [0, 0, 1],
             "material": "steel"},
            {"type": "plane", "name": "top", "point": [0, 0, zhi], "normal": [0, 0, -1],
             "material": "steel", "velocity": [0, 0, -speed]},
        ],
        "output": {"series_interval": int(series_interval),
                   "checkpoint_interval": int(checkpoint_interval),
                   "checkpoint_keep": 100000, "progress_seconds": 0},
        # Brittle failure flings fragments off fast, and the end grains press deep into
        # the platens near the peak: physics of the test, not a blow-up.
        "guards": {"max_speed": 500.0, "max_overlap": 0.3},
    }


def write_yaml(doc, path):
    with open(path, "w") as f:
        yaml.safe_dump(doc, f, sort_keys=False)


KERF_GUARD_STOP = 3  # kerf's exit code when a guard stopped the run (doc/running.md)


def run_kerf(kerf, deck_path, out, restart=False):
    """Run kerf quietly into a fresh folder (old checkpoints would mix into the analysis),
    or with restart=True continue the run in `out` from its latest checkpoint.
    A guard stop (crushed grains past the peak) keeps what was written up to it: the
    analysis then checks that the peak came before the stop. Any other failure stops
    the lab with kerf's message."""
    cmd = [kerf, "run", deck_path, "--out", out, "-q"]
    if restart:
        cmd += ["--restart", "auto"]
    else:
        shutil.rmtree(out, ignore_errors=True)
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode == KERF_GUARD_STOP and os.path.exists(os.path.join(out, "series.csv")):
        print("warning: kerf stopped on a guard; analysing the run up to it:\n" + res.stderr.strip().splitlines()[-1])
    elif res.returncode != 0:
        sys.exit(f"kerf failed ({res.returncode}):\n{res.stdout}\n{res.stderr}")
    return res.stdout


def probe_dt(kerf, deck, work):
    """kerf's automatic time step for this deck (bond stiffness included): one step."""
    probe = json.loads(json.dumps(deck))
    probe["time"]["steps"] = 1
    probe["output"]["checkpoint_interval"] = 0
    path = os.path.join(work, "probe.yaml")
    write_yaml(probe, path)
    out = os.path.join(work, "probe")
    run_kerf(kerf, path, out)
    with open(os.path.join(out, "run.json")) as f:
        return json.load(f)["model"]["dt"]


def run_test(kerf, deck, work, travel, speed, checkpoints):
    """Size the run (steps for the platen travel), run it, return its output folder."""
    dt = probe_dt(kerf, deck, work)
    steps = int(math.ceil(travel / speed / dt))
    deck["time"]["steps"] = steps
    deck["output"]["series_interval"] = max(1, steps // SERIES_ROWS)
    deck["output"]["checkpoint_interval"] = max(1, steps // checkpoints) if checkpoints else 0
    path = os.path.join(work, "deck.yaml")
    write_yaml(deck, path)
    out = os.path.join(work, "run")
    t0 = time.time()
    run_kerf(kerf, path, out)
    return out, steps, dt, time.time() - t0


# --------------------------------------------------------------------------- analysis
def read_series(out):
    """series.csv as a dict of column arrays."""
    data = np.genfromtxt(os.path.join(out, "series.csv"), delimiter=",", names=True)
    return {k: data[k] for k in data.dtype.names}


def platen_force(series):
    """Axial load: mean of the forces the particles put on the two platens [N] (>= 0)."""
    return 0.5 * (series["top_fz"] - series["bottom_fz"])


def at_fraction_of_peak(x, y, frac):
    """Interpolated x where y first reaches frac * max(y) on the way to the peak."""
    ipk = int(np.argmax(y))
    target = frac * y[ipk]
    i = int(np.argmax(y[:ipk + 1] >= target))
    if i == 0:
        return float(x[0])
    return float(np.interp(target, [y[i - 1], y[i]], [x[i - 1], x[i]]))


def slope_at(x, y, x0, half_width):
    """Least-squares slope of y(x) on [x0 - hw, x0 + hw] (tangent, robust to noise)."""
    m = (x >= x0 - half_width) & (x <= x0 + half_width)
    if m.sum() < 3:
        return float("nan")
    return float(np.polyfit(x[m], y[m], 1)[0])


def crack_pattern(out, band=None):
    """Fractions of tension/shear cracks; with band=(lo, hi) in x, the fraction inside it."""
    path = os.path.join(out, "cracks.csv")
    res = {"cracks": 0, "tension_fraction": float("nan"), "shear_fraction": float("nan")}
    if not os.path.exists(path) or os.path.getsize(path) == 0:
        return res
    c = np.genfromtxt(path, delimiter=",", names=True)
    c = np.atleast_1d(c)
    n = len(c)
    res["cracks"] = int(n)
    if n == 0:
        return res
    res["tension_fraction"] = float(np.mean(c["mode"] == 1))
    res["shear_fraction"] = float(np.mean(c["mode"] == 2))
    if band is not None:
        res["central_band_fraction"] = float(np.mean((c["x"] >= band[0]) & (c["x"] <= band[1])))
    return res


def read_checkpoint(path):
    """(step, positions ordered by gid) of a checkpoint (kerf reorders particles)."""
    import h5py
    with h5py.File(path, "r") as f:
        gid = f["/particles/gid"][:]
        x = f["/particles/x"][:]
        step = int(f.attrs["step"])
    return step, x[np.argsort(gid)]


def gauge_series(out, height):
    """Strain gauges on the specimen from the checkpoints, relative to the first one:
    (steps, axial strain, lateral strain). The platen travel overstates the strain (the
    grain-platen contacts and the end layers are soft), so, as in a lab, strain is measured
    on the specimen: axial between the grain layers at +-height/4, lateral from the mean x-
    and y-extent of the grains on the side faces (within one diameter of them) in the
    central half of the height. Compression axial and expansion lateral are positive."""
    import glob
    files = sorted(glob.glob(os.path.join(out, "checkpoint", "ckpt_*.h5")))
    if len(files) < 3:
        return None
    _, x0 = read_checkpoint(files[0])
    d = 2 * PARTICLE_RADIUS_MAX
    zc = x0[:, 2].mean()
    mid = np.abs(x0[:, 2] - zc) <= 0.25 * height
    upper = np.abs(x0[:, 2] - zc - 0.25 * height) <= d
    lower = np.abs(x0[:, 2] - zc + 0.25 * height) <= d
    faces = [(ax, mid & (x0[:, ax] <= x0[:, ax].min() + d), mid & (x0[:, ax] >= x0[:, ax].max() - d))
             for ax in (0, 1)]

    def lengths(x):
        lat = [x[h, ax].mean() - x[l, ax].mean() for ax, l, h in faces]
        return x[upper, 2].mean() - x[lower, 2].mean(), lat

    ax0, lat0 = lengths(x0)
    steps, eps_ax, eps_lat = [], [], []
    for path in files:
        step, x = read_checkpoint(path)
        if len(x) != len(x0):
            break                    # a grain left the domain: stop the gauges there
        ax, lat = lengths(x)
        steps.append(step)
        eps_ax.append(-(ax - ax0) / ax0)
        eps_lat.append(float(np.mean([(w - v) / v for w, v in zip(lat, lat0)])))
    return np.array(steps), np.array(eps_ax), np.array(eps_lat)


def figure(ncols=1, figsize=(6, 4)):
    """A figure (matplotlib, no display) with ncols axes side by side."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt.subplots(1, ncols, figsize=figsize)


def save_figure(fig, axs, path, legend=True):
    """A grid (and a legend) on every axis, then the PNG; closes the figure."""
    import matplotlib.pyplot as plt
    for a in np.atleast_1d(axs):
        a.grid(True, alpha=0.3)
        if legend:
            a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_curve(path, strain, stress, title, gauges=None, gauge_stress=None):
    """Stress-strain plot: against platen travel, and against the gauges when known."""
    fig, ax = figure()
    ax.plot(strain * 1e3, stress / 1e6, "k-", label="platen travel")
    if gauges is not None:
        ax.plot(gauges[0] * 1e3, gauge_stress / 1e6, "r-", label="axial gauge")
        ax.plot(-gauges[1] * 1e3, gauge_stress / 1e6, "b-", label="lateral gauge")
    ax.set_xlabel("strain [1e-3] (lateral: extension negative)")
    ax.set_ylabel("stress [MPa]")
    ax.set_title(title)
    save_figure(fig, ax, path)


def save_curve(path, cols, names):
    np.savetxt(path, np.column_stack(cols), delimiter=",", header=",".join(names), comments="")


# --------------------------------------------------------------------------- tests
def ucs_test(args, rock, mats, bonds, bed):
    """Unconfined compression of a 10 x 10 x 20 mm prism: UCS, E, nu, crack pattern."""
    spec = cut_prism(bed, PRISM["width"], PRISM["height"], args.shift)
    spec_file = os.path.join(args.out, "specimen.csv")
    save_specimen(spec, spec_file)
    zlo, zhi = z_extent(spec)
    length = zhi - zlo
    area = PRISM["width"] ** 2
    deck = make_deck(rock, mats, bonds, spec_file, spec, args.speed, 1, 1, 0)
    out, steps, dt, wall = run_test(args.kerf, deck, args.out, args.strain * length, args.speed,
                                    CHECKPOINTS)
    s = read_series(out)
    strain = args.speed * s["time"] / length
    stress = platen_force(s) / area
    ipk = int(np.argmax(stress))
    ucs = float(stress[ipk])
    gauges = gauge_series(out, length)
    E, nu = elastic_from_gauges(gauges, dt, s["time"], stress) if gauges else (float("nan"),) * 2
    res = {"test": "ucs", "UCS": ucs, "E": E, "nu": nu, "peak_strain_platen": float(strain[ipk]),
           "E_platen": slope_at(strain, stress, at_fraction_of_peak(strain, stress, 0.5),
                                0.1 * strain[ipk]),
           "peak_reached": bool(ipk < len(stress) - 5), "particles": int(len(spec)),
           "length": length, "area": area, "speed": args.speed, "steps": steps, "dt": dt,
           "wall_seconds": wall, "bonds": int(s["bonds"][0]),
           "damage_final": float(s["damage"][-1])}
    res.update(crack_pattern(out))
    cols, names = [strain, stress], ["strain_platen", "stress"]
    lat_plot = None
    if gauges:
        t_g = gauges[0] * dt
        inside = s["time"] <= t_g[-1]
        for col, name in ((gauges[1], "strain_axial_gauge"), (gauges[2], "strain_lateral_gauge")):
            cols.append(np.where(inside, np.interp(s["time"], t_g, col), np.nan))
            names.append(name)
        lat_plot = (cols[2], cols[3])
    save_curve(os.path.join(args.out, "curve.csv"), cols, names)
    plot_curve(os.path.join(args.out, "curve.png"), strain, stress,
               f"UCS {ucs/1e6:.2f} MPa, E {E/1e9:.2f} GPa, nu {nu:.3f}", lat_plot, stress)
    return res


def elastic_from_gauges(gauges, dt, time, stress):
    """E (tangent slope of stress vs gauge axial strain around 50% of peak) and nu (secant
    -d lateral / d axial from the first checkpoint to 50% of peak). Stress is the series
    value at each checkpoint's time."""
    steps, eps_ax, eps_lat = gauges
    sig = np.interp(steps * dt, time, stress)
    ipk = int(np.argmax(sig))
    if ipk < 4:
        return float("nan"), float("nan")
    e50 = at_fraction_of_peak(eps_ax[:ipk + 1], sig[:ipk + 1], 0.5)
    E = slope_at(eps_ax[:ipk + 1], sig[:ipk + 1], e50, 0.25 * eps_ax[ipk])
    lat50 = float(np.interp(e50, eps_ax[:ipk + 1], eps_lat[:ipk + 1]))
    nu = lat50 / e50 if e50 > 0 else float("nan")
    return E, nu


def brazilian_test(args, rock, mats, bonds, bed):
    """Diametral compression of a D 20 x 5 mm disc: BTS = 2 F / (pi D t), crack pattern."""
    D, th = DISC["diameter"], DISC["thickness"]
    spec = cut_disc(bed, D, th, args.shift)
    spec_file = os.path.join(args.out, "specimen.csv")
    save_specimen(spec, spec_file)
    zlo, zhi = z_extent(spec)
    deck = make_deck(rock, mats, bonds, spec_file, spec, args.speed, 1, 1, 0)
    out, steps, dt, wall = run_test(args.kerf, deck, args.out, args.strain * D, args.speed, 0)
    s = read_series(out)
    strain = args.speed * s["time"] / D
    force = platen_force(s)
    stress = 2 * force / (math.pi * D * th)
    ipk = int(np.argmax(stress))
    bts = float(stress[ipk])
    cx = specimen_centre(bed, args.shift)[0]
    res = {"test": "brazilian", "BTS": bts, "peak_force": float(force[ipk]),
           "peak_strain": float(strain[ipk]), "peak_reached": bool(ipk < len(stress) - 5),
           "particles": int(len(spec)), "diameter": D, "thickness": th, "speed": args.speed,
           "steps": steps, "dt": dt, "wall_seconds": wall, "bonds": int(s["bonds"][0]),
           "damage_final": float(s["damage"][-1])}
    res.update(crack_pattern(out, band=(cx - D / 6, cx + D / 6)))
    save_curve(os.path.join(args.out, "curve.csv"), [strain, stress], ["strain", "stress"])
    plot_curve(os.path.join(args.out, "curve.png"), strain, stress,
               f"Brazilian: BTS {bts/1e6:.2f} MPa")
    return res


def report(res):
    """One line per macro property (SI), then the failure pattern."""
    fmt = {"UCS": ("UCS", 1e6, "MPa"), "BTS": ("BTS", 1e6, "MPa"), "E": ("E", 1e9, "GPa"),
           "nu": ("nu", 1, "")}
    for k, (label, scale, unit) in fmt.items():
        if k in res:
            print(f"{label:4s} = {res[k] / scale:.4g} {unit}")
    line = (f"cracks {res['cracks']}: tension {res['tension_fraction']:.2f}, "
            f"shear {res['shear_fraction']:.2f}")
    if "central_band_fraction" in res:
        line += f", in the central third band {res['central_band_fraction']:.2f}"
    print(line)
    if not res["peak_reached"]:
        print("warning: the stress peak is at the end of the run: raise --strain")
    print(f"run: {res['steps']} steps, {res['wall_seconds']:.1f} s wall, speed {res['speed']} m/s")


def parse_args(argv=None):
    import shear  # imports lab itself: only once lab is loaded
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("test", choices=["ucs", "brazilian", "triaxial", "repose", "shear"])
    p.add_argument("material", help="YAML with materials: (rock or sand first) and, for rock, bonds:")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--speed", type=float, default=0.05, help="top platen speed (shear: the plate's) [m/s]")
    p.add_argument("--strain", type=float, default=None,
                   help="platen travel / specimen size (default 0.004 ucs, 0.003 brazilian; triaxial "
                        "0.012 rock, 0.06 sand)")
    p.add_argument("--confinement", default=None,
                   help="triaxial: confining stresses sigma3 [Pa], comma-separated (2+ for phi and c)")
    p.add_argument("--normal", default=None,
                   help="shear: normal stresses on the plate [Pa], comma-separated (2+ for adhesion and delta)")
    p.add_argument("--slip", type=float, default=0.002, help="shear: plate travel [m]")
    p.add_argument("--interface-friction", type=float, default=shear.INTERFACE_FRICTION,
                   help=f"shear: friction coefficient of the plate (steel; default {shear.INTERFACE_FRICTION:g} = "
                        "tan 20 deg)")
    p.add_argument("--plate", choices=["steel", "soil"], default="steel",
                   help="shear: the bottom plate is steel (interface shear) or grips like the platen (the "
                        "layer shears within itself)")
    p.add_argument("--layer-height", type=float, default=None,
                   help="shear: the layer's thickness [m] (default 0.006)")
    p.add_argument("--bed", default=DEFAULT_BED, help="settled bed CSV to cut the specimen from")
    p.add_argument("--kerf", default=os.environ.get("KERF", DEFAULT_KERF))
    p.add_argument("--shift", default="0,0",
                   help="dx,dy [m] of the specimen centre from the bed centre (another packing)")
    a = p.parse_args(argv)
    try:
        a.shift = tuple(float(v) for v in a.shift.split(","))
        if len(a.shift) != 2:
            raise ValueError
    except ValueError:
        p.error(f"--shift: '{a.shift}' is not two numbers dx,dy [m]")

    def stresses(option, text, what, example):
        try:
            values = [float(v) for v in (text or "").split(",") if v.strip()]
        except ValueError:
            p.error(f"--{option}: '{text}' is not a list of stresses [Pa] (e.g. {example})")
        if not values or any(not v > 0 for v in values):
            p.error(f"--{option}: give one or more {what} stresses > 0 [Pa] (e.g. {example})")
        return values
    for option, test, what, example in (("confinement", "triaxial", "confining", "2e6,5e6"),
                                        ("normal", "shear", "normal", "5e3,20e3")):
        if a.test == test:
            setattr(a, option, stresses(option, getattr(a, option), what, example))
        elif getattr(a, option) is not None:
            p.error(f"--{option} is for the {test} test, not {a.test}")
    if a.test == "shear":
        if not a.slip > 0:
            p.error(f"--slip: {a.slip:g} m; must be > 0 (e.g. 0.002)")
        if not a.interface_friction >= 0:
            p.error(f"--interface-friction: {a.interface_friction:g}; must be >= 0")
        if a.layer_height is None:
            a.layer_height = shear.LAYER["height"]
        if not 0.002 <= a.layer_height <= 0.03:
            p.error(f"--layer-height: {a.layer_height:g} m; must be between 0.002 and 0.03 m")
    elif a.layer_height is not None or a.plate != "steel":
        p.error(f"--layer-height and --plate are for the shear test, not {a.test}")
    if a.strain is None and a.test in ("ucs", "brazilian"):
        a.strain = 0.004 if a.test == "ucs" else 0.003
    return a


def main(argv=None):
    args = parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    rock, mats, bonds = load_material(args.material)
    if args.test in ("ucs", "brazilian") and not bonded(bonds):
        sys.exit(f"{args.material}: {args.test} needs a bonded rock (a bonds: block with a model); "
                 "for a granular material use triaxial or repose")
    bed = load_bed(args.bed)
    if args.test == "triaxial":
        import triaxial
        if args.strain is None:
            args.strain = 0.012 if bonded(bonds) else 0.06
        res = triaxial.triaxial_test(args, rock, mats, bonds, bed)
        reporter = triaxial.report
    elif args.test == "shear":
        import shear
        res = shear.shear_test(args, rock, mats, bonds, bed)
        reporter = shear.report
    elif args.test == "repose":
        import repose
        res = repose.repose_test(args, rock, mats, bonds, bed)
        reporter = repose.report
    else:
        test = ucs_test if args.test == "ucs" else brazilian_test
        res = test(args, rock, mats, bonds, bed)
        reporter = report
    res["material"] = os.path.abspath(args.material)
    with open(os.path.join(args.out, "result.json"), "w") as f:
        json.dump(res, f, indent=2)
    reporter(res)
    return res


if __name__ == "__main__":
    main()
