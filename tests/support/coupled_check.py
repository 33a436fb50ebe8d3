#!/usr/bin/env python3
"""Checks of the coupled (pore-water) runs against their analytical results.

coupled_check.py buoyancy OUT DENSITY_SOLID DENSITY_WATER
    the floor force at rest equals the grains' weight less rho_w g V, within 1%.
coupled_check.py settling OUT DIAMETER DENSITY_SOLID
    a lone grain reaches the Di Felice (n = 1, Dallavalle) terminal velocity within 2%.
coupled_check.py piston OUT_SHALLOW OUT_DEEP AREA VAPOUR
    the water force on the plate is (p_top - p_v) x area at both depths within 1%, and
    the two scale with p_top - p_v.
coupled_check.py compression OUT BETA SPEED LENGTH
    a plate pushed at SPEED into a closed water column of LENGTH: the pressure rise is
    ln(V0 / V) / BETA within 5% at the end, and every coupling step's increment is
    within 10% of the ideal one (no jump as the plate's face crosses a cell face).
coupled_check.py open_water OUT BOUND
    the mean |water force| on a blade in open water over the second half of the run is
    below BOUND [N] (mu v L A / kappa_max, the Darcy drag scale of open water).
coupled_check.py ranks OUT_A OUT_B
    the pore pressure of two runs agrees within 1e-8 relative (and its excess over still
    water within 1e-6 relative).
coupled_check.py decays OUT [FACTOR] | grows OUT
    the kinetic energy at the end is below FACTOR (default 1e-3) of the start / above
    the start.
"""
import csv
import math
import sys

import h5py
import numpy as np

G = 9.81


def rows(out):
    with open(f"{out}/series.csv") as f:
        return list(csv.DictReader(f))


def last_checkpoint(out):
    import glob
    return sorted(glob.glob(f"{out}/checkpoint/ckpt_*.h5"))[-1]


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def check(ok, msg):
    print(("ok:   " if ok else "FAIL: ") + msg)
    if not ok:
        sys.exit(1)


def buoyancy(out, rho_s, rho_w):
    with h5py.File(last_checkpoint(out)) as f:
        volume = float(np.sum(4.0 / 3.0 * math.pi * f["particles/radius"][:] ** 3))
    expected = -(float(rho_s) - float(rho_w)) * G * volume
    got = float(rows(out)[-1]["floor_fz"])
    check(abs(got / expected - 1) < 0.01,
          f"floor force {got:.6g} N, submerged weight {expected:.6g} N (error {abs(got / expected - 1):.2e})")


def terminal_dallavalle(d, rho_s, rho_w=1000.0, mu=1e-3):
    weight = (rho_s - rho_w) * G * math.pi * d ** 3 / 6
    lo, hi = 1e-9, 10.0
    for _ in range(200):
        v = 0.5 * (lo + hi)
        re = rho_w * v * d / mu
        cd = (0.63 + 4.8 / math.sqrt(re)) ** 2
        (lo, hi) = (v, hi) if 0.5 * cd * rho_w * math.pi * d * d / 4 * v * v < weight else (lo, v)
    return lo


def settling(out, d, rho_s):
    d, rho_s = float(d), float(rho_s)
    mass = rho_s * math.pi * d ** 3 / 6
    speeds = [math.sqrt(2 * float(r["kinetic_energy"]) / mass) for r in rows(out)]
    ref = terminal_dallavalle(d, rho_s)
    got = speeds[-1]
    check(abs(got / ref - 1) < 0.02,
          f"terminal velocity {got * 1e3:.4f} mm/s, Di Felice/Dallavalle {ref * 1e3:.4f} mm/s "
          f"(error {abs(got / ref - 1):.2e})")
    check(abs(speeds[-1] - speeds[-10]) < 1e-3 * ref, "the speed has levelled off")


def plate_force(out):
    r = rows(out)[-1]
    # Pressure above the plate: still water at the probe height is its own excess zero;
    # the grid's top pressure plus the head down to the plate.
    return float(r["plate_water_fz"]), float(r["pore_p_min"]), r


def piston(shallow, deep, area, vapour):
    area, vapour = float(area), float(vapour)
    forces = []
    for out in (shallow, deep):
        with open(f"{out}/run.json") as f:
            import json
            j = json.load(f)
        top = j["model"]["fluid"]["ambient_pressure_top"]
        z_top = j["deck"]["domain"]["hi"][2]
        plate_z = j["deck"]["tools"][0]["edge"][2] + j["deck"]["tools"][0]["velocity"][2] * j["run"]["final_time"]
        thickness = j["deck"]["tools"][0]["thickness"]
        p_above = top + 1000.0 * G * (z_top - plate_z - thickness)
        fz, p_min, _ = plate_force(out)
        expected = -(p_above - vapour) * area
        check(abs(p_min - vapour) < 1e-6 * vapour, f"{out}: the pressure under the plate clamps at {p_min:.6g} Pa")
        check(abs(fz / expected - 1) < 0.01,
              f"{out}: plate water force {fz:.6g} N, (p_above - p_v) A = {expected:.6g} N "
              f"(error {abs(fz / expected - 1):.2e})")
        forces.append((fz, p_above - vapour))
    ratio, ref = forces[1][0] / forces[0][0], forces[1][1] / forces[0][1]
    check(abs(ratio / ref - 1) < 0.01, f"deep/shallow force {ratio:.5f}, (p0 - p_v) ratio {ref:.5f}")


def compression(out, beta, speed, length):
    beta, speed, length = float(beta), float(speed), float(length)
    r = rows(out)
    # The pressure of the column (the plate's own sealed cells keep the still pressure).
    t = [float(x["time"]) for x in r]
    p = [float(x["pore_p_max"]) for x in r]
    ideal = [math.log(length / (length - speed * ti)) / beta for ti in t]
    rise = p[-1] - p[0]
    check(abs(rise / ideal[-1] - 1) < 0.05,
          f"pressure rise {rise:.6g} Pa, ln(V0/V)/beta {ideal[-1]:.6g} Pa (error {rise / ideal[-1] - 1:+.3f})")
    ratios = [(p[k + 1] - p[k]) / (ideal[k + 1] - ideal[k]) for k in range(1, len(p) - 1)]
    check(max(abs(x - 1) for x in ratios) < 0.10,
          f"step increments {min(ratios):.4f} to {max(ratios):.4f} of the ideal ones over {len(ratios)} exchanges")


def open_water(out, bound):
    bound = float(bound)
    fx = [float(x["blade_water_fx"]) for x in rows(out)]
    half = fx[len(fx) // 2:]
    mean_abs = sum(abs(x) for x in half) / len(half)
    check(mean_abs < bound, f"mean |water force| {mean_abs:.3e} N below the open-water Darcy scale {bound:.3e} N "
          f"(largest {max(abs(x) for x in fx):.3e} N)")


def ranks(a, b):
    with h5py.File(last_checkpoint(a)) as fa, h5py.File(last_checkpoint(b)) as fb:
        pa, pb = fa["grid/pressure"][:], fb["grid/pressure"][:]
        step = int(fa.attrs["step"]) if "step" in fa.attrs else -1
    if pa.shape != pb.shape:
        fail(f"grid shapes differ: {pa.shape} vs {pb.shape}")
    rel = float(np.max(np.abs(pa - pb) / np.abs(pa)))
    excess = pa - np.mean(pa)
    scale = float(np.max(np.abs(excess))) or 1.0
    rel_excess = float(np.max(np.abs(pa - pb))) / scale
    check(rel < 1e-8, f"pressure of {a} and {b} agrees to {rel:.2e} relative (step {step})")
    check(rel_excess < 1e-6, f"and to {rel_excess:.2e} of its variation over the grid")


def kinetic(out):
    r = rows(out)
    return float(r[0]["kinetic_energy"]), float(r[-1]["kinetic_energy"])


def main():
    what, args = sys.argv[1], sys.argv[2:]
    if what == "buoyancy":
        buoyancy(*args)
    elif what == "settling":
        settling(*args)
    elif what == "piston":
        piston(*args)
    elif what == "ranks":
        ranks(*args)
    elif what == "compression":
        compression(*args)
    elif what == "open_water":
        open_water(*args)
    elif what == "decays":
        first, last = kinetic(args[0])
        factor = float(args[1]) if len(args) > 1 else 1e-3
        check(last < factor * first, f"kinetic energy {first:.3e} -> {last:.3e} J decays below {factor:g} of it")
    elif what == "grows":
        first, last = kinetic(args[0])
        check(last > first, f"kinetic energy {first:.3e} -> {last:.3e} J grows")
    else:
        fail(f"unknown check {what}")


if __name__ == "__main__":
    main()
