#!/usr/bin/env bash
# `hawser line-dynamics` on the example case: the JSON has the documented keys in SI; the nodes
# run from the anchor to the fairlead with the fairlead's and anchor's amplitudes at the ends;
# the transfer functions have one value per frequency and component, and their Appendix C file
# reads back; SAM answers for comparison; bad input exits 2.
set -u
hawser=$1
case_file=$2
work=$3
fail() { echo "$1"; exit 1; }
mkdir -p "$work"

harmonic=$("$hawser" line-dynamics "$case_file" --line 1 --harmonic inline --amplitude 2 \
    --period 10 --json) || fail "harmonic failed: $harmonic"
transfer=$("$hawser" line-dynamics "$case_file" --line 1 --transfer-function 0.2:1.6:8 \
    --write-table "$work/line1.rao" --json) || fail "transfer failed: $transfer"
sam=$("$hawser" line-dynamics "$case_file" --line 1 --method sam --harmonic inline \
    --amplitude 2 --period 10 --json) || fail "sam failed: $sam"
"$hawser" line-dynamics "$case_file" --line 1 --harmonic vertical --amplitude 1 --period 8 \
    > "$work/text.txt" || fail "text table failed"
grep -q "LINE DYNAMICS, LINE 1 (FEM - analysis)" "$work/text.txt" || fail "no text title"
head -1 "$work/line1.rao" | grep -q "^RAO - LINE" || fail "no Appendix C file"

python3 - "$harmonic" "$transfer" "$sam" <<'PY' || fail "wrong line-dynamics JSON"
import json, sys
h, t, s = (json.loads(a) for a in sys.argv[1:4])
for key in ("line", "method", "mean_fairlead_tension", "fairlead_tension_amplitude",
            "anchor_tension_amplitude", "nodes"):
    assert key in h, key
assert h["line"] == 1 and h["method"] == "fem" and h["converged"], h["message"]
nodes = h["nodes"]
assert len(nodes) == 35 + 38 + 8 + 1, len(nodes)  # NEL of the example's characteristic 1
for n in nodes:
    assert set(n) == {"s", "x", "y", "z", "mean_tension", "tension_amplitude"}, n
assert nodes[0]["s"] == 0 and nodes[0]["x"] == 0 and nodes[0]["z"] == 0
assert abs(nodes[-1]["z"] - 380.0) < 1e-6  # fairlead 20 m, anchor 400 m deep
assert nodes[-1]["tension_amplitude"] == h["fairlead_tension_amplitude"]
assert nodes[0]["tension_amplitude"] == h["anchor_tension_amplitude"]
assert nodes[-1]["mean_tension"] == h["mean_fairlead_tension"]
# SI: the example's pretension is 1250 kN (the FEM has no seabed friction: within 2 %).
assert abs(h["mean_fairlead_tension"] - 1.25e6) < 0.02 * 1.25e6, h["mean_fairlead_tension"]
assert 1e4 < h["fairlead_tension_amplitude"] < 2e6
assert sorted(t["fairlead"]) == ["inline", "transverse", "vertical"], t.keys()
assert len(t["omega"]) == 8 and abs(t["omega"][0] - 0.2) < 1e-12 and abs(t["omega"][-1] - 1.6) < 1e-12
for c in ("inline", "transverse", "vertical"):
    assert len(t["fairlead"][c]) == 8 and len(t["anchor"][c]) == 8, c
# The line lies in its vertical plane: a transverse motion leaves the tension unchanged to first
# order (the transfer function is rounding of the inline one's size).
assert max(t["fairlead"]["transverse"]) < 1e-6 * max(t["fairlead"]["inline"])
assert s["method"] == "sam" and s["converged"], s["message"]
assert s["fairlead_tension_amplitude"] == s["anchor_tension_amplitude"]  # SAM: same along the line
PY

"$hawser" line-dynamics "$case_file" --line 99 --harmonic inline --amplitude 1 --period 10 \
    > /dev/null 2>&1
[ $? -eq 2 ] || fail "a missing line must exit 2"
"$hawser" line-dynamics "$case_file" --line 1 --harmonic inline --amplitude -1 --period 10 \
    > /dev/null 2>&1
[ $? -eq 2 ] || fail "a negative amplitude must exit 2"
"$hawser" line-dynamics "$case_file" --line 1 --transfer-function 0.2:1.6 > /dev/null 2>&1
[ $? -eq 2 ] || fail "a malformed grid must exit 2"
echo "line-dynamics: ok"
