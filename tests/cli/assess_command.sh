#!/usr/bin/env bash
# `hawser assess`: exit codes as every command (0 an answer, whether the design passes or not;
# 1 a condition without an answer; 2 bad input, located), and the outputs it promises.
# Usage: assess_command.sh HAWSER EXAMPLE_DIR WORK_DIR
set -u
hawser=$1
example=$(cd "$2" && pwd)
work=$3
mkdir -p "$work"
failures=0

# expect CODE SAYS NAME -- COMMAND...: COMMAND exits with CODE and its output (stdout and
# stderr) contains SAYS.
expect() {
    local code=$1 says=$2 name=$3
    shift 4
    local output status
    output=$(timeout 120 "$@" 2>&1)
    status=$?
    if [ "$status" -ne "$code" ]; then
        echo "FAIL $name: exit code $status, expected $code: $*"
        echo "$output" | tail -5
        failures=$((failures + 1))
    elif ! grep -qF -- "$says" <<< "$output"; then
        echo "FAIL $name: the output does not say \"$says\": $*"
        echo "$output" | tail -5
        failures=$((failures + 1))
    else
        echo "ok   $name (exit $status)"
    fi
}

case_file=$example/case.toml
# A copy of the example's case that names its files by absolute path, to append tables to.
copy_case() {
    sed 's|^mooring = "mooring.mim"|mooring = "'"$example"'/mooring.mim"|; s|^vessel = "vessel.mos"|vessel = "'"$example"'/vessel.mos"|' \
        "$case_file" > "$1"
}

expect 0 "Governing condition" summary -- \
    "$hawser" assess "$case_file" --summary --no-transient --no-damaged
expect 0 "api-rp-2sk" api-code -- \
    "$hawser" assess "$case_file" --code api-rp-2sk --no-transient --no-damaged --json
expect 0 "heading_deg,condition,broken_line,line" csv -- \
    "$hawser" assess "$case_file" --csv --no-transient --no-damaged

expect 2 "expects dnv-os-e301 or api-rp-2sk" bad-code -- "$hawser" assess "$case_file" --code dnv
expect 2 "--consequence-class" bad-class -- "$hawser" assess "$case_file" --consequence-class 3
expect 2 "assess::max_headings" too-many-headings -- \
    "$hawser" assess "$case_file" --headings 0:359:0.5
expect 2 "--headings" bad-headings -- "$hawser" assess "$case_file" --headings 0:x:15
expect 2 "--threads" bad-threads -- "$hawser" assess "$case_file" --threads 0

copy_case "$work/bad-assessment.toml"
printf '\n[assessment]\ndnv_class_1 = { uls = [0.5, 1.5] }\n' >> "$work/bad-assessment.toml"
line=$(grep -n "dnv_class_1" "$work/bad-assessment.toml" | cut -d: -f1)
expect 2 "bad-assessment.toml:$line:24" bad-assessment-table -- \
    "$hawser" assess "$work/bad-assessment.toml" --summary

# 1: the lines cannot hold a fixed force of 100 GN: no condition has an equilibrium.
copy_case "$work/no-equilibrium.toml"
printf '\n[fixed_force]\nforce_kN = [1e8, 0, 0]\n' >> "$work/no-equilibrium.toml"
expect 1 "no answer for" no-equilibrium -- \
    "$hawser" assess "$work/no-equilibrium.toml" --summary --no-transient --no-damaged

expect 0 "Largest environmental force" worst-environment -- \
    "$hawser" worst-environment "$case_file" --headings 0:330:30
expect 2 "no intact line 99" worst-environment-line -- \
    "$hawser" worst-environment "$case_file" --line 99
expect 0 "wind +45.0 deg" worst-environment-misaligned -- \
    "$hawser" worst-environment "$case_file" --headings 180 --wind-offsets 45 --current-offsets 0
expect 2 "--wind-offsets" worst-environment-bad-offsets -- \
    "$hawser" worst-environment "$case_file" --wind-offsets 10:x:5

if [ "$failures" -ne 0 ]; then
    echo "$failures failure(s)"
    exit 1
fi
