#!/usr/bin/env bash
# OPTIMUM LINE TENSIONS and OPTIMUM FORCES IN POSITIONING SYSTEM in batch on the shipped example
# (semi400_optimise.mac): each table in the report file is, line for line, that of `hawser
# optimise` with the same choices (line 3 fixed and a dynamic offset of 10 m north; the least
# squares of lines and thrusters with the prompts' defaults); the screen shows both tables and
# their accept questions; a lower limit above every tension in batch ends the session with the
# optimisation's message (status 1).
set -u
. "$(dirname "$0")/session.sh"
session_folder "$example/mooring.mim" "$example/vessel.mos" "$example/case.toml" \
    "$here/semi400_optimise.mac"
run_batch '@DO semi400_optimise\n'
[ -f OPTIMISE.REP ] || fail "no report file"
# The block from the title "* $1 *" in file $2 to its last summary line (the method's message).
block() {
    awk -v title="* $1 *" '
        index($0, title) == 2 { on = 1 }
        on { print }
        on && /^ (minimax|least-squares): / { exit }' "$2"
}
same() { # title, CLI output file
    local expected
    expected=$(block "$1" "$2")
    [ -n "$expected" ] || fail "no \"$1\" in $2"
    [ "$(block "$1" OPTIMISE.REP)" = "$expected" ] || {
        diff <(block "$1" OPTIMISE.REP) <(echo "$expected"); fail "\"$1\" differs from the CLI's"; }
}
"$hawser" optimise case.toml --fixed 3 --offset 10,0 > cli_minimax.txt 2>/dev/null ||
    fail "hawser optimise"
same "OPTIMUM LINE TENSIONS" cli_minimax.txt
"$hawser" optimise case.toml --method least-squares > cli_least_squares.txt 2>/dev/null ||
    fail "hawser optimise --method least-squares"
same "OPTIMUM FORCES IN POSITIONING SYSTEM (THRUSTERS, LINES)" cli_least_squares.txt
# Accepted, the optimum is the session's system: the equilibrium's line tensions and thruster
# forces are those of the mooring file `hawser optimise --write-mooring` writes.
"$hawser" optimise case.toml --method least-squares --write-mooring optimised.mim > /dev/null \
    2>&1 || fail "hawser optimise --write-mooring"
sed 's|^mooring *=.*|mooring = "optimised.mim"|' case.toml > optimised.toml
grep -q '^mooring = "optimised.mim"' optimised.toml || fail "no mooring in case.toml"
"$hawser" equilibrium optimised.toml > cli_optimised.txt 2>/dev/null ||
    fail "hawser equilibrium of the optimised system"
table() { # title, file: the table to its first empty line
    awk -v title="* $1 *" 'index($0, title) == 2 { on = 1 } on && /^$/ { exit } on { print }' "$2"
}
for title in "LINE TENSIONS AT EQUILIBRIUM" "THRUSTER FORCES"; do
    expected=$(table "$title" cli_optimised.txt)
    [ -n "$expected" ] || fail "no \"$title\" in hawser equilibrium's output"
    [ "$(table "$title" OPTIMISE.REP)" = "$expected" ] || {
        diff <(table "$title" OPTIMISE.REP) <(echo "$expected")
        fail "\"$title\" after the accepted optimum differs from the optimised system's"
    }
done
# The vessel remaining in the transient's last position (line 12 broken): the equilibrium there
# is that of the system `hawser transient --keep-final` writes.
"$hawser" transient optimised.toml --break 12 --dt 2 --duration 200 --keep-final final.mim \
    > /dev/null 2>&1 || fail "hawser transient --keep-final"
sed 's|^mooring *=.*|mooring = "final.mim"|' case.toml > final.toml
"$hawser" equilibrium final.toml > cli_final.txt 2>/dev/null || fail "hawser equilibrium (final)"
last_table() { # title, file: its last occurrence, to its first empty line
    awk -v title="* $1 *" 'index($0, title) == 2 { n++; delete t; k = 0; on = 1 }
        on && /^$/ { on = 0 } on { t[++k] = $0 } END { for (i = 1; i <= k; i++) print t[i] }' "$2"
}
for title in "EQUILIBRIUM POSITION" "LINE TENSIONS AT EQUILIBRIUM"; do
    # The solver's residual (round-off, some 1e-8 N) is not a result.
    expected=$(table "$title" cli_final.txt | grep -v "residual")
    [ -n "$expected" ] || fail "no \"$title\" in hawser equilibrium's output (final)"
    [ "$(last_table "$title" OPTIMISE.REP | grep -v "residual")" = "$expected" ] || {
        diff <(last_table "$title" OPTIMISE.REP | grep -v "residual") <(echo "$expected")
        fail "\"$title\" after the transient differs from the final system's"
    }
done
# ... and not those of the mooring file as read (the least squares winched every line).
[ "$(table "LINE TENSIONS AT EQUILIBRIUM" OPTIMISE.REP)" != \
    "$("$hawser" equilibrium case.toml 2>/dev/null | table "LINE TENSIONS AT EQUILIBRIUM" /dev/stdin)" ] ||
    fail "the accepted optimum did not change the session's lines"
# What the tables say: line 3 kept (marked *), the offset, the thrusters 4 (azimuth) and 5.
block "OPTIMUM LINE TENSIONS" OPTIMISE.REP | grep -qE '^ +3\* ' || fail "line 3 not kept"
block "OPTIMUM LINE TENSIONS" OPTIMISE.REP | grep -qE 'Dynamic offset X1 \(north\).* 10\.0' ||
    fail "no dynamic offset of 10 m"
block "OPTIMUM FORCES IN POSITIONING SYSTEM (THRUSTERS, LINES)" OPTIMISE.REP |
    grep -qE '^ +4A ' || fail "no azimuth thruster 4 in the least squares"
for question in "Accept optimized tensions ?" "Accept optimized forces ?"; do
    grep -qF "$question" screen.txt || fail "no \"$question\" on the screen"
done
# The per-line prompts of the least squares: the nine lines with winches (10-12 have none).
[ "$(grep -c 'Weight parameter c, line' screen.txt)" -eq 9 ] || fail "not nine lines weighted"
# No set of tensions at least 5000 kN holds the vessel: no accept question, and after `Result to
# file ?` the optimisation's message ends the batch session (status 1).
sed -e 's|^/ *\x27 Lower limit for line tension (kN)|5000 \x27 Lower limit for line tension (kN)|' \
    -e '/\x27 Accept optimized tensions ?/d' semi400_optimise.mac > high_limit.mac
grep -q "^5000 " high_limit.mac || fail "no lower limit in the macro"
echo "@DO high_limit" | "$hawser" /BATCH=ON > high.txt 2>&1
status=$?
[ "$status" -eq 1 ] || fail "infeasible lower limit: status $status, not 1"
grep -A1 "Error in batch mode" high.txt | grep -q "no set of line tensions" ||
    { tail -5 high.txt; fail "the batch error is not the optimisation's reason"; }
grep -q "Optimum line tensions not found" OPTIMISE.REP || fail "the failure is not in the report file"
echo "ok"
