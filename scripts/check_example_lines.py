#!/usr/bin/python3
"""Checks the shipped example deck examples/semi-400m/mooring.mim, independently of hawser:

1. reads it with a small reader of its own that follows formats.md sections 1-2 (free format,
   comment lines, word-prefix group identifiers, block-form segment records), and checks the
   format rules a reader must enforce (line length, counts, ranges, increasing tables, record
   item counts, references between groups);
2. solves every line at its initial state with the Python elastic catenary of
   catenary_reference.py: INILIN 1 -> the horizontal distance that gives the fairlead tension;
   INILIN 2 -> the tension at the given distance; INILIN 3 -> the distance from the fairlead's
   global position (vessel position and heading) to the anchor, then the tension. A line whose
   characteristic is a direct table (LINPTY 1) is interpolated in its table instead;
3. prints, per line: fairlead tension, horizontal and vertical components, horizontal distance,
   anchor radius, suspended and grounded length, anchor tension, the largest tension of each
   segment against MBL/1.67, and the sum of the horizontal line forces on the vessel;
4. exits non-zero when a rule is broken or a line is not physically sensible (no chain on the
   seabed, a buoy on the seabed, a tension above MBL/1.67).

Usage: scripts/check_example_lines.py [path/to/mooring.mim]
Needs numpy and scipy (Debian: python3-numpy python3-scipy).
"""

from __future__ import annotations

import math
import os
import re
import sys

import numpy as np
from scipy.interpolate import PchipInterpolator

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import catenary_reference as cat  # noqa: E402

KN = cat.KN
SAFETY_FACTOR = 1.67  # intact-condition quasi-static safety factor the check applies to MBL
MAX_COLUMNS = 80  # FF-1
TEXT_LENGTH = 72  # FF-11
HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_DECK = os.path.join(HERE, "..", "examples", "semi-400m", "mooring.mim")

GROUPS = [
    "VESSEL POSITION",
    "LINE DATA",
    "LINE CHARACTERISTICS DATA",
    "BUOY DATA",
    "THRUSTER DATA",
    "AUTOMATIC THRUSTER ASSISTANCE DATA",
    "CURVE DATA",
    "END",
]


class DeckError(Exception):
    pass


# ----------------------------------------------------------------------------------------------
# Reader (formats.md section 1 and 2)


def word_prefix_match(given: str, target: str) -> bool:
    """Rule WP: every word of `given` starts the corresponding word of `target`."""
    g = given.upper().split()
    t = target.upper().split()
    return 1 <= len(g) <= len(t) and all(tw.startswith(gw) for gw, tw in zip(g, t))


def identifier(text: str):
    """The group identifier `text` names, or None; raises on an ambiguous one."""
    if not re.match(r"^[A-Za-z]", text.strip()):
        return None
    hits = [g for g in GROUPS if word_prefix_match(text, g)]
    if len(hits) > 1:
        raise DeckError(f"ambiguous data group identifier {text!r}: {hits}")
    return hits[0] if hits else None


class Lines:
    """The deck's physical lines, with comment and blank lines skipped."""

    def __init__(self, path: str):
        self.path = path
        self.items = []
        with open(path, encoding="ascii") as f:
            for number, raw in enumerate(f, start=1):
                raw = raw.rstrip("\r\n")
                if len(raw) > MAX_COLUMNS:
                    raise DeckError(f"{path}:{number}: line longer than {MAX_COLUMNS} columns")
                if "\t" in raw:
                    raise DeckError(f"{path}:{number}: tab character (writers use blanks)")
                stripped = raw.strip()
                if not stripped or stripped.startswith("'"):
                    continue
                self.items.append((number, raw))
        self.pos = 0

    def peek(self):
        return self.items[self.pos] if self.pos < len(self.items) else (None, None)

    def text(self) -> str:
        number, raw = self.items[self.pos]
        self.pos += 1
        text = raw.strip()
        if len(text) > TEXT_LENGTH:
            raise DeckError(f"line {number}: text record longer than {TEXT_LENGTH} characters")
        return text

    def record(self, minimum: int, maximum: int, what: str) -> list:
        number, raw = self.items[self.pos]
        self.pos += 1
        data = raw.split("'")[0]  # FF-4: an apostrophe ends the data
        if ",," in data.replace(" ", ""):
            raise DeckError(f"line {number}: null items are not used in this deck")
        if identifier(raw) is not None:
            raise DeckError(f"line {number}: expected record {what}, found an identifier")
        tokens = [t for t in re.split(r"[ ,]+", data.strip()) if t]
        if not minimum <= len(tokens) <= maximum:
            raise DeckError(
                f"line {number}: record {what} has {len(tokens)} items, expected "
                f"{minimum}..{maximum}: {raw.strip()!r}"
            )
        values = []
        for t in tokens:
            if re.fullmatch(r"[A-Za-z][^/$&]*", t):
                values.append(t)
                continue
            try:
                values.append(float(t.replace("D", "E").replace("d", "e")))
            except ValueError:
                raise DeckError(f"line {number}: {what}: {t!r} is not a number") from None
        self.line_number = number
        return values


def integer(value, what: str, line: int) -> int:
    if isinstance(value, str) or abs(value - round(value)) > 1e-6:
        raise DeckError(f"line {line}: {what} must be an integer, found {value!r}")
    return int(round(value))


def read_deck(path: str) -> dict:
    deck = {"lines": [], "chars": {}, "buoys": {}, "curves": []}
    src = Lines(path)
    while True:
        number, raw = src.peek()
        if number is None:
            raise DeckError("missing END")
        group = identifier(raw)
        if group is None:
            raise DeckError(f"line {number}: expected a data group identifier: {raw.strip()!r}")
        src.pos += 1
        if group == "END":
            break
        if group == "VESSEL POSITION":
            text = src.text()
            x1, x2, x3, x6 = (src.record(0, 4, "VP-2") + [0.0] * 4)[:4]
            deck["vessel"] = dict(text=text, x1=x1, x2=x2, x3=x3, heading=math.radians(x6))
        elif group == "LINE DATA":
            r = src.record(3, 5, "LD-1")
            ln = src.line_number
            n, lichar, inilin = (integer(v, k, ln) for v, k in zip(r, ("ILINE", "LICHAR", "INILIN")))
            iwirun = integer(r[3], "IWIRUN", ln) if len(r) > 3 else 0
            intact = integer(r[4], "INTACT", ln) if len(r) > 4 else 1
            if inilin not in (1, 2, 3) or iwirun not in (0, 1) or intact not in (0, 1):
                raise DeckError(f"line {ln}: INILIN/IWIRUN/INTACT out of range")
            fl = src.record(2, 3, "LD-2")
            rec3 = src.record(2, 3, "LD-3")
            if inilin in (1, 2) and rec3[1] <= 0:
                raise DeckError(f"line {src.line_number}: TENS/XHOR must be > 0")
            deck["lines"].append(
                dict(
                    n=n, lichar=lichar, inilin=inilin, iwirun=iwirun, intact=intact,
                    intact_given=len(r) > 4, fairlead=(fl[0], fl[1]),
                    brkstr=fl[2] if len(fl) > 2 else None, rec3=rec3,
                )
            )
        elif group == "LINE CHARACTERISTICS DATA":
            read_characteristic(src, deck)
        elif group == "BUOY DATA":
            r = src.record(2, 3, "BD-1")
            ln = src.line_number
            ib, nfz = integer(r[0], "IBUOY", ln), integer(r[1], "NFZ", ln)
            if not 1 <= nfz <= 6:
                raise DeckError(f"line {ln}: NFZ {nfz} outside 1..6")
            if len(r) > 2 and integer(r[2], "IBDTYP", ln) != 1:
                raise DeckError(f"line {ln}: IBDTYP must be 1")
            table = [src.record(2, 2, "BD-2") for _ in range(nfz)]
            zs = [t[0] for t in table]
            if any(b <= a for a, b in zip(zs, zs[1:])):
                raise DeckError(f"buoy {ib}: ZBUOY must increase")
            drag = src.record(5, 5, "BD-3")
            deck["buoys"][ib] = dict(z=np.array(zs), f=np.array([t[1] for t in table]), drag=drag)
        elif group == "THRUSTER DATA":
            text = src.text()
            nthr = integer(src.record(1, 1, "TD-2")[0], "NTHRUS", src.line_number)
            thrusters = []
            for i in range(nthr):
                t = src.record(7, 8, "TD-3")
                ln = src.line_number
                if integer(t[0], "ITHRUS", ln) != i + 1:
                    raise DeckError(f"line {ln}: thrusters must be numbered 1..NTHRUS")
                kind = integer(t[5], "ITHRTY", ln)
                control = integer(t[7], "ITHRDP", ln) if len(t) > 7 else 1
                if kind not in (1, 2) or control not in (1, 2):
                    raise DeckError(f"line {ln}: ITHRTY/ITHRDP out of range")
                if not (0.0 <= t[3] <= t[6]) or t[6] <= 0:
                    raise DeckError(f"line {ln}: need 0 <= TFORCE <= FTMAX, FTMAX > 0")
                thrusters.append(dict(pos=(t[1], t[2]), force=t[3], dir=t[4], kind=kind,
                                      cap=t[6], control=control, given=len(t) > 7))
            deck["thrusters"] = dict(text=text, list=thrusters)
        elif group == "AUTOMATIC THRUSTER ASSISTANCE DATA":
            text = src.text()
            gp = [src.record(3, 3, "AT-2..4") for _ in range(3)]
            gv = [src.record(3, 3, "AT-5..7") for _ in range(3)]
            target = src.record(3, 3, "AT-8")
            ref = src.record(2, 2, "AT-9")
            cf = src.record(3, 3, "AT-10")
            mask = [integer(v, "MASK", src.line_number) for v in src.record(3, 3, "AT-11")]
            hp = integer(src.record(1, 1, "AT-12")[0], "IHPRTY", src.line_number)
            if any(m not in (0, 1) for m in mask) or hp not in (0, 1):
                raise DeckError("ATA: MASK and IHPRTY are 0 or 1")
            deck["ata"] = dict(text=text, gp=gp, gv=gv, target=target, ref=ref, cf=cf,
                               mask=mask, ihprty=hp)
        elif group == "CURVE DATA":
            text = src.text()
            r = src.record(2, 2, "CD-2")
            nnod = integer(r[0], "NNOD", src.line_number)
            coord = str(r[1]).upper()
            if not 2 <= nnod <= 500 or coord not in ("GLOBAL", "LOCAL"):
                raise DeckError(f"line {src.line_number}: NNOD or CHCOOR invalid")
            nodes = []
            for i in range(nnod):
                nd = src.record(4, 4, "CD-3")
                if integer(nd[0], "INOD", src.line_number) != i + 1:
                    raise DeckError(f"line {src.line_number}: nodes must be numbered 1..NNOD")
                nodes.append(nd[1:])
            deck["curves"].append(dict(text=text, coord=coord, nodes=nodes))
    check_references(deck)
    return deck


def read_characteristic(src: Lines, deck: dict):
    first = src.record(1, 1, "LC-1")
    lichar = integer(first[0], "LICHAR", src.line_number)
    if lichar != len(deck["chars"]) + 1:
        raise DeckError(f"line {src.line_number}: LICHAR must run from 1 in increasing order")
    r = src.record(1, 3, "LC-2")
    linpty = integer(r[0], "LINPTY", src.line_number)
    npocha = integer(r[1], "NPOCHA", src.line_number) if len(r) > 1 else 40
    nvl = integer(r[2], "NVL", src.line_number) if len(r) > 2 else 1
    if linpty not in (1, 2, 3) or not 3 <= npocha <= 40 or nvl not in (1, 2):
        raise DeckError(f"line {src.line_number}: LINPTY/NPOCHA/NVL out of range")
    ch = dict(n=lichar, linpty=linpty, npocha=npocha, nvl=nvl, nvl_given=len(r) > 2)
    if linpty == 1:
        if nvl != 1:
            raise DeckError("NVL must be 1 with LINPTY 1 (A-03)")
        rows = [src.record(5, 7, "LC-3") for _ in range(npocha)]
        width = {len(row) for row in rows}
        if width not in ({7}, {5}):
            raise DeckError(f"characteristic {lichar}: all rows must have 7 (or all 5) items")
        table = np.array(rows)
        if np.any(np.diff(table[:, 0]) <= 0) or np.any(table[:, 1:] < 0):
            raise DeckError(f"characteristic {lichar}: XLLC must increase, tensions >= 0")
        if table.shape[1] == 7:
            err = np.abs(np.hypot(table[:, 2], table[:, 4]) - table[:, 1])
            if err.max() > 0.05:
                raise DeckError(f"characteristic {lichar}: TENSLC^2 != TXLC^2 + TZLC^2")
        ch["table"] = table
        deck["chars"][lichar] = ch
        return
    r = src.record(1, 3, "LC-4")
    nseg = integer(r[0], "NSEG", src.line_number)
    ch["ibotco"] = integer(r[1], "IBOTCO", src.line_number) if len(r) > 1 else 1
    ch["icurli"] = integer(r[2], "ICURLI", src.line_number) if len(r) > 2 else 0
    r = src.record(3, 5, "LC-5")
    ch.update(anbot=r[0], tpx3=r[1], x3ganc=r[2], tmax=r[3] if len(r) > 3 else 6000.0,
              fric=r[4] if len(r) > 4 else 1.0)
    segs = []
    for i in range(nseg):
        a = src.record(7, 8, "LC-6")
        ln = src.line_number
        if integer(a[0], "ISEG", ln) != i + 1:
            raise DeckError(f"line {ln}: ISEG must be 1..NSEG (block form)")
        if integer(a[1], "IELTYP", ln) != 0:
            raise DeckError(f"line {ln}: IELTYP must be 0")
        nea = integer(a[5], "NEA", ln)
        if not 1 <= nea <= 10 or a[4] <= 0 or a[6] <= 0 or integer(a[2], "NEL", ln) < 1:
            raise DeckError(f"line {ln}: NEA, SLENG, BRKSTR or NEL out of range")
        segs.append(dict(nel=int(a[2]), ibuoy=integer(a[3], "IBUOY", ln), sleng=a[4], nea=nea,
                         brkstr=a[6], istrain=integer(a[7], "ISTRAIN", ln) if len(a) > 7 else 1))
        if i == 0 and nseg > 1:
            # block form: the next record is segment 2's LC-6 (A-05); interleaved is not used here
            nxt = src.items[src.pos][1].split()
            if float(nxt[0]) != 2:
                raise DeckError(f"line {ln}: the deck uses the block form for segments")
    for i, s in enumerate(segs):
        b = src.record(8, 8, "LC-7")
        ln = src.line_number
        if integer(b[0], "ISEG", ln) != i + 1:
            raise DeckError(f"line {ln}: LC-7 ISEG must equal the LC-6 number")
        s.update(dia=b[1], emod=b[2], emfact=b[3], uwiw=b[4], watfac=b[5], cdn=b[6], cdl=b[7])
        if b[1] <= 0 or b[3] <= 0 or b[5] <= 0 or b[6] < 0 or b[7] < 0:
            raise DeckError(f"line {ln}: DIA, EMFACT, WATFAC > 0 and CDN, CDL >= 0")
        if s["nea"] > 1:
            pts = np.array([src.record(2, 2, "LC-8") for _ in range(s["nea"])])
            if np.any(np.diff(pts[:, 1]) <= 0) or np.any(np.diff(pts[:, 0]) <= 0):
                raise DeckError(f"segment {i + 1}: stress and strain must increase")
            if pts[0, 0] != 0 or pts[0, 1] != 0:
                raise DeckError(f"segment {i + 1}: the curve should start at (0, 0)")
            s["curve"] = pts
    ch["segments"] = segs
    deck["chars"][lichar] = ch


def check_references(deck: dict):
    numbers = [b for b in deck["buoys"]]
    if numbers != list(range(1, len(numbers) + 1)):
        raise DeckError("BUOY DATA must be numbered consecutively from 1")
    seen = set()
    for ln in deck["lines"]:
        if ln["n"] in seen or not 1 <= ln["n"] <= 100:
            raise DeckError(f"line {ln['n']}: ILINE must be unique and in 1..100")
        seen.add(ln["n"])
        if ln["lichar"] not in deck["chars"]:
            raise DeckError(f"line {ln['n']}: characteristic {ln['lichar']} not defined")
    for ch in deck["chars"].values():
        for i, s in enumerate(ch.get("segments", [])):
            if s["ibuoy"] and s["ibuoy"] not in deck["buoys"]:
                raise DeckError(f"characteristic {ch['n']}: buoy {s['ibuoy']} not defined")
            if s["ibuoy"] and i == 0:
                raise DeckError(f"characteristic {ch['n']}: a buoy on segment 1 sits on the anchor")
    if sum(len(c.get("segments", [])) for c in deck["chars"].values()) > 200:
        raise DeckError("more than 200 segments in the system")


# ----------------------------------------------------------------------------------------------
# Physics


def model(ch: dict, deck: dict) -> cat.Line:
    segments = []
    for s in ch["segments"]:
        area = s["emfact"] * math.pi * s["dia"] ** 2 / 4.0
        curve = None
        if s["nea"] > 1:
            pts = s["curve"]
            curve = (pts[:, 0] * KN * area, pts[:, 1])
        load = None
        if s["ibuoy"]:
            b = deck["buoys"][s["ibuoy"]]
            if len(b["z"]) == 1:
                load = (lambda f: (lambda z: f))(b["f"][0] * KN)
            else:
                load = (lambda zz, ff: (lambda z: float(np.interp(z, zz, ff)) * KN))(b["z"], b["f"])
        segments.append(
            cat.Segment(length=s["sleng"], w=s["uwiw"] * KN, mbl=s["brkstr"] * KN,
                        EA=None if curve is not None else s["emod"] * KN * area, curve=curve,
                        load=load)
        )
    fairlead_depth = deck["vessel"]["x3"] + ch["tpx3"]
    return cat.Line(segments, fairlead_depth, ch["x3ganc"], slope=math.radians(ch["anbot"]),
                    friction=ch["fric"])


def rotation(heading: float) -> np.ndarray:
    c, s = math.cos(heading), math.sin(heading)
    return np.array([[c, -s], [s, c]])


def solve_line(ln: dict, deck: dict) -> dict:
    v = deck["vessel"]
    origin = np.array([v["x1"], v["x2"]])
    fl_local = np.array(ln["fairlead"])
    fl_global = origin + rotation(v["heading"]) @ fl_local
    ch = deck["chars"][ln["lichar"]]
    out = dict(n=ln["n"], lichar=ln["lichar"], inilin=ln["inilin"])
    if ln["inilin"] == 3:
        anchor = np.array(ln["rec3"][:2])
        d = anchor - fl_global
        distance = float(np.hypot(*d))
        azimuth = math.atan2(d[1], d[0])
        alfa = math.degrees(azimuth - v["heading"]) % 360.0
    else:
        alfa = ln["rec3"][0]
        azimuth = v["heading"] + math.radians(alfa)
    out["alfa"] = alfa
    if ch["linpty"] == 1:
        t = ch["table"]
        x, tens, tx, tz, susp, ta = t[:, 0], t[:, 1], t[:, 2], t[:, 4], t[:, 5], t[:, 6]
        if ln["inilin"] == 1:
            distance = float(PchipInterpolator(tens, x)(ln["rec3"][1]))
        elif ln["inilin"] == 2:
            distance = ln["rec3"][1]
        at = lambda col: float(PchipInterpolator(x, col)(distance))
        out.update(T=at(tens), H=at(tx), V=at(tz), x=distance, suspended=at(susp),
                   grounded=None, anchor_tension=at(ta), td=None,
                   seg_max=[at(tens)], seg_mbl=[ln["brkstr"]], loads={}, warnings=[],
                   joints={})
    else:
        line = model(ch, deck)
        if ln["inilin"] == 1:
            s = cat.solve_tension(line, ln["rec3"][1] * KN)
        else:
            if ln["inilin"] == 2:
                distance = ln["rec3"][1]
            s = cat.solve_distance(line, distance)
        out.update(T=s.tension / KN, H=s.H / KN, V=s.V / KN, x=s.x, suspended=s.suspended,
                   grounded=s.grounded_stretched, anchor_tension=s.anchor_tension / KN,
                   td=s.touchdown_segment, seg_max=[t / KN for t in s.segment_max_tension],
                   seg_mbl=[seg["brkstr"] for seg in ch["segments"]],
                   loads={k: (d, f / KN) for k, (d, f) in s.load_depths.items()},
                   warnings=list(s.warnings), joints=s.joint_heights(line))
        if s.touchdown_segment == 0:
            out["warnings"].append("no line on the seabed (anchor uplift)")
        elif s.touchdown_segment != 1:
            out["warnings"].append("touchdown above the bottom segment")
    direction = np.array([math.cos(azimuth), math.sin(azimuth)])
    anchor = fl_global + out["x"] * direction
    out["anchor"] = anchor
    out["anchor_radius"] = float(np.hypot(*(anchor - origin)))
    out["fairlead_global"] = fl_global
    out["force_global"] = out["H"] * direction  # pull of the line on the vessel, kN
    out["util"] = [t / (m / SAFETY_FACTOR) for t, m in zip(out["seg_max"], out["seg_mbl"])]
    if max(out["util"]) > 1.0:
        out["warnings"].append("tension above MBL/1.67")
    return out


def main(argv):
    path = argv[1] if len(argv) > 1 else DEFAULT_DECK
    try:
        deck = read_deck(path)
    except DeckError as e:
        print(f"FORMAT ERROR: {e}")
        return 2
    v = deck["vessel"]
    nline = len(deck["lines"])
    print(f"deck: {os.path.relpath(path)}")
    print(f"read: {nline} lines, {len(deck['chars'])} characteristics, {len(deck['buoys'])} "
          f"buoys, {len(deck['thrusters']['list'])} thrusters, ATA, {len(deck['curves'])} curves;"
          " format rules of formats.md 1-2 hold")
    print(f"vessel origin ({v['x1']:.1f}, {v['x2']:.1f}) m, heading "
          f"{math.degrees(v['heading']):.1f} deg; g = {cat.G} m/s2")
    print()
    header = ("line char ini   ALFA   T_top      H      V   X_hor  R_anch  L_susp  L_grnd"
              "  T_anch  max T/(MBL/1.67)")
    print(header)
    print("                  deg      kN     kN     kN       m       m       m       m"
          "      kN  per segment, anchor first")
    results = []
    total = np.zeros(2)
    moment = 0.0
    origin = np.array([v["x1"], v["x2"]])
    problems = 0
    for ln in deck["lines"]:
        r = solve_line(ln, deck)
        results.append(r)
        total += r["force_global"]
        arm = r["fairlead_global"] - origin
        moment += arm[0] * r["force_global"][1] - arm[1] * r["force_global"][0]
        grounded = "table" if r["grounded"] is None else f"{r['grounded']:7.1f}"
        util = " ".join(f"{u:4.2f}" for u in r["util"])
        print(f"{r['n']:4d} {r['lichar']:4d} {r['inilin']:3d} {r['alfa']:6.1f} {r['T']:7.1f}"
              f" {r['H']:6.1f} {r['V']:6.1f} {r['x']:7.1f} {r['anchor_radius']:7.1f}"
              f" {r['suspended']:7.1f} {grounded:>7} {r['anchor_tension']:7.1f}  {util}")
    print()
    for r in results:
        if r["joints"]:
            heights = ", ".join(f"{k - 1}/{k}: {h:.1f}" for k, h in sorted(r["joints"].items()))
            print(f"line {r['n']}: joints above the seabed (segments k-1/k), m: {heights}")
    for r in results:
        for k, (depth, force) in sorted(r["loads"].items()):
            kind = "buoy" if force < 0 else "clump"
            print(f"line {r['n']}: {kind} at the lower end of segment {k}: depth {depth:.1f} m,"
                  f" force {force:.1f} kN")
        for w in r["warnings"]:
            print(f"line {r['n']}: PROBLEM: {w}")
            problems += 1
    local = rotation(v["heading"]).T @ total
    print()
    print("T_top, H, V: fairlead tension and its components; X_hor: fairlead-anchor horizontal")
    print("distance; R_anch: anchor distance from the vessel origin; L_susp, L_grnd: stretched")
    print("length suspended and on the seabed; T_anch: anchor tension (seabed friction included)")
    print(f"sum of the horizontal line forces on the vessel: surge {local[0]:.1f} kN, sway "
          f"{local[1]:.1f} kN, yaw {moment:.0f} kN*m (vessel axes)")
    print(f"anchor radius {min(r['anchor_radius'] for r in results):.0f}.."
          f"{max(r['anchor_radius'] for r in results):.0f} m; all lines have chain on the "
          f"seabed: {all(r['grounded'] is None or r['grounded'] > 0 for r in results)}")
    print("result:", "OK" if problems == 0 else f"{problems} PROBLEM(S)")
    return 0 if problems == 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
