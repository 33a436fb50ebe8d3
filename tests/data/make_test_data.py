#!/usr/bin/env python3
"""Writes the particle files of the MPI and regression tests (deterministic; only the
standard library). Run from anywhere: python3 tests/data/make_test_data.py

gas_2k.csv   2000 spheres (r 0.5-0.6 mm) with random velocities in a 30 mm cube, for
             the decomposition-invariance and restart tests.
bed30_6k.csv 6000 spheres filling the bottom 30% of a 40 x 40 x 100 mm box, for the
             load-balance test.
stack_600.csv  a simple cubic stack of 10 x 10 x 6 spheres (r 1 mm) standing on the floor
             of a 20 x 20 mm periodic column, for the buoyancy and cavitation tests.
lattice_4k.csv 16^3 spheres (r 0.5 mm) on a simple cubic lattice 1% apart (porosity 0.49,
             no contacts) with small random velocities, for the coupling-stability test.
one_sphere.csv a 0.5 mm sphere near the top of a 20 x 20 x 100 mm column (settling).
loose_lattice_512.csv 8^3 spheres (r 1 mm) on a lattice 2.4 mm apart, jittered across by up
             to 0.1 mm, in a 19.2 mm periodic column, for the test that a packed bed's
             coupling limit is followed through the run.
"""
import math
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))


def place(n, lo, hi, rmin, rmax, rng, gap=1.02):
    cell = 2 * rmax * gap
    grid = {}
    out = []
    tries = 0
    while len(out) < n:
        tries += 1
        if tries > 500 * n:
            raise SystemExit(f"could not place {n} spheres")
        r = rng.uniform(rmin, rmax)
        x = [rng.uniform(lo[d] + r, hi[d] - r) for d in range(3)]
        c = tuple(int(math.floor((x[d] - lo[d]) / cell)) for d in range(3))
        ok = True
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    for j in grid.get((c[0] + dx, c[1] + dy, c[2] + dz), ()):
                        o = out[j]
                        if sum((o[0][d] - x[d]) ** 2 for d in range(3)) < ((r + o[1]) * gap) ** 2:
                            ok = False
                            break
                    if not ok:
                        break
                if not ok:
                    break
            if not ok:
                break
        if ok:
            grid.setdefault(c, []).append(len(out))
            out.append((x, r))
    return out


def write(name, spheres, velocities=None):
    with open(os.path.join(HERE, name), "w") as f:
        f.write("x,y,z,radius" + (",vx,vy,vz" if velocities else "") + "\n")
        for k, (x, r) in enumerate(spheres):
            row = [f"{x[0]:.17g}", f"{x[1]:.17g}", f"{x[2]:.17g}", f"{r:.17g}"]
            if velocities:
                row += [f"{v:.17g}" for v in velocities[k]]
            f.write(",".join(row) + "\n")


def main():
    rng = random.Random(2026)
    gas = place(2000, (0, 0, 0), (0.03, 0.03, 0.02), 0.5e-3, 0.6e-3, rng)
    vel = [[rng.uniform(-0.5, 0.5) for _ in range(3)] for _ in gas]
    write("gas_2k.csv", gas, vel)
    bed = place(6000, (0, 0, 0), (0.04, 0.04, 0.03), 0.5e-3, 0.6e-3, rng)
    write("bed30_6k.csv", bed)
    r = 1e-3
    stack = [([(i + 0.5) * 2 * r, (j + 0.5) * 2 * r, r * 0.9995 + k * 2 * r * 0.9995], r)
             for k in range(6) for j in range(10) for i in range(10)]
    write("stack_600.csv", stack)
    r, a = 0.5e-3, 1.01e-3
    lattice = [([(i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a], r)
               for k in range(16) for j in range(16) for i in range(16)]
    write("lattice_4k.csv", lattice, [[rng.gauss(0.0, 0.01) for _ in range(3)] for _ in lattice])
    write("one_sphere.csv", [([0.01, 0.01, 0.09], 0.25e-3)], [[0.0, 0.0, 0.0]])
    r, a = 1e-3, 2.4e-3
    loose = [([(i + 0.5) * a + rng.uniform(-1e-4, 1e-4), (j + 0.5) * a + rng.uniform(-1e-4, 1e-4),
               (k + 0.5) * a], r) for k in range(8) for j in range(8) for i in range(8)]
    write("loose_lattice_512.csv", loose)


if __name__ == "__main__":
    main()
