#!/usr/bin/env bash
# `hawser plot`: every plot of the shipped example writes a well-formed SVG (an <svg> root with
# paths) and a PNG (signature, IHDR size), the --data JSON has its series, the restoring data are
# the `hawser restoring` numbers in kN, and bad options are refused with exit code 2 naming them.
set -u
hawser=$1
case=$2
out=$3
fail() { echo "FAIL: $1"; exit 1; }
rm -rf "$out" && mkdir -p "$out"

run() { # name, then the plot's arguments
    local name=$1
    shift
    "$hawser" plot "$case" "$@" -o "$out/$name" --data "$out/$name.json" > "$out/$name.files" \
        2> "$out/$name.err" || fail "plot $* exited $?: $(cat "$out/$name.err")"
}
run layout layout
run plan plan --no-curves
run elevation elevation --plane 45
run profiles profiles
run characteristic characteristic --line 4
run restoring restoring --direction 180 --offsets 0:40:5
run yaw restoring --yaw=-10:10:2
run transient transient --break 12 --duration 60
run spectrum spectrum

/usr/bin/python3 - "$out" <<'PY' || fail "an SVG, PNG or data file is not what it should be"
import glob, json, os, struct, sys
import xml.etree.ElementTree as ET
out = sys.argv[1]
names = ["layout", "plan", "elevation", "profiles", "characteristic", "restoring", "yaw",
         "transient", "spectrum"]
for n in names:
    svg = f"{out}/{n}.svg"
    root = ET.parse(svg).getroot()  # raises on XML that is not well-formed
    assert root.tag.endswith("svg"), (svg, root.tag)
    paths = root.findall(".//{http://www.w3.org/2000/svg}path")
    assert len(paths) > 20, (svg, len(paths))
    png = open(f"{out}/{n}.png", "rb").read()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and png[12:16] == b"IHDR", n
    w, h = struct.unpack(">II", png[16:24])
    assert 500 <= w <= 10000 and 400 <= h <= 10000, (n, w, h)
    files = open(f"{out}/{n}.files").read().split()
    assert files == [f"{out}/{n}.svg", f"{out}/{n}.png"], files
    data = json.load(open(f"{out}/{n}.json"))
    assert data["panels"] and all(p["series"] for p in data["panels"]), n
    for p in data["panels"]:
        for s in p["series"]:
            assert len(s["x"]) == len(s["y"]), (n, s["name"])
layout = json.load(open(f"{out}/layout.json"))
assert [p["title"] for p in layout["panels"]][0] == "Horizontal projection"
assert sum(s["name"].startswith("line ") for s in layout["panels"][0]["series"]) == 12
PY

# The restoring plot's data are the restoring command's numbers, in kN.
"$hawser" restoring "$case" --direction 180 --offsets 0:40:5 --json > "$out/restoring-command.json" ||
    fail "hawser restoring failed"
/usr/bin/python3 - "$out" <<'PY' || fail "the restoring plot's data differ from hawser restoring"
import json, sys
out = sys.argv[1]
plot = json.load(open(f"{out}/restoring.json"))
command = json.load(open(f"{out}/restoring-command.json"))
series = {s["name"]: s for s in plot["panels"][0]["series"]}
surge = series["surge (vessel axes)"]
assert surge["x"] == command["offsets"], (surge["x"], command["offsets"])
for k, f in enumerate(command["force"]):
    # Both from one computation: only the division by 1000 separates them.
    assert abs(surge["y"][k] - f[0] / 1e3) <= 1e-9 * max(1, abs(f[0] / 1e3)), (k, surge["y"][k], f)
    assert abs(series["sway (vessel axes)"]["y"][k] - f[1] / 1e3) <= 1e-9 * max(1, abs(f[1] / 1e3))
lines = {s["name"]: s for s in plot["panels"][1]["series"]}
for l in command["lines"]:
    got = lines[f"line {l['line']}"]["y"]
    assert all(abs(g - t / 1e3) <= 1e-9 * max(1, t / 1e3) for g, t in zip(got, l["tension"])), l["line"]
PY

# One format by the extension; --data - prints the JSON alone.
"$hawser" plot "$case" profiles -o "$out/one.pdf" > /dev/null || fail "PDF output failed"
head -c 4 "$out/one.pdf" | grep -q "%PDF" || fail "the .pdf file is no PDF"
[ ! -e "$out/one.svg" ] || fail "an .pdf output wrote an SVG too"
"$hawser" plot "$case" profiles --data - | /usr/bin/python3 -c 'import json,sys; json.load(sys.stdin)' ||
    fail "--data - is not JSON alone"

# Bad options: exit code 2, the option named.
expect_bad() { # the option's name, then the arguments
    local option=$1
    shift
    local output status
    output=$("$hawser" plot "$case" "$@" -o "$out/bad.svg" 2>&1)
    status=$?
    [ "$status" -eq 2 ] || fail "plot $* exited $status, not 2: $output"
    grep -q -- "$option" <<< "$output" || fail "plot $*: '$option' not named: $output"
}
expect_bad "--line" characteristic
expect_bad "--line" characteristic --line 99
expect_bad "--line" profiles --line 99
expect_bad "--break" transient
expect_bad "--break" transient --break 99
expect_bad "--offsets" restoring --offsets 1:x
expect_bad "--direction" layout --direction 10
expect_bad "--dt" transient --break 12 --dt -1
expect_bad "what" nothing
output=$("$hawser" plot "$case" layout -o "$out/x.jpg" 2>&1)
[ $? -eq 2 ] && grep -q -- "-o" <<< "$output" || fail "a .jpg output must be refused: $output"
output=$("$hawser" plot "$case" layout -o "$out/no-such-dir/x.svg" 2>&1)
[ $? -eq 2 ] && grep -q "no-such-dir" <<< "$output" || fail "an unwritable file must be refused: $output"
echo "ok"
