#!/usr/bin/env bash
# Runs every libFuzzer target of BUILD for SECONDS each, seeded with its corpus and the example
# decks, JOBS targets at a time (default 1). Each target is one single-threaded process, so JOBS
# runs take JOBS cores and every target still gets SECONDS of one core. A crash, a leak or a
# sanitizer report fails the run and leaves the reproducer in build/fuzz/artifacts/.
set -euo pipefail
build=$1
seconds=${2:-20}
jobs=${3:-1}
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$build/artifacts"

# One target: its log goes to $build/fuzz-<reader>.log, its exit status is the fuzzer's.
fuzz_one() {
    local target=$1 reader=$2
    local work="$build/corpus/$reader"
    mkdir -p "$work"
    local seeds=("$root/tests/fuzz/$reader/corpus")
    [ -d "$root/examples" ] && seeds+=("$root/examples")
    local dict=()
    [ -f "$root/tests/fuzz/$reader/$reader.dict" ] && dict=(-dict="$root/tests/fuzz/$reader/$reader.dict")
    "$target" -max_total_time="$seconds" -max_len=8192 -timeout=5 "${dict[@]}" \
        -artifact_prefix="$build/artifacts/$reader-" "$work" "${seeds[@]}" \
        > "$build/fuzz-$reader.log" 2>&1
}

readers=()
pids=()
running=0
for target in "$build"/tests/fuzz/fuzz_*; do
    [ -x "$target" ] || continue
    reader=${target##*/fuzz_}
    if [ "$running" -ge "$jobs" ]; then
        wait -n || true # statuses are collected below, by pid
        running=$((running - 1))
    fi
    echo "fuzz: $reader for ${seconds}s"
    fuzz_one "$target" "$reader" &
    readers+=("$reader")
    pids+=($!)
    running=$((running + 1))
done

# Results in the order the targets started.
status=0
for i in "${!pids[@]}"; do
    reader=${readers[$i]}
    if ! wait "${pids[$i]}"; then
        echo "fuzz: $reader failed"
        tail -40 "$build/fuzz-$reader.log"
        status=1
    else
        echo "fuzz: $reader: $(grep -aE '^Done|DONE' "$build/fuzz-$reader.log" | tail -1 || true)"
    fi
done
exit $status
