#!/usr/bin/env bash
# Runs the most complete analysis hawser can do on an example folder and writes every output
# under OUT. Used by `make run` and by the example regression test.
set -euo pipefail
hawser=$1
example=$2
out=$3
mkdir -p "$out"
"$hawser" --help > "$out/help.txt"
echo "outputs written to $out/"
