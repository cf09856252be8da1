#!/usr/bin/env bash
# The menu program's curve and distance items (semi400_distances.mac, in batch on the shipped
# example): the distance of lines 1 and 2 in the report file is the command line's; the table of
# every pair is written; the line geometry files hold the lines asked as GLOBAL CURVE DATA and
# read back by SYSTEM READ's CURVE DATA, where line 4 at the equilibrium lies on its own stored
# geometry (distance 0).
set -u
. "$(dirname "$0")/session.sh"
session_folder "$example/mooring.mim" "$example/vessel.mos" "$example/case.toml" \
    "$here/semi400_distances.mac"
run_batch '@DO semi400_distances\n'
[ -f DIST.REP ] || fail "no report file"
grep -q "Option not available yet" screen.txt && {
    grep -n -B3 "Option not available yet" screen.txt | head; fail "an item is not available"; }
[ "$(grep -c '^ \* DISTANCE CALCULATION \*' DIST.REP)" -eq 3 ] || fail "not 3 distance blocks"
grep -q '^ \* LEAST ABSOLUTE DISTANCE BETWEEN LINES (m) \*' DIST.REP || fail "no distance matrix"
grep -q 'Minimum vertical distance' DIST.REP || fail "no vertical distance"
# The geometry files: CURVE DATA groups of the lines asked, END last.
[ "$(grep -c '^CURVE DATA' LINES1.DAT)" -eq 3 ] || fail "LINES1.DAT does not hold 3 curves"
[ "$(grep -c '^CURVE DATA' LINES2.DAT)" -eq 2 ] || fail "LINES2.DAT does not hold 2 curves"
[ "$(tail -1 LINES2.DAT)" = "END" ] || fail "LINES2.DAT does not end with END"
# 0 = all: every line with a shape (line 8 is a direct table), more than MIMOSA's 10, noted.
[ "$(grep -c '^CURVE DATA' LINESALL.DAT)" -eq 11 ] || fail "LINESALL.DAT does not hold 11 curves"
grep -q "note: 11 curves, where MIMOSA reads 10" screen.txt || fail "no note of MIMOSA's 10 curves"
grep -q "Line geometry written: 2 lines as CURVE DATA to LINES2.DAT" DIST.REP ||
    fail "the geometry file is not named in the report"
grep -q "Curve data read: 2 curves" screen.txt || fail "the curves were not read"
"$hawser" distances case.toml --json > cli.json 2> /dev/null || fail "hawser distances"
/usr/bin/python3 - DIST.REP cli.json <<'PY' || fail "the report's distances are not the CLI's"
import json, re, sys
report = open(sys.argv[1]).read()
cli = json.load(open(sys.argv[2]))
found = [float(x) for x in re.findall(r"Minimum absolute distance \.+ :\s+(-?[\d.]+) m", report)]
assert len(found) == 2, found
pair = next(p for p in cli["line_pairs"] if p["first"] == {"line": 1} and p["second"] == {"line": 2})
# The report prints F8.2: agreement to half a unit of the last digit.
assert abs(found[0] - pair["distance"]) <= 0.005 + 1e-9, (found[0], pair["distance"])
# Line 4 at the equilibrium against its stored geometry at the equilibrium: on it, to the
# file's 6 significant digits (some millimetres at a thousand metres).
assert found[1] <= 0.01, found[1]
print(f"distances: lines 1-2 {found[0]:.2f} m (CLI {pair['distance']:.3f} m); line 4 on its "
      f"stored geometry ({found[1]:.2f} m)")
PY
# The stored equilibrium geometry is what the command line writes at the equilibrium.
"$hawser" distances case.toml --at-equilibrium --curves LINES2.DAT --json > cli-eq.json \
    2> /dev/null || fail "hawser distances --at-equilibrium --curves"
/usr/bin/python3 - cli-eq.json <<'PY' || fail "the stored geometry is not the equilibrium's"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["at_equilibrium"] and len(d["curves"]) == 2, d["curves"]
for line, curve in ((1, 1), (4, 2)):
    p = next(p for p in d["line_curves"] if p["first"] == {"line": line} and p["second"] == {"curve": curve})
    # 6 significant digits of coordinates of about a thousand metres: some millimetres.
    assert p["distance"] <= 0.01, p
PY
echo "OK: distance items, line geometry files and CURVE DATA"
