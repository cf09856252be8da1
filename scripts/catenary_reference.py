"""Independent reference for the example scripts: a static multi-segment elastic catenary in
Python (numpy/scipy), and the catalogue-type property formulas the example uses.

It is deliberately separate from the C++ solver (src/hawser/line/catenary*) so that it can check
the shipped example before, and independently of, the program. SI units throughout (N, m).

The model (architecture.md, "Catenary"; theory.md 2.6.1.1):
  * segments are numbered from the anchor; each has an unstretched length, a submerged weight per
    unit (unstretched) length and a strain law (linear EA, or a piecewise-linear stress-strain
    curve extended beyond its last point);
  * a buoy or clump weight acts at the lower (anchor) end of the segment that lists it, with a
    vertical force, positive down, that may depend on its depth;
  * the seabed is a plane through the anchor, sloping at angle beta (positive: down towards the
    anchor); the line leaves it tangentially; on it the tension falls towards the anchor by
    w (sin(beta) + mu cos(beta)) per metre (Coulomb friction mu fully mobilised), never below 0;
  * no current: the horizontal tension H is constant along the suspended part.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Optional

import numpy as np
from scipy import integrate, optimize

G = 9.81  # m/s^2, as theory.md and the project's reference numbers
RHO_WATER = 1025.0  # kg/m^3
KN = 1.0e3  # N per kN

# ----------------------------------------------------------------------------------------------
# Catalogue-type properties ("typical values"; a real design uses the manufacturer's data sheet)


def studless_chain_r4(d_mm: float) -> dict:
    """R4 studless chain of nominal (bar) diameter d_mm.

    mass      0.0199 d^2 kg/m (d in mm)        typical manufacturer catalogue value
    MBL       0.0274 d^2 (44 - 0.08 d) kN       DNV-OS-E302 grade R4 breaking strength
    EA        0.854e8 d^2 kN (d in m)           typical catalogue / line-type wizard value
    in water  x (1 - 1025/7850) = 0.87          steel density 7850 kg/m^3
    """
    d = d_mm / 1000.0
    mass = 0.0199 * d_mm**2
    watfac = 1.0 - RHO_WATER / 7850.0
    ea_kn = 0.854e8 * d**2
    return {
        "d_mm": d_mm,
        "mass_kg_per_m": mass,
        "watfac": watfac,
        "w_kN_per_m": mass * G * watfac / KN,
        "EA_kN": ea_kn,
        # EMOD on MIMOSA's effective area EMFACT*pi*DIA^2/4 with EMFACT = 2 (two bars per link)
        "emfact": 2.0,
        "EMOD_kN_per_m2": ea_kn / (2.0 * math.pi * d**2 / 4.0),
        "MBL_kN": 0.0274 * d_mm**2 * (44.0 - 0.08 * d_mm),
    }


def six_strand_wire_iwrc(d_mm: float) -> dict:
    """Six-strand wire rope with independent wire rope core (IWRC), nominal diameter d_mm.

    mass  3.99 d^2 t/m, EA 4.04e7 d^2 kN, MBL 633 358 d^2 kN (d in m): typical catalogue values
    (of the kind collected in mooring design manuals); WATFAC 0.81 as the MIMOSA manual gives
    for wire rope (LC-7).
    """
    d = d_mm / 1000.0
    mass = 3.99e3 * d**2
    watfac = 0.81
    ea_kn = 4.04e7 * d**2
    return {
        "d_mm": d_mm,
        "mass_kg_per_m": mass,
        "watfac": watfac,
        "w_kN_per_m": mass * G * watfac / KN,
        "EA_kN": ea_kn,
        "emfact": 1.0,
        "EMOD_kN_per_m2": ea_kn / (math.pi * d**2 / 4.0),
        "MBL_kN": 633358.0 * d**2,
    }


def polyester_rope(d_mm: float, mbl_kn: float, mass_kg_per_m: float) -> dict:
    """Polyester (PET) mooring rope: submerged factor 1 - 1025/1380 (fibre density 1380 kg/m^3,
    the rope's voids are water-filled)."""
    watfac = 1.0 - RHO_WATER / 1380.0
    d = d_mm / 1000.0
    return {
        "d_mm": d_mm,
        "mass_kg_per_m": mass_kg_per_m,
        "watfac": watfac,
        "w_kN_per_m": mass_kg_per_m * G * watfac / KN,
        "emfact": 1.0,
        "area_m2": math.pi * d**2 / 4.0,
        "MBL_kN": mbl_kn,
    }


# ----------------------------------------------------------------------------------------------
# Line model


@dataclass
class Segment:
    length: float  # unstretched [m]
    w: float  # submerged weight per unit unstretched length [N/m]
    mbl: float  # breaking strength [N]
    EA: Optional[float] = None  # linear axial stiffness [N]
    curve: Optional[tuple[np.ndarray, np.ndarray]] = None  # (tension [N], strain [-]) points
    load: Optional[Callable[[float], float]] = None  # F(depth) at the lower end, + down [N]
    load_name: str = ""

    def strain(self, tension):
        tension = np.maximum(tension, 0.0)
        if self.curve is None:
            return tension / self.EA
        t, e = self.curve
        # piecewise linear, the last piece extended
        inside = np.interp(tension, t, e)
        slope = (e[-1] - e[-2]) / (t[-1] - t[-2])
        return np.where(tension > t[-1], e[-1] + slope * (tension - t[-1]), inside)

    def kinks(self):
        return [] if self.curve is None else list(self.curve[0][1:-1])


@dataclass
class Line:
    segments: list  # anchor first
    fairlead_depth: float  # [m], positive down
    anchor_depth: float  # [m], positive down
    slope: float = 0.0  # [rad], positive: seabed slopes down towards the anchor
    friction: float = 1.0  # [-]

    @property
    def vertical_span(self) -> float:
        return self.anchor_depth - self.fairlead_depth


@dataclass
class Shape:
    H: float
    V: float  # at the fairlead
    x: float = 0.0  # horizontal distance anchor -> fairlead [m]
    z: float = 0.0  # vertical span fairlead above anchor [m]
    suspended: float = 0.0  # stretched length fairlead -> touchdown [m]
    suspended_unstretched: float = 0.0
    grounded: float = 0.0  # unstretched length on the seabed [m]
    grounded_stretched: float = 0.0  # stretched length on the seabed [m]
    touchdown_segment: int = 0  # 1-based, 0 = no touchdown (fully suspended)
    anchor_tension: float = 0.0
    anchor_vertical: float = 0.0
    segment_max_tension: list = field(default_factory=list)  # anchor first
    load_depths: dict = field(default_factory=dict)  # segment -> (depth, force)
    # lower end of each suspended segment -> (depth, horizontal distance from the fairlead)
    joints: dict = field(default_factory=dict)
    warnings: list = field(default_factory=list)

    @property
    def tension(self) -> float:
        return math.hypot(self.H, self.V)

    def joint_heights(self, line: "Line") -> dict:
        """Height above the seabed of each suspended joint (segment k's lower end) [m]."""
        heights = {}
        for k, (depth, x_from_fairlead) in self.joints.items():
            seabed = line.anchor_depth - (self.x - x_from_fairlead) * math.tan(line.slope)
            heights[k] = seabed - depth
        return heights


def _suspended_piece(seg: Segment, H: float, v_top: float, v_bot: float):
    """Horizontal and vertical extent and stretched length of a suspended piece whose vertical
    tension runs from v_top down to v_bot (dV = w ds)."""
    w = seg.w
    if seg.curve is None:
        ea = seg.EA
        t_top, t_bot = math.hypot(H, v_top), math.hypot(H, v_bot)
        dx = H / w * (math.asinh(v_top / H) - math.asinh(v_bot / H)) + H * (v_top - v_bot) / (w * ea)
        dz = (t_top - t_bot) / w + (v_top**2 - v_bot**2) / (2.0 * w * ea)
        # stretched length: integral of (1 + T/EA) dV / w
        ds = (v_top - v_bot) / w + _int_tension(H, v_bot, v_top) / (w * ea)
        return dx, dz, ds
    points = []
    for t in seg.kinks():  # tensions where the strain law bends -> V values
        if t > H:
            v = math.sqrt(t * t - H * H)
            if v_bot < v < v_top:
                points.append(v)
    opts = dict(limit=200, epsabs=1e-10, epsrel=1e-12, points=points or None)

    def f_x(v):
        t = math.hypot(H, v)
        return (1.0 + float(seg.strain(t))) * H / t

    def f_z(v):
        t = math.hypot(H, v)
        return (1.0 + float(seg.strain(t))) * v / t

    def f_s(v):
        return 1.0 + float(seg.strain(math.hypot(H, v)))

    dx = integrate.quad(f_x, v_bot, v_top, **opts)[0] / w
    dz = integrate.quad(f_z, v_bot, v_top, **opts)[0] / w
    ds = integrate.quad(f_s, v_bot, v_top, **opts)[0] / w
    return dx, dz, ds


def _int_tension(H, v0, v1):
    """Integral of sqrt(H^2 + v^2) dv from v0 to v1."""

    def prim(v):
        t = math.hypot(H, v)
        return 0.5 * (v * t + H * H * math.asinh(v / H))

    return prim(v1) - prim(v0)


def _grounded_stretch(seg: Segment, t0: float, decay: float, length: float) -> float:
    """Elongation of `length` m of seabed line whose tension starts at t0 and falls by `decay`
    per metre (floored at 0)."""
    if length <= 0.0:
        return 0.0
    if seg.curve is None:
        if decay <= 0.0:
            return (t0 - 0.5 * decay * length) * length / seg.EA
        l_active = min(length, t0 / decay)
        return (t0 * l_active - 0.5 * decay * l_active**2) / seg.EA
    f = lambda s: float(seg.strain(max(t0 - decay * s, 0.0)))
    return integrate.quad(f, 0.0, length, limit=200)[0]


def shape(line: Line, H: float, V: float) -> Shape:
    """Integrates the line from the fairlead (horizontal tension H, vertical V) down to the
    anchor: suspended pieces first, then, below the touchdown point, the seabed part."""
    out = Shape(H=H, V=V)
    n = len(line.segments)
    beta = line.slope
    v_td = H * math.tan(beta)  # vertical tension where the line meets the seabed tangentially
    depth = line.fairlead_depth
    v = V
    seg_max = [0.0] * n
    k = n - 1  # current segment (0-based), from the top
    remaining = None  # unstretched length of segment k left for the seabed
    while k >= 0:
        seg = line.segments[k]
        if v <= v_td:
            break  # touchdown at the top of segment k (e.g. just below a clump weight)
        seg_max[k] = max(seg_max[k], math.hypot(H, v))
        v_bot = v - seg.w * seg.length
        if v_bot < v_td:  # touches down inside segment k
            l_susp = (v - v_td) / seg.w
            dx, dz, ds = _suspended_piece(seg, H, v, v_td)
            out.x += dx
            out.z += dz
            out.suspended += ds
            out.suspended_unstretched += l_susp
            depth += dz
            remaining = seg.length - l_susp
            v = v_td
            break
        dx, dz, ds = _suspended_piece(seg, H, v, v_bot)
        out.x += dx
        out.z += dz
        out.suspended += ds
        out.suspended_unstretched += seg.length
        depth += dz
        v = v_bot
        seg_max[k] = max(seg_max[k], math.hypot(H, v))
        if k > 0:
            out.joints[k + 1] = (depth, out.x)
        if seg.load is not None:  # buoy/clump at the lower end of segment k
            force = seg.load(depth)
            out.load_depths[k + 1] = (depth, force)
            v -= force
        k -= 1

    if k < 0:  # fully suspended: the anchor holds V as well
        out.anchor_vertical = v
        out.anchor_tension = math.hypot(H, v)
        out.segment_max_tension = seg_max
        return out

    # Seabed part: from the touchdown point in segment k down the slope to the anchor.
    out.touchdown_segment = k + 1
    t = H / math.cos(beta)
    decay_per_w = math.sin(beta) + line.friction * math.cos(beta)
    while k >= 0:
        seg = line.segments[k]
        length = seg.length if remaining is None else remaining
        remaining = None
        seg_max[k] = max(seg_max[k], t)
        decay = seg.w * decay_per_w
        stretched = length + _grounded_stretch(seg, t, decay, length)
        out.x += stretched * math.cos(beta)
        out.z += stretched * math.sin(beta)
        depth += stretched * math.sin(beta)
        out.grounded += length
        out.grounded_stretched += stretched
        t = max(t - decay * length, 0.0) if decay > 0 else t - decay * length
        if seg.load is not None and k > 0:  # a load resting on the seabed
            force = seg.load(depth)
            out.load_depths[k + 1] = (depth, force)
            if force < 0:
                out.warnings.append(
                    f"buoy of segment {k + 1} lies on the grounded part (it would lift the line)"
                )
        k -= 1
    out.anchor_tension = t
    out.segment_max_tension = seg_max
    return out


def _v_for_span(line: Line, H: float) -> float:
    """Fairlead vertical tension that makes the line reach the anchor depth, for horizontal H."""
    target = line.vertical_span
    lo = H * math.tan(line.slope)
    f = lambda v: shape(line, H, v).z - target
    f_lo = f(lo)
    if f_lo > 0:
        raise ValueError(f"H = {H:.6g} N: even with nothing suspended the span exceeds the depth")
    hi = max(lo, sum(s.w * s.length for s in line.segments)) + H
    while f(hi) < 0:
        hi *= 2.0
        if hi > 1e12:
            raise ValueError("the line cannot reach the anchor depth")
    return optimize.brentq(f, lo, hi, xtol=1e-9, rtol=1e-14, maxiter=300)


def solve_tension(line: Line, tension: float) -> Shape:
    """Boundary-value problem 1: fairlead tension and both depths given -> shape (and distance)."""
    target = line.vertical_span

    def g(h):
        v = math.sqrt(max(tension * tension - h * h, 0.0))
        return shape(line, h, v).z - target

    lo, hi = tension * 1e-6, tension * (1.0 - 1e-12)
    h = optimize.brentq(g, lo, hi, xtol=1e-9, rtol=1e-14, maxiter=300)
    return shape(line, h, math.sqrt(tension * tension - h * h))


def solve_distance(line: Line, distance: float) -> Shape:
    """Boundary-value problem 2: horizontal distance and both depths given -> shape (tension)."""

    def g(h):
        return shape(line, h, _v_for_span(line, h)).x - distance

    lo, hi = 1.0, 1.0e5
    while g(hi) < 0:
        hi *= 2.0
        if hi > 1e10:
            raise ValueError("distance beyond the line's reach")
    h = optimize.brentq(g, lo, hi, xtol=1e-7, rtol=1e-13, maxiter=300)
    return shape(line, h, _v_for_span(line, h))
