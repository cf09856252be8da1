#!/usr/bin/env bash
# The menu program's DRAW items (semi400_draw.mac, in batch on the shipped example): every plot
# the session names ("Plot <n> written: ..." in the report file) exists; each SVG is well-formed
# XML with an <svg> root, each PNG starts with the PNG signature, each JSON is the figure's data
# with the run identification texts as its identification lines; the restoring curve's data are
# those of `hawser plot restoring --data`; appending to the report numbers the plots on. A wrong
# answer at a DRAW prompt in batch: status 1.
set -u
. "$(dirname "$0")/session.sh"
session_folder "$example/mooring.mim" "$example/vessel.mos" "$example/case.toml" \
    "$here/semi400_draw.mac"
run_batch '@DO semi400_draw\n'
[ -f DRAW.REP ] || fail "no report file"
grep -q "Option not available yet" screen.txt && {
    grep -n -B3 "Option not available yet" screen.txt | head; fail "a DRAW answer is not available"; }
# The plots written: 9 drawings, each with its data (and SVG, PNG when this build draws).
grep '^ Plot [0-9]* written: ' DRAW.REP | sed 's/^ Plot [0-9]* written: //' | tr ',' '\n' |
    sed 's/^ *//' | grep -v '^$' > files.txt
plots=$(grep -c '^ Plot [0-9]* written: ' DRAW.REP)
[ "$plots" -eq 9 ] || { cat DRAW.REP | grep Plot; fail "$plots plots named, not 9"; }
[ "$(grep -c 'Plot [0-9]* written: ' screen.txt)" -eq 9 ] || fail "the screen does not name 9 plots"
svgs=$(grep -c '\.svg$' files.txt)
pngs=$(grep -c '\.png$' files.txt)
[ "$(grep -c '\.json$' files.txt)" -eq 9 ] || fail "not 9 data files"
if grep -q "built without PLplot" screen.txt; then
    [ "$svgs" -eq 0 ] && [ "$pngs" -eq 0 ] || fail "drawings named in a build without PLplot"
else
    [ "$svgs" -eq 9 ] && [ "$pngs" -eq 9 ] || fail "$svgs SVG and $pngs PNG files, not 9 each"
fi
for what in plan elevation profile-4 characteristic-1 restoring restoring-yaw transient-track \
    transient-motion transient-tension-; do
    grep -q "^DRAW-plot-[0-9][0-9]-$what" files.txt || fail "no plot of $what"
done
/usr/bin/python3 - files.txt <<'PY' || fail "a plot file is not what its name says"
import json, sys, xml.etree.ElementTree as ET
ok = True
for name in open(sys.argv[1]).read().split():
    try:
        if name.endswith(".svg"):
            root = ET.parse(name).getroot()
            if not root.tag.endswith("svg"):
                raise ValueError("root element " + root.tag)
        elif name.endswith(".png"):
            with open(name, "rb") as f:
                if f.read(8) != b"\x89PNG\r\n\x1a\n":
                    raise ValueError("no PNG signature")
        else:
            figure = json.load(open(name))
            if figure["identification"] != ["Semisubmersible at 400 m", "Every DRAW item"]:
                raise ValueError("identification " + str(figure["identification"]))
            if not figure["panels"] or not any(s["x"] for p in figure["panels"] for s in p["series"]):
                raise ValueError("no data")
    except Exception as e:  # noqa: BLE001 - every failure is reported with its file
        print(f"{name}: {e}")
        ok = False
sys.exit(0 if ok else 1)
PY
# The restoring force curve (180 deg, 0 to 40 m in 8 steps) is the command line's.
"$hawser" plot case.toml restoring --direction 180 --offsets 0:40:5 --data cli_restoring.json \
    > /dev/null 2>&1 || fail "hawser plot restoring"
menu=$(grep -- '-restoring\.json$' files.txt)
/usr/bin/python3 - "$menu" cli_restoring.json <<'PY' || fail "the restoring curve differs from the CLI's"
import json, sys
menu, cli = (json.load(open(f)) for f in sys.argv[1:3])
# Same analysis on the same case: the numbers agree to rounding (1e-9 relative covers a
# different order of the same floating-point operations; the data are written with 17 digits).
def same(a, b):
    return abs(a - b) <= 1e-9 * max(1.0, abs(a), abs(b))
if menu["title"] != cli["title"] or len(menu["panels"]) != len(cli["panels"]):
    sys.exit("title or panels differ")
for p, q in zip(menu["panels"], cli["panels"]):
    if [s["name"] for s in p["series"]] != [s["name"] for s in q["series"]]:
        sys.exit("series differ in " + p["title"])
    for s, t in zip(p["series"], q["series"]):
        for axis in ("x", "y"):
            if len(s[axis]) != len(t[axis]) or not all(map(same, s[axis], t[axis])):
                sys.exit(f"{p['title']}, {s['name']}: {axis} differs")
print("restoring curve: as hawser plot --data")
PY
# The same session appending to DRAW.REP: its plots are numbered on from the first session's.
sed -e '0,/^N  *. Append/s/^N  *\(. Append.*\)/Y                   \1/' semi400_draw.mac > append.mac
echo "@DO append" | "$hawser" /BATCH=ON > append.txt 2>&1 || fail "the appending session failed"
grep -q '^ Plot 10 written: DRAW-plot-10-plan.svg' DRAW.REP || fail "appended plots not numbered on"
[ "$(grep -c '^ Plot [0-9]* written: ' DRAW.REP)" -eq 18 ] || fail "not 18 plots after appending"
# A wrong answer at a DRAW prompt in batch (a projection plane of 400 deg): status 1.
sed -e 's/^90 *.*Direction of projection plane.*/400                 '"'"' Direction of projection plane (deg)/' \
    -e 's/^DRAW\.REP$/WRONG.REP/' semi400_draw.mac > draw_wrong.mac
grep -q '^400 ' draw_wrong.mac && grep -q '^WRONG.REP$' draw_wrong.mac ||
    fail "no wrong answer in draw_wrong.mac"
echo "@DO draw_wrong" | "$hawser" /BATCH=ON > wrong.txt 2>&1
status=$?
[ "$status" -eq 1 ] || fail "wrong answer in batch: status $status, not 1"
grep -q "Error in batch mode" wrong.txt || fail "no batch error message"
grep -q "Value outside allowed range" wrong.txt || fail "no range message"
echo "OK: $plots plots ($svgs SVG, $pngs PNG), restoring data as the CLI's"
