#!/usr/bin/env bash
# The exit codes of the command line (README, "Exit codes"): 0 a good run and --help, 1 an
# analysis that fails, 2 bad input (a missing file, a bad option value, a bad number in a file,
# a request beyond a limit), each with a message that names what was wrong.
# Usage: exit_codes.sh HAWSER EXAMPLE_DIR CASES_DIR WORK_DIR
set -u
hawser=$1
example=$2
cases=$3
work=$4
mkdir -p "$work"
failures=0

# expect CODE SAYS NAME -- COMMAND...: COMMAND exits with CODE within 20 s and its output
# (stdout and stderr) contains SAYS.
expect() {
    local code=$1 says=$2 name=$3
    shift 4
    local output status
    output=$(timeout 20 "$@" 2>&1)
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

# 0: a good run, and the help.
expect 0 "COMPUTATION OF LINE DATA" good-run -- "$hawser" line "$example/mooring.mim" --line 3
expect 0 "Usage" help -- "$hawser" --help
expect 0 "--dt" subcommand-help -- "$hawser" transient --help
# The finite-element line model's WF tensions (--method fem) on the example with LINPTY 3 lines.
expect 0 "WF tensions calculated using finite element model" tension-fem -- \
    "$hawser" tension "${example%/}-fem/case.toml" --method fem

# 1: an analysis that fails. The example's lines cannot hold a fixed force of 100 GN within
# the equilibrium solver's reach.
expect 1 "Equilibrium position not found" no-equilibrium -- \
    "$hawser" equilibrium "$cases/no-equilibrium/case.toml"

# 2: the command line itself: a missing file, a bad option value, an unknown option, no
# subcommand. The message names the option.
expect 2 "case: File does not exist" missing-case -- "$hawser" equilibrium "$work/missing.toml"
expect 2 "--dt" bad-option-value -- "$hawser" transient "$case_file" --break 1 --dt fast
expect 2 "--no-such-option" unknown-option -- "$hawser" equilibrium "$case_file" --no-such-option
expect 2 "subcommand" unknown-command -- "$hawser" bogus
# Without a command the menu program starts; standard input ends at its first prompt (MAIS: 2).
expect 2 "End of input" menu-program-end-of-input -- bash -c '"$0" < /dev/null' "$hawser"
expect 2 "expects quasi-static, sam, external or fem" tension-method -- \
    "$hawser" tension "$case_file" --method finite-element
expect 2 "no intact line 99" tension-line -- "$hawser" tension "$case_file" --line 99
expect 2 "needs a vessel" tension-without-vessel -- \
    "$hawser" tension "$cases/no-equilibrium/case.toml"

# 2: a bad number in a file, reported at its place.
sed 's/ 1.4375 / 1.4375x /' "$example/mooring.mim" > "$work/bad-number.mim"
grep -q "1.4375x" "$work/bad-number.mim" || { echo "FAIL: the bad-number file was not made"; exit 1; }
expect 2 "bad-number.mim:" bad-number-in-file -- "$hawser" line "$work/bad-number.mim"

# 2: requests beyond a limit are refused at once, naming the limit and the option.
expect 2 "TimeIntegrationOptions::max_steps" transient-steps -- \
    "$hawser" transient "$case_file" --break 1 --dt 1e-9 --duration 1e9
expect 2 "--duration" transient-steps-option -- \
    "$hawser" transient "$case_file" --break 1 --dt 1e-9 --duration 1e9
expect 2 "--dt" transient-step-not-positive -- \
    "$hawser" transient "$case_file" --break 1 --dt 0
expect 2 "grid_limits::restoring" restoring-offsets -- \
    "$hawser" restoring "$case_file" --offsets 0:1e9:1
expect 2 "grid_limits::restoring" restoring-yaw -- "$hawser" restoring "$case_file" --yaw=-180:180:1e-6
expect 2 "grid_limits::spectrum" spectrum-omega -- "$hawser" spectrum "$case_file" --omega 0:2:1e-9
sed 's|^mooring = "mooring.mim"|mooring = "'"$example"'/mooring.mim"|; s|^vessel = "vessel.mos"|vessel = "'"$example"'/vessel.mos"|' \
    "$case_file" > "$work/many-frequencies.toml"
printf '\n[motion]\nwf_frequencies = 1000000\n' >> "$work/many-frequencies.toml"
expect 2 "wf_defaults::frequencies_limit" motion-wf-frequencies -- \
    "$hawser" motion "$work/many-frequencies.toml"
# Distances: a line geometry file of a line not in the system (every line of the system fits:
# tests/cli/distances_command.sh).
expect 2 "no line 99" distances-no-line -- \
    "$hawser" distances "$case_file" --write-geometry "$work/line99.dat" --lines 99

if [ "$failures" -ne 0 ]; then
    echo "$failures exit code check(s) failed"
    exit 1
fi
echo "ok"
