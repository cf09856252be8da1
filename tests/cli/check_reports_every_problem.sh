#!/usr/bin/env bash
# `hawser check` on a case with four independent problems: exit code 2, all reported.
set -u
hawser=$1
case_file=$2
output=$("$hawser" check "$case_file" 2>&1)
status=$?
fail() { echo "$1"; echo "--- output:"; echo "$output"; exit 1; }
[ "$status" -eq 2 ] || fail "expected exit code 2, got $status"
grep -q "line 2" <<< "$output" || fail "the line below its least tension is not reported"
grep -q "least possible tension" <<< "$output" || fail "the reason is not given"
grep -q "missing.mos" <<< "$output" || fail "the missing vessel file is not reported"
grep -q "case.toml:6:.*Hs" <<< "$output" || fail "the bad wave height is not reported at its place"
grep -q "case.toml:8:.*missing.tf" <<< "$output" || fail "the missing transfer function file is not reported"
grep -q "4 problems found" <<< "$output" || fail "the count is not printed"
echo "ok"
