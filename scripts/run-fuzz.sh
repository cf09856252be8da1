#!/usr/bin/env bash
# Runs every libFuzzer target of BUILD for SECONDS each, seeded with its corpus and the example
# decks. A crash, a leak or a sanitizer report fails the run and leaves the reproducer in
# build/fuzz/artifacts/.
set -euo pipefail
build=$1
seconds=${2:-20}
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$build/artifacts"
status=0
for target in "$build"/tests/fuzz/fuzz_*; do
    [ -x "$target" ] || continue
    reader=${target##*/fuzz_}
    work="$build/corpus/$reader"
    mkdir -p "$work"
    seeds=("$root/tests/fuzz/$reader/corpus")
    [ -d "$root/examples" ] && seeds+=("$root/examples")
    dict=()
    [ -f "$root/tests/fuzz/$reader/$reader.dict" ] && dict=(-dict="$root/tests/fuzz/$reader/$reader.dict")
    echo "fuzz: $reader for ${seconds}s"
    if ! "$target" -max_total_time="$seconds" -max_len=8192 -timeout=5 "${dict[@]}" \
        -artifact_prefix="$build/artifacts/$reader-" "$work" "${seeds[@]}" \
        > "$build/fuzz-$reader.log" 2>&1; then
        tail -40 "$build/fuzz-$reader.log"
        status=1
    else
        grep -aE '^Done|DONE' "$build/fuzz-$reader.log" | tail -1 || true
    fi
done
exit $status
