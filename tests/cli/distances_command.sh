#!/usr/bin/env bash
# `hawser distances` on the shipped example: the JSON's keys, every pair of lines once with a
# positive distance symmetric in its points, each line against each curve, the text tables,
# --write-geometry read back by --curves (each line on its own stored geometry), and the exit
# codes: 0 answered, 1 the equilibrium not found, 2 bad input.
set -u
hawser=$1
case_file=$2
work=$3
fail() { echo "FAIL: $1"; exit 1; }
rm -rf "$work" && mkdir -p "$work" || fail "no work directory"
"$hawser" distances "$case_file" --json > "$work/here.json" || fail "distances --json"
"$hawser" distances "$case_file" --at-equilibrium --json --write-geometry "$work/lines.dat" \
    --lines 1,4,7 > "$work/there.json" || fail "distances --at-equilibrium --json"
"$hawser" distances "$case_file" --at-equilibrium --curves "$work/lines.dat" --kind horizontal \
    --json > "$work/back.json" || fail "distances --curves"
/usr/bin/python3 - "$work" <<'PY' || fail "wrong JSON"
import json, math, sys
work = sys.argv[1]
here, there, back = (json.load(open(f"{work}/{n}.json")) for n in ("here", "there", "back"))
for d in (here, there, back):
    assert set(d) >= {"converged", "status", "message", "warnings", "dof", "at_equilibrium", "kind",
                      "pose", "lines", "curves", "line_pairs", "line_curves"}, sorted(d)
    assert d["converged"] and d["status"] == "converged", d["message"]
assert not here["at_equilibrium"] and there["at_equilibrium"] and back["kind"] == "horizontal"
shaped = [l["line"] for l in here["lines"] if l["nodes"]]
assert len(shaped) == 11 and 8 not in shaped, shaped  # line 8: a direct table, no shape
assert "missing" in next(l for l in here["lines"] if l["line"] == 8)
assert len(here["line_pairs"]) == len(shaped) * (len(shaped) - 1) // 2
assert len(here["line_curves"]) == len(shaped) * len(here["curves"]) == 22
for p in here["line_pairs"]:
    a, b = p["first_point"]["point"], p["second_point"]["point"]
    # The distance is that of its two points (to the round-off of their coordinates).
    assert p["distance"] > 0 and abs(math.dist(a, b) - p["distance"]) < 1e-9, p
    assert p["first_point"]["along"] >= 0 and p["second_point"]["along"] >= 0, p
# The vessel moved to the equilibrium; the pipeline (GLOBAL) stayed, the deck (LOCAL) moved.
assert math.dist([here["pose"]["x1"], here["pose"]["x2"]],
                 [there["pose"]["x1"], there["pose"]["x2"]]) > 1
assert here["curves"][0]["nodes"] == there["curves"][0]["nodes"]
assert here["curves"][1]["nodes"] != there["curves"][1]["nodes"]
# The stored lines read back as curves 1..3: each line on its own curve, horizontally, to the
# file's 6 significant digits (some millimetres).
assert [c["axes"] for c in back["curves"]] == ["global"] * 3, back["curves"]
for line, curve in ((1, 1), (4, 2), (7, 3)):
    p = next(p for p in back["line_curves"]
             if p["first"] == {"line": line} and p["second"] == {"curve": curve})
    assert p["distance"] <= 0.01, p
print(f"distances: {len(here['line_pairs'])} pairs, least "
      f"{min(p['distance'] for p in here['line_pairs']):.1f} m")
PY
text=$("$hawser" distances "$case_file" 2> /dev/null) || fail "distances (text)"
for title in "DISTANCES BETWEEN MOORING LINES AND CURVES" "LEAST ABSOLUTE DISTANCE BETWEEN LINES (m)" \
    "CLOSEST POINTS OF THE LINES" "CURVES" "CLOSEST POINTS OF THE LINES AND THE CURVES"; do
    grep -q "^ \* $title \*" <<< "$text" || fail "no table $title"
done
grep -q "Line 8 left out: direct characteristic table" <<< "$text" || fail "line 8 not left out"
# Exit codes: bad input 2 (no case, a bad kind, a bad curve file), an equilibrium not found 1
# (every line broken and the ATA off: nothing holds the vessel in the storm).
"$hawser" distances "$work/none.toml" > /dev/null 2>&1
[ $? -eq 2 ] || fail "a missing case: not status 2"
"$hawser" distances "$case_file" --kind diagonal > /dev/null 2>&1
[ $? -eq 2 ] || fail "a bad --kind: not status 2"
printf 'CURVE DATA\nbad\n1 GLOBAL\n1 0 0 0\nEND\n' > "$work/bad.dat"
"$hawser" distances "$case_file" --curves "$work/bad.dat" > /dev/null 2> "$work/bad.txt"
[ $? -eq 2 ] || fail "a bad curve file: not status 2"
grep -q "bad.dat:3" "$work/bad.txt" || fail "the curve file's error is not located: $(cat "$work/bad.txt")"
# Every line with a shape (11 of 12: line 8 is a table) to a geometry file: more curves than
# MIMOSA's 10, said on the error stream; the file reads back with its 11 curves.
"$hawser" distances "$case_file" --write-geometry "$work/all.dat" > /dev/null 2> "$work/all.txt"
[ $? -eq 0 ] || fail "every line to a geometry file: not status 0: $(cat "$work/all.txt")"
[ "$(grep -c '^CURVE DATA' "$work/all.dat")" -eq 11 ] || fail "not 11 curves in the geometry file"
grep -q "MIMOSA reads 10" "$work/all.txt" || fail "no note of MIMOSA's 10 curves: $(cat "$work/all.txt")"
"$hawser" distances "$case_file" --curves "$work/all.dat" > /dev/null 2>&1 ||
    fail "the geometry file of every line does not read back"
"$hawser" distances "$case_file" --at-equilibrium --ata-off --broken 1,2,3,4,5,6,7,8,9,10,11,12 \
    > /dev/null 2>&1
[ $? -eq 1 ] || fail "no equilibrium: not status 1"
echo "ok"
