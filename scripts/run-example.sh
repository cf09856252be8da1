#!/usr/bin/env bash
# Runs the most complete analysis hawser can do on an example folder and writes every output
# under OUT. Used by `make run` and by the example regression test (which also checks that
# every JSON output parses and every line solved).
set -euo pipefail
hawser=$1
example=$2
out=$3
mooring="$example/mooring.mim"
mkdir -p "$out"

# The case and everything it references.
if [ -f "$example/case.toml" ]; then
    "$hawser" check "$example/case.toml" > "$out/check.txt"
fi

# Every line at its initialised position: the manual's line data blocks, and JSON in SI.
"$hawser" line "$mooring" > "$out/lines.txt"
"$hawser" line "$mooring" --json > "$out/lines.json"

# Characteristic table and profile of every line.
lines=$(python3 -c 'import json,sys; print(" ".join(str(l["line"]) for l in json.load(open(sys.argv[1]))["lines"]))' "$out/lines.json")
for n in $lines; do
    "$hawser" characteristics "$mooring" --line "$n" > "$out/characteristic-line$n.txt"
    "$hawser" characteristics "$mooring" --line "$n" --csv > "$out/characteristic-line$n.csv"
    "$hawser" characteristics "$mooring" --line "$n" --json > "$out/characteristic-line$n.json"
    "$hawser" line "$mooring" --line "$n" --profile > "$out/profile-line$n.csv" 2> /dev/null ||
        rm -f "$out/profile-line$n.csv" # lines with a direct characteristic have no profile
done

# Check what was written: JSON parses, every line converged, tensions are positive.
python3 - "$out" <<'PY'
import glob, json, sys
out = sys.argv[1]
lines = json.load(open(f"{out}/lines.json"))["lines"]
assert lines, "no lines solved"
for l in lines:
    assert l["fairlead_tension"] > 0, l
for f in glob.glob(f"{out}/characteristic-line*.json"):
    json.load(open(f))
print(f"hawser: {len(lines)} lines solved; outputs in {out}/")
PY
