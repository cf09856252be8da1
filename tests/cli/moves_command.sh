#!/usr/bin/env bash
# `hawser move`, `--broken`, `--reference-point`, `restoring --yaw` and the transient's point
# results on the example case: a zero move changes nothing, a winch move keeps tensions far
# better than a locked one and runs the projections, a reset keeps what INILIN says, bad
# requests exit 2 with a message, and the moved state written as a mooring file reads back.
set -u
hawser=$1
case_file=$2
work=$3
mkdir -p "$work"
fail() { echo "$1"; exit 1; }

locked0=$("$hawser" move "$case_file" --by 0,0,0 --json) || fail "zero move failed: $locked0"
locked=$("$hawser" move "$case_file" --by 5,0,0 --locked --json) || fail "locked move failed"
winch=$("$hawser" move "$case_file" --by 5,0,0 --winches --json) || fail "winch move failed"
reset=$("$hawser" move "$case_file" --by 30,-20,5 --reset --json) || fail "reset failed"
python3 - "$locked0" "$locked" "$winch" "$reset" <<'PY' || fail "inconsistent moves"
import json, math, sys
zero, locked, winch, reset = (json.loads(a) for a in sys.argv[1:5])
for m in (zero, locked, winch, reset):
    assert m["converged"], m["message"]
    assert len(m["lines"]) == 12
# A zero move: the same solves at the same pose, equal to rounding.
for l in zero["lines"]:
    assert abs(l["tension_after"] - l["tension_before"]) <= 1e-9 * l["tension_before"], l
assert winch["mode"] == "winches running" and locked["mode"] == "winches locked"
for l in winch["lines"]:
    # IWIRUN = 0 on lines 10-12: they keep their length; the others haul in the projection.
    expected = 0.0 if l["line"] >= 10 else l["projection"]
    assert abs(l["winch_change"] - expected) < 1e-9, l
    assert abs(l["winch_run"] - expected) < 1e-9, l
# Lines winched: their tension moves far less than with the winches locked (5 m along north
# changes a tension by tens of kN locked; the winch keeps it to a few kN on this make-up).
for w, k in zip(winch["lines"], locked["lines"]):
    if w["line"] >= 10 or abs(w["projection"]) < 1.0:
        continue
    dw = abs(w["tension_after"] - w["tension_before"])
    dk = abs(k["tension_after"] - k["tension_before"])
    assert dw < 0.2 * dk, (w["line"], dw, dk)
# Reset: INILIN 1 keeps the tension (lines 1-4, 6-8, 10), INILIN 2 the distance (5, 11),
# INILIN 3 the anchor (9, 12); the tension solve closes to 1e-10 of the length.
for l in reset["lines"]:
    n = l["line"]
    if n in (9, 12):
        assert l["anchor_after"] == l["anchor_before"], l
    elif n in (5, 11):
        assert abs(l["distance_after"] - l["distance_before"]) < 1e-6, l
    else:
        assert abs(l["tension_after"] - l["tension_before"]) < 1e-6 * l["tension_before"], l
p0, p1 = reset["pose_before"], reset["pose_after"]
assert abs(p1["x1"] - p0["x1"] - 30) < 1e-9 and abs(math.degrees(p1["heading"] - p0["heading"]) - 5) < 1e-9
PY

# Bad requests: exit 2 and a message naming what is wrong.
expect2() {
    local out
    out=$("$hawser" "$@" 2>&1)
    local rc=$?
    [ $rc -eq 2 ] || fail "expected exit 2 from '$*', got $rc: $out"
    echo "$out" | grep -qiF -- "$expect" || fail "'$*' does not say '$expect': $out"
}
expect="comma-separated" expect2 move "$case_file" --to 1,2
expect="--to or the move with --by" expect2 move "$case_file"
expect="no such line" expect2 equilibrium "$case_file" --broken 99
expect="line 1:" expect2 move "$case_file" --by 3000,0,0 --winches
expect="X1, X2 and the heading" expect2 move "$case_file" --by 0,0,1,0,0,0 --winches
# A move no line can follow: a clear error, not a crash.
out=$("$hawser" move "$case_file" --by 100000,0,0 --locked 2>&1)
rc=$?
[ $rc -eq 1 ] || [ $rc -eq 2 ] || fail "far locked move: exit $rc: $out"
echo "$out" | grep -q "line 1[0-2] has no solution after the move" ||
    fail "far move does not name the lines: $out"

# Broken line and reference point in the equilibrium.
eq=$("$hawser" equilibrium "$case_file" --broken 12 --reference-point 10,0,0 --json) ||
    fail "equilibrium with line 12 broken failed"
python3 - "$eq" <<'PY' || fail "wrong broken-line equilibrium"
import json, math, sys
eq = json.loads(sys.argv[1])
assert eq["converged"], eq["message"]
l12 = [l for l in eq["lines"] if l["line"] == 12][0]
assert not l12["intact"]
rp = eq["reference_point"]
p = eq["pose"]
# The point 10 m ahead of the origin: X = p + Rz(heading) (10, 0, 0).
assert abs(rp["position"][0] - (p["x1"] + 10 * math.cos(p["heading"]))) < 1e-9, rp
assert abs(rp["position"][1] - (p["x2"] + 10 * math.sin(p["heading"]))) < 1e-9, rp
assert abs(rp["horizontal_offset"] - math.hypot(*rp["offset"][:2])) < 1e-12
PY
"$hawser" equilibrium "$case_file" --broken 12 | grep -q "REFERENCE POINT" ||
    fail "no reference point block (the ATA's reference point is the default)"

# Yaw restoring: turning the vessel is resisted.
yaw=$("$hawser" restoring "$case_file" --yaw=-2,0,2 --json) || fail "yaw restoring failed"
python3 - "$yaw" <<'PY' || fail "wrong yaw restoring"
import json, math, sys
y = json.loads(sys.argv[1])
m = [f[2] for f in y["force"]]
# The rotations in rad, as given in degrees: agreement to rounding.
assert all(abs(r - math.radians(d)) < 1e-15 for r, d in zip(y["rotation"], (-2, 0, 2))), y["rotation"]
assert m[2] - m[1] < 0 and m[0] - m[1] > 0, m
PY
"$hawser" restoring "$case_file" --yaw 0:4:2 --csv | head -1 | grep -q "^rotation_deg,surge_N,sway_N,yaw_Nm" ||
    fail "no yaw CSV"

# Transient: the point's results and the last position kept as a mooring file.
tr=$("$hawser" transient "$case_file" --break 12 --duration 20 --point 50,0,0 --direction 180 \
    --fixed-point 0,0,0 --keep-final "$work/final.mim") || fail "transient failed"
echo "$tr" | grep -q "TRANSIENT MOTION OF POINT" || fail "no point block"
lines=$("$hawser" line "$work/final.mim" --json) || fail "the kept mooring file does not read"
python3 - "$lines" <<'PY' || fail "wrong kept state"
import json, sys
lines = json.loads(sys.argv[1])["lines"]
assert len(lines) == 12, len(lines)
PY
grep -q "^12 4 3 0 0" "$work/final.mim" || grep -Eq "^ *12 +4 +3 +0 +0" "$work/final.mim" ||
    fail "line 12 is not written broken (INTACT = 0)"
echo "ok"
