#!/usr/bin/env bash
# `hawser motion` on the example case: the JSON has the schema's keys; the statistics obey their
# definitions (sigma_LF^2 = sigma_wave^2 + sigma_wind^2, significant = 2 sigma, the Rayleigh
# maxima of (2.53) from sigma and Tz, the total of (2.64)); the case's [statistics] and [motion]
# options reach the analysis; a point at the origin moves as the origin; bad input exits 2 and an
# LF iteration that cannot converge exits 1 with the report still printed; 6 DOF.
set -u
hawser=$1
case_file=$2
work=$3
fail() { echo "$1"; exit 1; }
mkdir -p "$work"
example=$(cd "$(dirname "$case_file")" && pwd)
# A copy of the case with absolute paths, plus extra tables.
variant() {
    sed -e "s|\"mooring.mim\"|\"$example/mooring.mim\"|" -e "s|\"vessel.mos\"|\"$example/vessel.mos\"|" \
        "$case_file" > "$work/$1.toml"
    printf '%b' "$2" >> "$work/$1.toml"
    echo "$work/$1.toml"
}

full=$("$hawser" motion "$case_file" --json) || fail "motion failed: $full"
wf_only=$("$hawser" motion "$case_file" --wf --json) || fail "motion --wf failed"
origin=$("$hawser" motion "$case_file" --point 0,0,0 --direction 0 --json) || fail "motion --point failed"
quantile_case=$(variant quantile '\n[statistics]\nduration_h = 0.5\nextreme = "quantile"\nquantile = 0.95\nlf_extremes = "rayleigh"\n')
quantile=$("$hawser" motion "$quantile_case" --json) || fail "motion with [statistics] failed"

python3 - "$full" "$wf_only" "$origin" "$quantile" <<'PY' || fail "wrong motion statistics"
import json, math, sys
full, wf_only, origin, quantile = (json.loads(a) for a in sys.argv[1:5])
modes = ["surge", "sway", "heave", "roll", "pitch", "yaw"]
for key in ("wf", "lf", "lf_eigen", "total", "options"):
    assert key in full, key
for m in modes:
    assert set(full["wf"][m]) >= {"std", "std_velocity", "std_acceleration", "significant", "Tz", "max"}, m
assert sorted(full["lf"]) == ["surge", "sway", "yaw"], full["lf"].keys()  # the example is 3-DOF
assert len(full["lf_eigen"]) == 6
assert all(set(e) >= {"real", "imag", "period", "damping_ratio"} for e in full["lf_eigen"])
assert full["lf_status"]["converged"], full["lf_status"]["message"]

def close(a, b, rtol, what):
    assert abs(a - b) <= rtol * abs(b), f"{what}: {a} vs {b}"

# sigma^2 = sigma_wave^2 + sigma_wind^2: the LF covariance is the sum of the two responses', so
# only rounding separates them (1e-9 leaves room for the sums over ~900 grid points).
for m, s in full["lf"].items():
    close(s["std"] ** 2, s["std_wave"] ** 2 + s["std_wind"] ** 2, 1e-9, f"LF {m} variance")
    close(s["significant"], 2 * s["std"], 1e-15, f"LF {m} significant")
    close(s["max"], s["max_non_gaussian"], 0, f"LF {m} max (non-Gaussian by default)")
    t = full["total"][m]["max"]
    w = full["wf"][m]
    # (2.64) from the printed parts; the same double operations, so equal to rounding.
    close(t, max(2 * s["std"] + w["max"], 2 * w["std"] + s["max"]), 1e-12, f"total {m}")

# Expected maximum (2.53) with N = T / Tz, T = 3 h; exact formula, so rounding only (1e-12).
T = full["options"]["duration"]
assert T == 10800.0 and full["options"]["extreme"] == "expected"
for m in modes:
    s = full["wf"][m]
    close(s["significant"], 2 * s["std"], 1e-15, f"WF {m} significant")
    n = T / s["Tz"]
    a = math.sqrt(2 * math.log(n))
    close(s["max"], s["std"] * (a + 0.5772156649015329 / a), 1e-12, f"WF {m} expected max")

# WF motion does not depend on the LF part: --wf gives the same numbers, and no LF.
assert wf_only["lf"] is None and wf_only["total"] == {} and wf_only["lf_eigen"] == []
for m in modes:
    assert wf_only["wf"][m] == full["wf"][m], m

# A point at the origin moves as the origin, and along 0 deg as its surge.
p = origin["point"]
assert p["position"] == [0, 0, 0]
for axis, m in enumerate(["surge", "sway", "heave"]):
    close(p[m]["wf"]["std"], full["wf"][m]["std"], 1e-12, f"point {m} WF")
for m in ("surge", "sway"):
    close(p[m]["lf"]["std"], full["lf"][m]["std"], 1e-12, f"point {m} LF")
close(origin["direction"]["motion"]["wf"]["std"], full["wf"]["surge"]["std"], 1e-12, "direction 0")
assert origin["specific_force"] is not None

# [statistics]: 0.5 h, the 0.95-quantile, Rayleigh LF extremes.
o = quantile["options"]
assert o["duration"] == 1800.0 and o["extreme"] == "quantile" and o["quantile"] == 0.95
assert o["lf_extremes"] == "rayleigh"
for m in modes:
    s = quantile["wf"][m]
    n = 1800.0 / s["Tz"]
    # x_q = sigma sqrt(-2 ln(1 - q^(1/N))), evaluated as the library does (expm1, log).
    x = s["std"] * math.sqrt(-2 * math.log(-math.expm1(math.log(0.95) / n)))
    close(s["max"], x, 1e-10, f"WF {m} quantile max")
for m, s in quantile["lf"].items():
    close(s["max"], s["max_rayleigh"], 0, f"LF {m} max (Rayleigh)")
PY

text=$("$hawser" motion "$case_file" --matrices --velocity --acceleration) || fail "text report failed"
for part in "MOTION ANALYSIS" "WF MOTION *" "WF MOTION. VELOCITY" "WF MOTION. ACCELERATION" \
    "LF MOTION" "WF + LF MOTION" "LF MODEL MATRICES" "*** Eigenvalues ***" "*** Eigenvectors ***" \
    "LF ITERATIONS" "SPECIFIC FORCE" "Wave-drift damping"; do
    grep -qF -- "$part" <<< "$text" || fail "the report lacks '$part'"
done

broken=$("$hawser" motion "$case_file" --broken 12 --json) || fail "motion --broken failed"
python3 - "$broken" <<'PY' || fail "a broken line still has a fairlead motion"
import json, sys
j = json.loads(sys.argv[1])
assert sorted(f["line"] for f in j["fairleads"]) == list(range(1, 12)), j["fairleads"]
PY

plain=$("$hawser" motion "$case_file") || fail "plain text report failed"
grep -qF "LF MODES" <<< "$plain" || fail "the report lacks the LF modes"
if grep -qF "LF MODEL MATRICES" <<< "$plain"; then fail "matrices printed without --matrices"; fi

# Bad input: exit 2 with a clear message.
err=$("$hawser" motion "$case_file" --point 1 2>&1 >/dev/null)
[ $? -eq 2 ] || fail "a one-number --point must exit 2"
grep -q -- "--point: error: .*expects 2 or 3 comma-separated numbers" <<< "$err" ||
    fail "unclear --point message: $err"
# X,Y: the point at Z = 0, as every point option.
xy=$("$hawser" motion "$case_file" --wf --point 10,5 --json) || fail "motion --point X,Y failed"
xyz=$("$hawser" motion "$case_file" --wf --point 10,5,0 --json) || fail "motion --point X,Y,Z failed"
[ "$xy" = "$xyz" ] || fail "--point 10,5 is not --point 10,5,0"
err=$("$hawser" motion "$case_file" --direction 90 2>&1 >/dev/null)
[ $? -eq 2 ] || fail "--direction without a point must exit 2"
bad=$(variant bad '\n[motion]\ngauss_hermite_points = 1\n')
err=$("$hawser" motion "$bad" 2>&1 >/dev/null)
[ $? -eq 2 ] || fail "a bad [motion] key must exit 2"
grep -q "bad.toml:[0-9]*:[0-9]*: error: key 'gauss_hermite_points' expects an integer from 2 to 20" \
    <<< "$err" || fail "unclear case-file message: $err"

# 6 DOF: six LF components and twelve eigenvalues (the example's 236xx damping holds heave, roll
# and pitch), the LF heave and pitch finite and the sigmas adding up as in 3 DOF.
six=$(variant six '')
sed -i 's/^dof = 3/dof = 6/' "$six"
out=$("$hawser" motion "$six" --json 2>/dev/null)
rc=$?
python3 - "$rc" "$out" <<'PY' || fail "wrong 6-DOF motion"
import json, math, sys
rc, j = int(sys.argv[1]), json.loads(sys.argv[2])
assert rc == 0, rc
assert j["six_dof"] and len(j["wf"]) == 6
assert len(j["lf"]) == 6 and len(j["lf_eigen"]) == 12, (j["lf"].keys(), len(j["lf_eigen"]))
for mode, lf in j["lf"].items():
    assert math.isfinite(lf["std"]) and lf["std"] > 0, (mode, lf)
    assert abs(lf["std"] ** 2 - lf["std_wave"] ** 2 - lf["std_wind"] ** 2) <= 1e-9 * lf["std"] ** 2, mode
PY

# An LF iteration cut short: exit 1, the WF report still printed.
short=$(variant short '\n[motion]\nlf_max_iterations = 1\n')
out=$("$hawser" motion "$short" 2>/dev/null)
[ $? -eq 1 ] || fail "an unconverged LF analysis must exit 1"
grep -q "LF analysis failed (max_iterations)" <<< "$out" || fail "no LF failure in the report"
grep -qF "WF MOTION *" <<< "$out" || fail "the WF part must still be printed"
echo "ok"
