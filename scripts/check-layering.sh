#!/usr/bin/env bash
# Fails when a layer includes a header of a layer below it (architecture.md, "Layers").
# Order: core, line, mooring, io, report, cli. Also: no printing before report/.
set -u
root=${1:-src/hawser}
layers=(core line mooring io report cli)
status=0
rank() { local i; for i in "${!layers[@]}"; do [ "${layers[$i]}" = "$1" ] && echo "$i" && return; done; echo 99; }
for dir in "$root"/*/; do
    layer=$(basename "$dir")
    mine=$(rank "$layer")
    while IFS=: read -r file line text; do
        used=$(echo "$text" | sed -E 's|.*#include "hawser/([a-z_]+)/.*|\1|')
        if [ "$(rank "$used")" -gt "$mine" ]; then
            echo "$file:$line: layer '$layer' includes from lower layer '$used'"
            status=1
        fi
    done < <(grep -rn '#include "hawser/' "$dir" || true)
    if [ "$mine" -lt "$(rank report)" ]; then
        if grep -rnE 'std::(cout|cerr)|printf\(|fmt::print' "$dir"; then
            echo "layer '$layer' prints; only report/ and cli/ may"
            status=1
        fi
    fi
done
exit $status
