"""Miedema's 2D equilibrium of the cut layer (../shared/PHYSICS.md section 4).

The layer of thickness h_i slides up a blade of angle alpha (blade face length l_b,
height h_b = l_b sin alpha) along a straight shear plane at angle beta. The grain force
on the blade K2 follows from the equilibrium of the layer:

  K2 = [W2 sin(a+b+phi) + W1 sin(phi) + G sin(b+phi) + I cos(phi) + C cos(phi)
        - A cos(a+b+phi)] / sin(a+b+phi+delta)
  F_h = -W2 sin(a) + K2 sin(a+delta) + A cos(a)
  F_v = -W2 cos(a) + K2 cos(a+delta) - A sin(a)

and beta is the one that minimises F_h. W1 and W2 are the pore under-pressure forces on
the shear plane and the blade, G the weight of the layer, I its inertia, C the cohesion
on the shear plane and A the adhesion on the blade. Forces are per the width w given.
"""
import math

RHO_W = 1025.0  # sea water, kg/m^3 (kerf's default fluid.density)
G = 9.81


def _betas():
    return [math.radians(0.5 + 0.1 * k) for k in range(895)]


def equilibrium(alpha, phi, delta, beta, *, W1=0.0, W2=0.0, Gw=0.0, I=0.0, C=0.0, A=0.0):
    a, p, d, b = alpha, phi, delta, beta
    den = math.sin(a + b + p + d)
    k2 = (W2 * math.sin(a + b + p) + W1 * math.sin(p) + Gw * math.sin(b + p) + I * math.cos(p)
          + C * math.cos(p) - A * math.cos(a + b + p)) / den
    fh = -W2 * math.sin(a) + k2 * math.sin(a + d) + A * math.cos(a)
    fv = -W2 * math.cos(a) + k2 * math.cos(a + d) - A * math.sin(a)
    return fh, fv


def minimise(forces_at_beta):
    """The (F_h, F_v, beta) of the beta in (0.5, 90) deg giving the least positive F_h."""
    best = None
    for b in _betas():
        fh, fv = forces_at_beta(b)
        if fh > 0 and (best is None or fh < best[0]):
            best = (fh, fv, b)
    if best is None:
        raise ValueError("no shear angle gives a positive cutting force")
    return best


def dry(alpha_deg, phi_deg, delta_deg, h_i, w, rho_b, v=0.0, h_soil=None, rho_inertia=None):
    """Dry sand: weight and inertia of the layer (no pore pressure). h_soil: the height of
    soil standing against the blade (default h_i, the bare cut layer). rho_inertia: the
    bulk density the inertia takes (default rho_b; a submerged layer weighs its buoyant
    rho_b but is accelerated with its whole mass)."""
    a, p, d = (math.radians(x) for x in (alpha_deg, phi_deg, delta_deg))
    h = h_i if h_soil is None else h_soil

    def at(b):
        gw = rho_b * G * w * h * h * (1.0 / math.tan(a) + 1.0 / math.tan(b)) / 2.0
        inertia = (rho_b if rho_inertia is None else rho_inertia) * v * v * h_i * w * math.sin(a) / math.sin(a + b)
        return equilibrium(a, p, d, b, Gw=gw, I=inertia)

    return minimise(at)


def cavitating(alpha_deg, phi_deg, delta_deg, h_i, h_b, w, water_depth):
    """Fully cavitating: the pore pressure on the shear plane and the blade is at the
    vapour pressure, an under-pressure of rho_w g (z + 10) (Miedema). Returns
    (F_h, F_v, beta, d1) with d1 = F_h / (rho_w g (z + 10) h_i w)."""
    a, p, d = (math.radians(x) for x in (alpha_deg, phi_deg, delta_deg))
    head = RHO_W * G * (water_depth + 10.0)

    def at(b):
        return equilibrium(a, p, d, b, W1=head * h_i * w / math.sin(b), W2=head * h_b * w / math.sin(a))

    fh, fv, b = minimise(at)
    return fh, fv, b, fh / (head * h_i * w)


def cohesive(alpha_deg, phi_deg, delta_deg, h_i, h_b, w, c, a=0.0, rho_b=0.0):
    """A c-phi layer (clay with internal friction): cohesion C = c h_i w / sin(beta) on the
    shear plane, adhesion A = a h_b w / sin(alpha) on the blade, the layer's weight if
    rho_b is given; no pore pressure, no inertia. Returns (F_h, F_v, beta)."""
    al, p, d = (math.radians(x) for x in (alpha_deg, phi_deg, delta_deg))

    def at(b):
        gw = rho_b * G * w * h_i * h_i * (1.0 / math.tan(al) + 1.0 / math.tan(b)) / 2.0
        return equilibrium(al, p, d, b, Gw=gw, C=c * h_i * w / math.sin(b), A=a * h_b * w / math.sin(al))

    return minimise(at)


def flow_type(alpha_deg, tau_c, h_i, w):
    """Miedema's flow-type clay cut without adhesion and friction: F_h = 2 tan(alpha/2)
    tau_c h_i w (the equilibrium above with phi = delta = 0, minimised at beta =
    (180 - alpha)/2)."""
    return 2.0 * math.tan(math.radians(alpha_deg) / 2.0) * tau_c * h_i * w


# Miedema (2014), "The Delft Sand, Clay & Rock Cutting Model", Appendix E: c1 for
# alpha = 60 deg, rows delta = 15..30 deg, columns phi = 32..52 deg.
C1_ALPHA60_PHI = [32.0, 37.0, 42.0, 47.0, 52.0]
C1_ALPHA60_DELTA = [15.0, 18.0, 21.0, 24.0, 27.0, 30.0]
C1_ALPHA60 = {
    1.0: [[0.360, 0.445, 0.547, 0.671, 0.826], [0.393, 0.488, 0.604, 0.746, 0.928],
          [0.428, 0.535, 0.666, 0.831, 1.045], [0.466, 0.587, 0.736, 0.928, 1.180],
          [0.507, 0.643, 0.815, 1.039, 1.341], [0.553, 0.707, 0.905, 1.169, 1.534]],
    2.0: [[0.415, 0.509, 0.622, 0.760, 0.932], [0.458, 0.565, 0.693, 0.853, 1.056],
          [0.504, 0.625, 0.772, 0.958, 1.197], [0.554, 0.690, 0.860, 1.077, 1.362],
          [0.607, 0.762, 0.958, 1.213, 1.556], [0.665, 0.843, 1.070, 1.372, 1.787]],
}


def _interp(xs, ys, x):
    """Linear inside, log-linear extrapolation outside (c1 grows geometrically in phi)."""
    if x <= xs[0]:
        r = math.log(ys[1] / ys[0]) / (xs[1] - xs[0])
        return ys[0] * math.exp(r * (x - xs[0]))
    if x >= xs[-1]:
        r = math.log(ys[-1] / ys[-2]) / (xs[-1] - xs[-2])
        return ys[-1] * math.exp(r * (x - xs[-1]))
    for k in range(len(xs) - 1):
        if xs[k] <= x <= xs[k + 1]:
            t = (x - xs[k]) / (xs[k + 1] - xs[k])
            return ys[k] + t * (ys[k + 1] - ys[k])
    raise AssertionError


def c1_alpha60(phi_deg, delta_deg, hb_over_hi):
    """c1 of a 60 deg blade from Miedema's table: interpolated in delta and h_b/h_i (1..2),
    and in phi, extrapolated log-linearly below phi = 32 deg (stated where used)."""
    def at_hb(key):
        rows = [_interp(C1_ALPHA60_PHI, row, phi_deg) for row in C1_ALPHA60[key]]
        return _interp(C1_ALPHA60_DELTA, rows, delta_deg)
    lo, hi = at_hb(1.0), at_hb(2.0)
    t = min(max(hb_over_hi - 1.0, 0.0), 1.0)
    return lo + t * (hi - lo)


def non_cavitating(c1, v, eps, h_i, w, k_m):
    """F_h = c1 rho_w g v eps h_i^2 w / k_m (k_m: the weighted permeability in m/s)."""
    return c1 * RHO_W * G * v * eps * h_i * h_i * w / k_m


if __name__ == "__main__":
    fh, fv, b, d1 = cavitating(45, 42, 27, 0.1, 0.1, 1.0, 0.0)
    print(f"alpha 45 phi 42 delta 27 hb = hi: d1 = {d1:.3f} at beta {math.degrees(b):.1f} deg")
    print(f"c1(alpha 60, phi 32, delta 21, hb/hi 1) = {c1_alpha60(32, 21, 1):.3f}")
    fh, fv, b = cohesive(51.5, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0)
    print(f"clay alpha 51.5 phi = delta = 0: F_h / (c h_i w) = {fh:.4f} (flow type {flow_type(51.5, 1, 1, 1):.4f}) "
          f"at beta {math.degrees(b):.1f} deg")
