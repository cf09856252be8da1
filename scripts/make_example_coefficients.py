#!/usr/bin/python3
"""Estimates the current and wind coefficients of the example semisubmersible
(examples/semi-400m) and prints them as a MOSSI file (formats.md 3.5, group 2, 6-DOF form:
Dir C1 .. C6 with C3, C4 and C5 zero), ready to be merged with the WAMIT hydrodynamics by
`hawser convert`. The estimate is of the horizontal plane only; the zeros say so in the file, so
that the 6-DOF model takes them as given rather than as missing.

The hull is the MSS WAMIT semisub (../shared/data/mss-semisub-wamit, IGDEF = -10):
two pontoons of 115 m x 18 m x 10 m (y = 22..40 m either side, z = -21..-11 m) with semicircular
ends in plan, each carrying two circular columns of radius 8.8 m at x = +-31 m (DCOL = 62 m),
draught 21 m. `--check` reads the .gdf and .out of the data set and confirms these dimensions
against WAMIT's volume, centre of buoyancy and water-plane stiffness.

Current (going-to directions, 0..180 deg in 10 deg steps, port/starboard symmetry):
  * each submerged member is a drag element, F = 1/2 rho C_D A u|u| (cross-flow principle for
    the pontoons: the normal and axial components act independently);
  * columns: C_D of a circular cylinder in post-critical flow with roughness
    (DNV-RP-C205 6.7: C_D = (29 + 4 log10(k/D)) / 20 for 1e-4 < k/D < 1e-2), k = 5 mm (light
    marine growth, the lower end of DNV-RP-C205 Table 6-1); submerged height 11 m (the column
    stands on the pontoon);
  * pontoons, normal flow: sharp-edged rectangle, along-flow/cross-flow ratio 18/10 = 1.8,
    2-D value interpolated between 2.2 (ratio 1) and 1.6 (ratio 2) of the steady-flow tables of
    non-circular sections (DNV-RP-C205 Appendix E), times 0.85 for the finite length (aspect
    ratio 11.5, assumed);
  * pontoons, axial flow: form drag C_D = 0.5 on the 18 m x 10 m end (assumed: between a
    rounded nose, about 0.3, and a flat face, about 0.9) plus skin friction by the ITTC-1957 line
    over the wetted surface at 1 m/s;
  * shielding: a member in the wake of another sees the wake velocity of Huse's model
    (DNV-RP-F203): deficit k2 sqrt(C_D D / x_s) exp(-0.693 (y/b)^2), b = k1 sqrt(C_D D x_s),
    x_s = x + 4 D / C_D, k1 = 0.25, k2 = 1.0; columns shield columns, the upstream pontoon
    shields the part of the downstream pontoon its wake reaches (normal flow only), several wakes
    multiply;
  * yaw: sum of x F2 - y F1 of every element at its centre (pontoons in 0.5 m strips); the
    ideal-fluid Munk moment is not included.

Wind (coming-from directions, 0..180 deg in 10 deg steps; the force is C V^2 with V the mean
wind at 10 m, the reference of hawser's wind load):
  * projected areas normal to the wind, force along the wind at the centre of each area:
    F = 1/2 rho_air C_s C_h A V^2, rho_air = 1.226 kg/m^3;
  * shape coefficients C_s of API RP 2SK / ABS MODU rules: 0.5 for the cylindrical columns,
    1.0 for the deck box sides (hull surface type) and for the superstructure (deck house);
  * height coefficient C_h = (z/10)^(2 alpha), alpha = 0.12 (DNV-RP-C205 2.3.2, open sea with
    waves, 1-hour mean wind), averaged over each area's height band;
  * assumed topsides: deck box 80 m x 80 m from 25 m to 35 m above still water (the columns
    carry it), superstructure 40 m (x1) x 60 m (x2), 15 m high on the deck, its centre 15 m
    forward of the origin (x1 = -5..35 m), giving the yaw moment;
  * the columns between the water line and the deck underside, no shielding (the usual MODU
    practice).

Damping (236xx, 6-DOF form): linear damping of heave, roll and pitch for the 6-DOF LF model,
which has no other damping in these modes: the external roll damping of the data set's
semisub.frc (2e9 N m s/rad, 5.3 % of critical) and the same share of critical for heave and
pitch (M + A and C from vessel.mos). And yaw: the current force model has no yaw-rate term and
the wave-drift damping leaves the moored yaw mode below 0.1 % of critical at some headings, so
the columns' form drag linearised about a reference current, B66 = 3 rho C_D D h U r^2 (four
columns at radius r; the sum over the columns is the same for every current direction), is
given as linear yaw damping. U is the site's mean current of the hindcast (0.5 m/s), below
the storm's 1.0 m/s, so the storm case is not damped more than its own current would damp it.

Usage:
  scripts/make_example_coefficients.py            the MOSSI file on stdout
  scripts/make_example_coefficients.py --summary  the derivation table (README numbers)
  scripts/make_example_coefficients.py --check DIR  also checks the hull against the data set
Python 3 standard library only.
"""

import argparse
import math
import os
import sys

# --- Physical constants -------------------------------------------------------------------
RHO_WATER = 1025.0  # kg/m^3, as the WAMIT run and hawser
RHO_AIR = 1.226  # kg/m^3
NU_WATER = 1.19e-6  # m^2/s, sea water at 15 deg C (DNV-RP-C205 Appendix F)
G = 9.81  # m/s^2, as the WAMIT run

# --- Hull (WAMIT .gdf, IGDEF = -10: XL, Y1, Y2, Z1, Z2 and DCOL, RCOL, NCOL) ----------------
PONTOON_LENGTH = 115.0  # XL, m, overall with the rounded ends
PONTOON_Y_INNER = 22.0  # Y1, m
PONTOON_Y_OUTER = 40.0  # Y2, m
PONTOON_BOTTOM = -21.0  # Z1, m (z up): the draught
PONTOON_TOP = -11.0  # Z2, m
COLUMN_SPACING = 62.0  # DCOL, m, between the column centres along x
COLUMN_RADIUS = 8.8  # RCOL, m
COLUMNS_PER_PONTOON = 2  # NCOL

PONTOON_WIDTH = PONTOON_Y_OUTER - PONTOON_Y_INNER  # 18 m
PONTOON_HEIGHT = PONTOON_TOP - PONTOON_BOTTOM  # 10 m
PONTOON_Y = 0.5 * (PONTOON_Y_INNER + PONTOON_Y_OUTER)  # 31 m, pontoon centre line
COLUMN_D = 2.0 * COLUMN_RADIUS  # 17.6 m
COLUMN_SUBMERGED = -PONTOON_TOP  # 11 m

# --- Current: drag coefficients and their assumptions --------------------------------------
MARINE_GROWTH_ROUGHNESS = 5.0e-3  # m, DNV-RP-C205 Table 6-1, marine growth 5e-3..5e-2
RECTANGLE_CD_RATIO_1 = 2.2  # sharp-edged rectangle, along/cross-flow ratio 1 (2-D)
RECTANGLE_CD_RATIO_2 = 1.6  # ratio 2 (2-D)
FINITE_LENGTH_FACTOR = 0.85  # pontoon aspect ratio 115/10, both ends free (assumed)
PONTOON_END_CD = 0.5  # axial form drag on the end, rounded in plan (assumed)
FRICTION_REFERENCE_SPEED = 1.0  # m/s, Reynolds number of the ITTC-1957 line
HUSE_K1 = 0.25  # wake width factor
HUSE_K2 = 1.0  # wake deficit factor
HUSE_WIDTH_EXPONENT = 0.693  # ln 2: b is the half-value width
HUSE_ORIGIN = 4.0  # x_s = x + HUSE_ORIGIN D / C_D
PONTOON_STRIP = 0.5  # m, strip length of the pontoon integration

# --- Wind: topsides (assumed) and coefficients ----------------------------------------------
DECK_UNDERSIDE = 25.0  # m above still water
DECK_TOP = 35.0  # m
DECK_LENGTH = 80.0  # m, along x1
DECK_WIDTH = 80.0  # m, along x2
SUPER_LENGTH = 40.0  # m, along x1
SUPER_WIDTH = 60.0  # m, along x2
SUPER_HEIGHT = 15.0  # m, on the deck
SUPER_X = 15.0  # m, centre forward of the origin
CS_CYLINDER = 0.5  # API RP 2SK / ABS: cylindrical shapes
CS_HULL = 1.0  # hull (surface type): the deck box sides
CS_DECK_HOUSE = 1.0  # deck house: the superstructure
PROFILE_ALPHA = 0.12  # DNV-RP-C205 power law, open sea with waves
REFERENCE_HEIGHT = 10.0  # m, the coefficients refer to the mean wind at 10 m

DIRECTIONS = [10.0 * i for i in range(19)]  # deg, 0..180

# --- Linear damping of heave, roll and pitch (for the 6-DOF LF model) ------------------------
# The data set's semisub.frc gives an external roll damping of 2e9 N m s/rad (WAMIT used it for
# the RAOs); heave and pitch get the same share of their critical damping 2 sqrt(C M), with
# M = mass + zero-frequency added mass and C the hydrostatic stiffness of vessel.mos (the WAMIT
# .out converted by `hawser convert`). Surge and sway take none: their LF damping is the
# current, the wave drift (Aranha) and the thruster assistance.
ROLL_DAMPING = 2.0e9  # N m s/rad, semisub.frc
VERTICAL_MASS = {  # mass + added mass: heave [kg], roll, pitch [kg m^2]
    "heave": 5.19798e7 + 6.6490725e7,
    "roll": 5.66060022e10 + 7.067847525e10,
    "pitch": 6.00886488e10 + 5.653993275e10,
}
VERTICAL_STIFFNESS = {"heave": 9.785152913175e6, "roll": 2.8190818458e9, "pitch": 2.81907179055e9}

# --- Linear damping of yaw (for the LF model, 3 and 6 DOF) -----------------------------------
# The columns' form drag linearised about a steady current U: a column moving at v along the
# current feels d(1/2 rho C_D D h (U + v)^2)/dv = rho C_D D h U, across it half that. A yaw rate
# moves each column at r psi' along its tangent; the four tangents form two perpendicular
# pairs, so the sum of cos^2 (and of sin^2) of their angles to the current is 2 for every
# current direction: B66 = rho C_D D h U r^2 (2 + 2/2). The pontoons' drag is left out (less
# damping, the cautious side).
YAW_REFERENCE_CURRENT = 0.5  # m/s, the mean current of hindcast.env (0.52 m/s; median 0.46)


# --- Geometry checks against the data set ---------------------------------------------------
def column_centres():
    n = COLUMNS_PER_PONTOON
    xs = [(i - 0.5 * (n - 1)) * COLUMN_SPACING for i in range(n)]
    return [(x, s * PONTOON_Y) for s in (-1.0, 1.0) for x in xs]


def pontoon_plan_area():
    """Stadium: straight part plus two semicircular ends of radius half the width."""
    r = 0.5 * PONTOON_WIDTH
    return (PONTOON_LENGTH - 2.0 * r) * PONTOON_WIDTH + math.pi * r * r


def displaced_volume():
    columns = len(column_centres()) * math.pi * COLUMN_RADIUS**2 * COLUMN_SUBMERGED
    return 2.0 * pontoon_plan_area() * PONTOON_HEIGHT + columns


def centre_of_buoyancy_z():
    pontoons = 2.0 * pontoon_plan_area() * PONTOON_HEIGHT
    columns = displaced_volume() - pontoons
    z_pontoon = 0.5 * (PONTOON_TOP + PONTOON_BOTTOM)
    z_column = 0.5 * PONTOON_TOP
    return (pontoons * z_pontoon + columns * z_column) / displaced_volume()


def waterplane_inertia_y():
    """Second moment of the four column sections about the y axis (m^4)."""
    a = math.pi * COLUMN_RADIUS**2
    return sum(math.pi * COLUMN_RADIUS**4 / 4.0 + a * x * x for x, _ in column_centres())


def check_data_set(folder):
    gdf = os.path.join(folder, "semisub.gdf")
    out = os.path.join(folder, "semisub.out")
    with open(gdf) as f:
        lines = f.read().splitlines()
    xl, y1, y2, z1, z2 = (float(v) for v in lines[5].split()[:5])
    dcol, rcol, ncol = lines[6].split()[:3]
    given = (xl, y1, y2, z1, z2, float(dcol), float(rcol), int(ncol))
    used = (PONTOON_LENGTH, PONTOON_Y_INNER, PONTOON_Y_OUTER, PONTOON_BOTTOM, PONTOON_TOP,
            COLUMN_SPACING, COLUMN_RADIUS, COLUMNS_PER_PONTOON)
    assert given == used, f"{gdf}: {given} differs from the script's {used}"
    volume = zb = c55 = None
    with open(out) as f:
        for line in f:
            if volume is None and "Volumes (VOLX,VOLY,VOLZ):" in line:
                volume = float(line.split(":")[1].split()[0])
            if zb is None and "Center of Buoyancy" in line:
                zb = float(line.split(":")[1].split()[2])
            if c55 is None and "C(5,5),C(5,6):" in line:
                c55 = float(line.split(":")[1].split()[0])
    zg = -0.5  # semisub.frc
    c55_model = waterplane_inertia_y() + volume * (zb - zg)
    rows = [
        ("volume, m^3 (rounded pontoon ends)", displaced_volume(), volume),
        ("volume, m^3 if the ends were square", displaced_volume() + 2 * (1 - math.pi / 4)
         * PONTOON_WIDTH**2 * PONTOON_HEIGHT, volume),
        ("centre of buoyancy z, m", centre_of_buoyancy_z(), zb),
        ("C55/(rho g), m^4 (columns at x = +-31 m)", c55_model, c55),
    ]
    print(f"hull checked against {folder}:")
    for name, mine, wamit in rows:
        print(f"  {name:44s} script {mine:12.1f}  WAMIT {wamit:12.1f}  ratio {mine / wamit:.4f}")


# --- Current ------------------------------------------------------------------------------------
def column_cd():
    ratio = MARINE_GROWTH_ROUGHNESS / COLUMN_D
    if ratio < 1e-4:
        return 0.65
    if ratio > 1e-2:
        return 1.05
    return (29.0 + 4.0 * math.log10(ratio)) / 20.0


def pontoon_normal_cd():
    ratio = PONTOON_WIDTH / PONTOON_HEIGHT
    two_d = RECTANGLE_CD_RATIO_1 + (ratio - 1.0) * (RECTANGLE_CD_RATIO_2 - RECTANGLE_CD_RATIO_1)
    return two_d * FINITE_LENGTH_FACTOR


def ittc_friction(length):
    reynolds = FRICTION_REFERENCE_SPEED * length / NU_WATER
    return 0.075 / (math.log10(reynolds) - 2.0) ** 2


def pontoon_wetted_area():
    r = 0.5 * PONTOON_WIDTH
    perimeter = 2.0 * (PONTOON_LENGTH - 2.0 * r) + 2.0 * math.pi * r
    footprint = COLUMNS_PER_PONTOON * math.pi * COLUMN_RADIUS**2
    return perimeter * PONTOON_HEIGHT + 2.0 * pontoon_plan_area() - footprint


def huse_factor(x, y, cd, d):
    """Wake velocity / free stream at (x along, y across the flow) behind a body (x > 0)."""
    if x <= 0.0:
        return 1.0
    xs = x + HUSE_ORIGIN * d / cd
    b = HUSE_K1 * math.sqrt(cd * d * xs)
    deficit = HUSE_K2 * math.sqrt(cd * d / xs) * math.exp(-HUSE_WIDTH_EXPONENT * (y / b) ** 2)
    return max(0.0, 1.0 - deficit)


def current_coefficients(beta_deg):
    """(C1, C2, C6) for current going to beta (deg, from x1 towards x2): N s^2/m^2, N m s^2/m^2."""
    b = math.radians(beta_deg)
    ex, ey = math.cos(b), math.sin(b)
    q = 0.5 * RHO_WATER
    f1 = f2 = m6 = 0.0
    # Columns: force along the flow, reduced by the wakes of the columns upstream.
    cd_c = column_cd()
    centres = column_centres()
    for i, (xi, yi) in enumerate(centres):
        factor = 1.0
        for k, (xk, yk) in enumerate(centres):
            if k == i:
                continue
            rx, ry = xi - xk, yi - yk
            along, across = rx * ex + ry * ey, -rx * ey + ry * ex
            factor *= huse_factor(along, across, cd_c, COLUMN_D)
        f = q * cd_c * COLUMN_D * COLUMN_SUBMERGED * factor**2
        f1 += f * ex
        f2 += f * ey
        m6 += xi * f * ey - yi * f * ex
    # Pontoons: axial form drag and friction; normal drag in strips, the downstream pontoon's
    # strips in the upstream pontoon's wake where it reaches them.
    cd_n = pontoon_normal_cd()
    axial = q * (PONTOON_END_CD * PONTOON_WIDTH * PONTOON_HEIGHT
                 + ittc_friction(PONTOON_LENGTH) * pontoon_wetted_area())
    normal_wake = huse_factor(2.0 * PONTOON_Y, 0.0, cd_n, PONTOON_HEIGHT)
    strips = round(PONTOON_LENGTH / PONTOON_STRIP)
    half = 0.5 * PONTOON_LENGTH
    for y in (-PONTOON_Y, PONTOON_Y):
        fa = axial * ex * abs(ex)
        f1 += fa
        m6 += -y * fa
        downstream = ey * y > 0.0
        for s in range(strips):
            x = -half + (s + 0.5) * PONTOON_STRIP
            shaded = False
            if downstream and abs(ey) > 0.0:
                x_upstream = x - 2.0 * PONTOON_Y * ex / abs(ey)
                shaded = -half <= x_upstream <= half
            factor = normal_wake if shaded else 1.0
            fn = q * cd_n * PONTOON_HEIGHT * PONTOON_STRIP * ey * abs(ey) * factor**2
            f2 += fn
            m6 += x * fn
    return f1, f2, m6


# --- Wind ---------------------------------------------------------------------------------------
def height_coefficient(z_low, z_high):
    """Mean of (z/10)^(2 alpha) over [z_low, z_high]."""
    p = 2.0 * PROFILE_ALPHA + 1.0
    h = REFERENCE_HEIGHT
    integral = h / p * ((z_high / h) ** p - (z_low / h) ** p)
    return integral / (z_high - z_low)


def wind_elements():
    """(name, C_s, C_h, area facing x1, area facing x2, x1 centre, x2 centre) for each element."""
    elements = []
    ch_col = height_coefficient(0.0, DECK_UNDERSIDE)
    for x, y in column_centres():
        a = COLUMN_D * DECK_UNDERSIDE
        elements.append(("column", CS_CYLINDER, ch_col, a, a, x, y))
    deck_h = DECK_TOP - DECK_UNDERSIDE
    elements.append(("deck box", CS_HULL, height_coefficient(DECK_UNDERSIDE, DECK_TOP),
                     DECK_WIDTH * deck_h, DECK_LENGTH * deck_h, 0.0, 0.0))
    elements.append(("superstructure", CS_DECK_HOUSE,
                     height_coefficient(DECK_TOP, DECK_TOP + SUPER_HEIGHT),
                     SUPER_WIDTH * SUPER_HEIGHT, SUPER_LENGTH * SUPER_HEIGHT, SUPER_X, 0.0))
    return elements


def wind_coefficients(alpha_deg):
    """(C1, C2, C6) for wind coming from alpha (deg, from x1 towards x2)."""
    a = math.radians(alpha_deg)
    # The force goes where the wind goes: towards alpha + 180 deg.
    ex, ey = -math.cos(a), -math.sin(a)
    q = 0.5 * RHO_AIR
    f1 = f2 = m6 = 0.0
    for name, cs, ch, ax, ay, x, y in wind_elements():
        if name == "column":
            area = ax  # a cylinder shows the same area from every side
        else:
            area = ax * abs(ex) + ay * abs(ey)
        f = q * cs * ch * area
        f1 += f * ex
        f2 += f * ey
        m6 += x * f * ey - y * f * ex
    return f1, f2, m6


# --- Output -------------------------------------------------------------------------------------
def clean(v, scale):
    """Values below 1e-9 of the block's largest are round-off of a symmetric sum: zero."""
    return 0.0 if abs(v) < 1e-9 * scale else v


def table(function):
    rows = [(d, *function(d)) for d in DIRECTIONS]
    scale = max(abs(v) for r in rows for v in r[1:])
    return [(r[0], *(clean(v, scale) for v in r[1:])) for r in rows]


def mossi_lines(identifier, rows):
    """6-DOF form: heave, roll and pitch written as zeros (see HEADER)."""
    return [f"{identifier + i + 1} {d:5.1f} {c1:11.4E} {c2:11.4E} 0. 0. 0. {c6:11.4E}"
            for i, (d, c1, c2, c6) in enumerate(rows)]


HEADER = """\
' Current and wind coefficients of the example semisubmersible
' (examples/semi-400m), estimated from its geometry by
' scripts/make_example_coefficients.py; regenerate with
' scripts/make_example_vessel.sh, do not edit. MOSSI group 2, 6-DOF form.
' The estimate covers the horizontal plane (surge, sway, yaw): heave, roll
' and pitch (components 3-5) are zero by choice, also in the 6-DOF model.
' Current 231xx: going-to direction relative to the vessel [deg];
'   CQ1 CQ2 [N s2/m2], CQ6 [N m s2/m2].
' Wind 241xx: coming-from direction relative to the vessel [deg];
'   force = C V^2 with V the mean wind at 10 m.
' Last direction 180 deg: port/starboard symmetry.
' Linear damping 236xx (6-DOF form): heave, roll, pitch; yaw from the columns' drag.
' Assumptions and sources: examples/semi-400m/README.md, section Vessel."""


def vertical_damping():
    """Linear damping of heave, roll and pitch [N s/m, N m s/rad] and its share of critical."""
    def critical(mode):
        return 2.0 * math.sqrt(VERTICAL_STIFFNESS[mode] * VERTICAL_MASS[mode])
    ratio = ROLL_DAMPING / critical("roll")
    return {mode: ratio * critical(mode) for mode in VERTICAL_MASS}, ratio


def yaw_damping():
    """Linear yaw damping of the columns' drag about the reference current [N m s/rad]."""
    column_radius_squared = (0.5 * COLUMN_SPACING) ** 2 + PONTOON_Y**2
    linearised_drag = RHO_WATER * column_cd() * COLUMN_D * COLUMN_SUBMERGED * YAW_REFERENCE_CURRENT
    return 3.0 * linearised_drag * column_radius_squared


def print_mossi():
    print(HEADER)
    print("20000 Current and wind coefficients estimated from the geometry")
    current = table(current_coefficients)
    wind = table(wind_coefficients)
    print("' NDIRCU NDIRLI")
    print(f"23100 {len(current)} 0")
    print("' Dir CQ1 CQ2 CQ3 CQ4 CQ5 CQ6")
    print("\n".join(mossi_lines(23100, current)))
    print("' NDIRWI")
    print(f"24100 {len(wind)}")
    print("' Dir WQ1 WQ2 WQ3 WQ4 WQ5 WQ6")
    print("\n".join(mossi_lines(24100, wind)))
    damping, ratio = vertical_damping()
    print(f"' Linear damping, 6-DOF form: heave, roll, pitch at {100 * ratio:.1f} % of critical;")
    print(f"' yaw: the columns' drag linearised about {YAW_REFERENCE_CURRENT} m/s of current")
    print("23600 0. 0. 0.")
    diagonal = [0.0, 0.0, damping["heave"], damping["roll"], damping["pitch"], yaw_damping()]
    for i in range(6):
        row = ["0." if j != i or diagonal[i] == 0.0 else f"{diagonal[i]:.4E}" for j in range(6)]
        print(f"2360{i + 1} " + " ".join(row))


def print_summary():
    print(f"columns: D = {COLUMN_D:.1f} m, k/D = {MARINE_GROWTH_ROUGHNESS / COLUMN_D:.2e}, "
          f"C_D = {column_cd():.3f}, submerged height {COLUMN_SUBMERGED:.1f} m")
    print(f"pontoons: normal C_D = {pontoon_normal_cd():.3f} on {PONTOON_LENGTH:.0f} m x "
          f"{PONTOON_HEIGHT:.0f} m; axial C_D {PONTOON_END_CD} on {PONTOON_WIDTH:.0f} m x "
          f"{PONTOON_HEIGHT:.0f} m; C_f = {ittc_friction(PONTOON_LENGTH):.5f} on "
          f"{pontoon_wetted_area():.0f} m^2 each")
    column_wake = huse_factor(COLUMN_SPACING, 0.0, column_cd(), COLUMN_D)
    pontoon_wake = huse_factor(2 * PONTOON_Y, 0.0, pontoon_normal_cd(), PONTOON_HEIGHT)
    print(f"wake factors (velocity): column behind column at {COLUMN_SPACING:.0f} m: "
          f"{column_wake:.3f}; pontoon behind pontoon at {2 * PONTOON_Y:.0f} m: {pontoon_wake:.3f}")
    print("wind elements: name, C_s, C_h, area facing x1 / x2 [m^2], centre x1 [m]")
    seen = set()
    for name, cs, ch, ax, ay, x, _ in wind_elements():
        if name in seen:
            continue
        seen.add(name)
        print(f"  {name:15s} {cs:4.2f} {ch:5.3f} {ax:7.1f} {ay:7.1f} {x:6.1f}")
    print(f"yaw damping: columns' drag about {YAW_REFERENCE_CURRENT} m/s: "
          f"{yaw_damping():.4e} N m s/rad")
    print("dir   current C1 C2 [kN s2/m2] C6 [MN m s2/m2]   wind C1 C2 [kN s2/m2] C6 [MN m s2/m2]")
    rows = zip(table(current_coefficients), table(wind_coefficients))
    for (d, c1, c2, c6), (_, w1, w2, w6) in rows:
        print(f"{d:5.0f} {c1 / 1e3:10.1f} {c2 / 1e3:10.1f} {c6 / 1e6:10.2f}   "
              f"{w1 / 1e3:10.3f} {w2 / 1e3:10.3f} {w6 / 1e6:10.4f}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--summary", action="store_true", help="print the derivation table")
    parser.add_argument("--check", metavar="DIR",
                        help="check the hull against the WAMIT set in DIR")
    args = parser.parse_args()
    if args.check:
        check_data_set(args.check)
    if args.summary:
        print_summary()
    if not args.summary and not args.check:
        print_mossi()
    return 0


if __name__ == "__main__":
    sys.exit(main())
