#!/usr/bin/env bash
# `hawser equilibrium`, `stiffness` and `restoring` on the example case: the equilibrium balances,
# and the stiffness, in vessel and in global axes, agrees with central differences of the
# restoring force.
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
# Global axes: the linearisation of the inertial-axes force of lines and thrusters. Columns by
# central differences of the restoring curves (vessel-axes forces turned by the heading):
# +-0.5 m north and east, +-0.05 deg of heading.
kg=$("$hawser" stiffness "$case_file" --axes global --json) || fail "stiffness --axes global failed"
north=$("$hawser" restoring "$case_file" --direction 0 --offsets=-0.5,0.5 --json) || fail "restoring N"
east=$("$hawser" restoring "$case_file" --direction 90 --offsets=-0.5,0.5 --json) || fail "restoring E"
yaw=$("$hawser" restoring "$case_file" --yaw=-0.05,0.05 --json) || fail "restoring yaw"
python3 - "$eq" "$kg" "$north" "$east" "$yaw" <<'PY' || fail "inconsistent global stiffness"
import json, math, sys
eq, kg, north, east, yaw = (json.loads(a) for a in sys.argv[1:6])
heading = math.radians(20.0)  # the example's initial heading
assert kg["order"] == ["surge", "sway", "yaw"], kg["order"]
K = kg["stiffness"]
def to_global(f, psi):
    c, s = math.cos(psi), math.sin(psi)
    return [c * f[0] - s * f[1], s * f[0] + c * f[1], f[2]]
def column(curve, h, psi_of):
    a, b = (to_global(f, psi_of(k)) for k, f in enumerate(curve["force"]))
    return [-(y - x) / (2 * h) for x, y in zip(a, b)]
fd = [column(north, 0.5, lambda k: heading), column(east, 0.5, lambda k: heading),
      column(yaw, math.radians(0.05), lambda k: heading + yaw["rotation"][k])]
# Central differences of a catenary system over 1 m (1.7e-3 rad): second-order error, 0.1 % of
# the scale sqrt(K_ii K_jj) here.
for j in range(3):
    for i in range(3):
        scale = math.sqrt(K[i][i] * K[j][j])
        assert abs(fd[j][i] - K[i][j]) < 1e-3 * scale, (i, j, fd[j][i], K[i][j])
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
json=$("$hawser" transient "$case_file" --break 12 --duration 10 --json) || fail "transient --json failed"
python3 - "$csv" "$json" <<'PY' || fail "transient JSON differs from its CSV"
import json, math, sys
rows = [r.split(",") for r in sys.argv[1].strip().splitlines()][1:]
j = json.loads(sys.argv[2])
assert j["converged"] and j["broken_lines"] == [12], (j["converged"], j["broken_lines"])
assert j["time"] == [float(r[0]) for r in rows]
# The CSV's %.9g of the same numbers: 9 significant digits.
for r, pose, x in zip(rows, j["pose"], j["point_track"]):
    assert math.isclose(float(r[1]), pose["x1"], rel_tol=1e-8, abs_tol=1e-9), (r[1], pose)
    assert math.isclose(float(r[3]), math.degrees(pose["heading"]), rel_tol=1e-8), (r[3], pose)
    assert math.isclose(float(r[16]), x[0], rel_tol=1e-8, abs_tol=1e-9), (r[16], x)
tensions = {l["line"]: l["tension"] for l in j["lines"]}
assert all(t == 0.0 for t in tensions[12])
most = max(max(t) for t in tensions.values())
assert j["max_tension"]["value"] == most, (j["max_tension"], most)
PY
"$hawser" equilibrium "$case_file" | grep -q "LINE TENSIONS AT EQUILIBRIUM" || fail "no line table"
echo "ok"
