#!/usr/bin/env bash
# `hawser optimise` on the shipped example: the minimax table and its JSON (the largest tension
# does not grow, the winched system rests where it was optimised), the least squares with the
# thrusters, and the exit codes: 1 when no set of tensions holds the vessel, 2 for input the
# command cannot take.
set -u
hawser=$1
case_file=$2
case_6dof=$3
fail() { echo "$1"; exit 1; }
json=$("$hawser" optimise "$case_file" --offset 10,0 --json) || fail "optimise --json failed"
python3 - "$json" <<'PY' || fail "wrong minimax JSON"
import json, sys
d = json.loads(sys.argv[1])
assert d["method"] == "minimax" and d["converged"], d["message"]
assert d["offset"] == [10.0, 0.0], d["offset"]
# The start is an equilibrium, so the optimum cannot be larger than the present largest tension
# (1e-6 relative: the LP's tolerance on the scaled problem, with margin).
assert d["largest_after"] <= d["largest_before"] * (1 + 1e-6), (d["largest_after"], d["largest_before"])
# The winched lines give the optimum at the position: the equilibrium stays within 1 cm (the
# equilibrium solver's tolerance) and each final tension is its optimum to 0.1 %.
assert d["equilibrium_shift"] < 0.01, d["equilibrium_shift"]
lines = d["lines"]
assert len(lines) == 12
for l in lines:
    assert abs(l["final_horizontal"] - l["optimum"]) <= 1e-3 * l["optimum"], l
    if not l["free"]:
        assert l["winch_change"] == 0.0, l
assert not lines[11]["free"], "line 12 has IWIRUN = 0"
# 10 m north with the heading 20 deg stretches line 5 (anchor 155 deg from north) and slackens
# line 11 (335 deg) by about 9 m: their tensions at the offset differ from the static ones by far
# more than 0.1 %.
south, north = lines[4], lines[10]
assert south["line"] == 5 and north["line"] == 11
assert south["offset_optimum"] > south["optimum"] * (1 + 1e-3), south
assert north["offset_optimum"] < north["optimum"] * (1 - 1e-3), north
PY
text=$("$hawser" optimise "$case_file") || fail "optimise failed"
grep -q "\* OPTIMUM LINE TENSIONS \*" <<< "$text" || fail "no title: $text"
grep -q "Largest hor. tension at new equilibrium" <<< "$text" || fail "no summary: $text"
ls_json=$("$hawser" optimise "$case_file" --method least-squares --json) || fail "least squares failed"
python3 - "$ls_json" <<'PY' || fail "wrong least-squares JSON"
import json, sys
d = json.loads(sys.argv[1])
assert d["method"] == "least-squares" and d["converged"], d["message"]
assert [t["thruster"] for t in d["thrusters"]] == [4, 5], d["thrusters"]
assert d["equilibrium_shift"] < 0.01, d["equilibrium_shift"]  # the resultant kept, 1 cm as above
PY
# No set of tensions within 100..400 kN holds the vessel in the storm: exit 1, with the reason.
status=0
err=$("$hawser" optimise "$case_file" --min-tension 100 --max-tension 400 2>&1 > /dev/null) || status=$?
[ "$status" -eq 1 ] || fail "infeasible limits: exit $status"
grep -q "no set of line tensions" <<< "$err" || fail "infeasible message: $err"
# Input the command cannot take: exit 2 with a located message.
status=0
err=$("$hawser" optimise "$case_6dof" 2>&1 > /dev/null) || status=$?
[ "$status" -eq 2 ] && grep -q "3-DOF" <<< "$err" || fail "6-DOF: exit $status: $err"
status=0
err=$("$hawser" optimise "$case_file" --offset 10 2>&1 > /dev/null) || status=$?
[ "$status" -eq 2 ] && grep -q -- "--offset" <<< "$err" || fail "--offset 10: exit $status: $err"
status=0
err=$("$hawser" optimise "$case_file" --fixed 99 2>&1 > /dev/null) || status=$?
[ "$status" -eq 2 ] && grep -q -- "--fixed" <<< "$err" || fail "--fixed 99: exit $status: $err"
status=0
err=$("$hawser" optimise "$case_file" --method simplex 2>&1 > /dev/null) || status=$?
[ "$status" -eq 2 ] || fail "--method simplex: exit $status: $err"
status=0
err=$("$hawser" optimise "$case_file" --method least-squares --offset 5,0 2>&1 > /dev/null) || status=$?
[ "$status" -eq 2 ] && grep -q "minimax" <<< "$err" || fail "least squares with offset: $status: $err"
echo "ok"
