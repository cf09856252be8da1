#!/usr/bin/env bash
# `hawser equilibrium`, `stiffness` and `restoring` on the example case: the equilibrium balances,
# and the stiffness agrees with central differences of the restoring force.
set -u
hawser=$1
case_file=$2
fail() { echo "$1"; exit 1; }
eq=$("$hawser" equilibrium "$case_file" --json) || fail "equilibrium failed: $eq"
k=$("$hawser" stiffness "$case_file" --json) || fail "stiffness failed"
# Offsets of +-0.5 m along the heading (20 deg) are pure surge.
r=$("$hawser" restoring "$case_file" --direction 20 --offsets=-0.5,0.5 --json) || fail "restoring failed"
python3 - "$eq" "$k" "$r" <<'PY' || fail "inconsistent statics"
import json, sys
eq, k, r = (json.loads(a) for a in sys.argv[1:4])
assert eq["converged"], eq["message"]
# Converged Newton on a 3 MN load: the residual is far below a newton.
assert eq["residual"] < 1.0, eq["residual"]
assert all(abs(f) < 1.0 for f in eq["forces"]["total"]), eq["forces"]["total"]
assert len(eq["lines"]) == 12 and all(l["safety_factor"] > 1 for l in eq["lines"])
assert k["order"] == ["surge", "sway", "yaw"] and len(k["stiffness"]) == 3
# Central difference over 1 m of a catenary system: second-order error ~ K'' h^2, 0.1 % here.
fd = -(r["force"][1][0] - r["force"][0][0]) / 1.0
k11 = k["stiffness"][0][0]
assert abs(fd - k11) < 1e-3 * k11, (fd, k11)
assert len(r["lines"]) == 12 and len(r["lines"][0]["tension"]) == 2
PY
csv=$("$hawser" transient "$case_file" --break 12 --duration 10 --csv) || fail "transient failed"
python3 - "$csv" <<'PY' || fail "wrong transient series"
import sys
rows = [r.split(",") for r in sys.argv[1].strip().splitlines()]
assert rows[0][:4] == ["time_s", "x1_m", "x2_m", "heading_deg"] and len(rows[0]) == 19, rows[0]
assert rows[0][16:] == ["point_x1_m", "point_x2_m", "point_x3_m"], rows[0]
assert [float(r[0]) for r in rows[1:]] == [0, 2, 4, 6, 8, 10]
assert all(float(r[15]) == 0.0 for r in rows[1:]), "the broken line 12 must carry nothing"
PY
"$hawser" equilibrium "$case_file" | grep -q "LINE TENSIONS AT EQUILIBRIUM" || fail "no line table"
echo "ok"
