#!/usr/bin/env bash
# `hawser forces` on a case whose only force is a fixed force: the table and the JSON carry the
# hand-computed vessel-axes components (see the case file).
set -u
hawser=$1
case_file=$2
fail() { echo "$1"; exit 1; }
json=$("$hawser" forces "$case_file" --json) || fail "forces --json failed"
python3 - "$json" <<'PY' || fail "wrong fixed force"
import json, math, sys
d = json.loads(sys.argv[1])
assert d["order"] == ["surge", "sway", "yaw"], d["order"]
c, s = math.cos(math.radians(20)), math.sin(math.radians(20))
expected = [100e3 * c, -100e3 * s, 50e3 + 10 * (-100e3 * s)]
# Rotations of exact inputs: agreement to rounding, 1e-9 relative.
for got, want in zip(d["sources"]["fixed"], expected):
    assert abs(got - want) <= 1e-9 * 1e5, (got, want)
assert d["sources"]["wind"] is None and d["sources"]["wave_drift"] is None
# The example's thrusters (manual ones and the ATA) add their row; the total is the sum and its
# direction the global bearing of the total (heading 20 deg).
total = [f + t for f, t in zip(d["sources"]["fixed"], d["sources"]["thrusters"])]
assert all(abs(a - b) <= 1e-9 * 1e6 for a, b in zip(total, d["total"])), (total, d["total"])
north, east = c * total[0] - s * total[1], s * total[0] + c * total[1]
assert abs(math.atan2(east, north) % (2 * math.pi) - d["direction"]) < 1e-11
assert d["warnings"], "the missing vessel must be mentioned"
PY
text=$("$hawser" forces "$case_file" 2> /dev/null) || fail "forces failed"
grep -q "Fixed force  *94.0  *-34.2  *-292.0" <<< "$text" ||
    fail "table row: $text"
echo "ok"
