#!/usr/bin/env bash
# The menu program in batch on the shipped example (semi400.mac): the equilibrium position and
# the maximum line tensions on its screen and in its report file are those of `hawser equilibrium`
# and `hawser tension --method quasi-static` on examples/semi-400m/case.toml, and with ELEMENT
# METHOD those of `hawser tension --method fem`; a wrong answer in batch ends the program with
# the input system's error status (1).
set -u
. "$(dirname "$0")/session.sh"
session_folder "$example/mooring.mim" "$example/vessel.mos" "$here/semi400.mac" \
    "$here/semi400_wrong.mac"
run_batch '@DO semi400\n'
[ -f SEMI400.REP ] || fail "no report file"
"$hawser" equilibrium "$example/case.toml" > cli_equilibrium.txt 2>/dev/null || fail "hawser equilibrium"
"$hawser" tension "$example/case.toml" --method quasi-static > cli_tension.txt 2>/dev/null ||
    fail "hawser tension"
# The position block: X1, X2, heading, offset and its direction.
position() { sed -n '/\* EQUILIBRIUM POSITION \*/,/^ *$/p' "$1" | grep -E 'X1|X2|[Hh]eading|[Oo]ffset'; }
expected=$(position cli_equilibrium.txt)
[ -n "$expected" ] || fail "no position lines in the CLI's equilibrium"
[ "$(position screen.txt)" = "$expected" ] || {
    diff <(position screen.txt) <(echo "$expected"); fail "screen position differs from the CLI's"; }
[ "$(position SEMI400.REP)" = "$expected" ] || fail "report position differs from the CLI's"
# The maximum line tension table: its rows (line number first) as the CLI prints them.
rows() {
    awk '/MAXIMUM LINE TENSIONS/ { on = 1 } on && /^ *$/ { exit } on' "$1" | grep -E '^ +[0-9]+ '
}
expected=$(rows cli_tension.txt)
[ "$(echo "$expected" | wc -l)" -ge 12 ] || fail "no tension rows in the CLI's table"
[ "$(rows SEMI400.REP)" = "$expected" ] || {
    diff <(rows SEMI400.REP) <(echo "$expected"); fail "report tensions differ from the CLI's"; }
# The static external forces at the mooring file's position: the totals of `hawser forces`.
"$hawser" forces "$example/case.toml" > cli_forces.txt 2>/dev/null || fail "hawser forces"
forces_total() { grep -E 'Total environmental force|Environmental force direction|Total yaw moment' "$1" | head -3; }
[ -n "$(forces_total cli_forces.txt)" ] || fail "no totals in the CLI's forces"
[ "$(forces_total SEMI400.REP)" = "$(forces_total cli_forces.txt)" ] || {
    diff <(forces_total SEMI400.REP) <(forces_total cli_forces.txt); fail "forces differ from the CLI's"; }
# The report file starts with the version, the date and the identification.
head -1 SEMI400.REP | grep -qE '^ hawser [0-9.]+ +[0-9]{4}-[0-9]{2}-[0-9]{2}' ||
    fail "report file has no version and date at its top"
sed -n 2,3p SEMI400.REP | grep -q "Semisubmersible at 400 m" || fail "no identification text"
grep -q "LINE TENSIONS AT EQUILIBRIUM" SEMI400.REP || fail "line tensions not in the report"
# The message right after the answer BUOY DATA (not some other item's).
awk 'previous ~ /BUOY DATA *$/ && /Option not available yet/ { found = 1 } { previous = $0 }
     END { exit !found }' screen.txt || fail "BUOY DATA did not say not available"
# The same environment by the WAVE, WIND and CURRENT dialogues: the same position.
cp "$here/semi400_dialogue.mac" . || fail "cp"
echo "@DO semi400_dialogue" | "$hawser" --batch > dialogue.txt 2>&1 ||
    { tail -30 dialogue.txt; fail "the dialogue session failed"; }
[ "$(position dialogue.txt)" = "$(position cli_equilibrium.txt)" ] || {
    diff <(position dialogue.txt) <(position cli_equilibrium.txt)
    fail "environment dialogues: position differs from the CLI's"; }
[ "$(rows DIALOGUE.REP)" = "$(rows cli_tension.txt)" ] || fail "dialogues: tensions differ"
# ELEMENT METHOD at METHOD OF TENSION CALCULATION: the table of `hawser tension --method fem`.
sed -e "s/^QUASI-STATIC .*/ELEMENT METHOD      ' METHOD OF TENSION CALCULATION/" \
    -e "s/^SEMI400.REP\$/FEM.REP/" semi400.mac > semi400_fem.mac || fail "sed"
grep -q "^ELEMENT METHOD" semi400_fem.mac || fail "no ELEMENT METHOD answer in semi400_fem.mac"
echo "@DO semi400_fem" | "$hawser" --batch > fem.txt 2>&1 || { tail -30 fem.txt; fail "the element method session failed"; }
"$hawser" tension "$example/case.toml" --method fem > cli_tension_fem.txt 2>/dev/null ||
    fail "hawser tension --method fem"
[ "$(rows cli_tension_fem.txt | wc -l)" -ge 12 ] || fail "no tension rows in the CLI's fem table"
[ "$(rows FEM.REP)" = "$(rows cli_tension_fem.txt)" ] || {
    diff <(rows FEM.REP) <(rows cli_tension_fem.txt); fail "element method: tensions differ from the CLI's"; }
[ "$(rows FEM.REP)" != "$(rows SEMI400.REP)" ] || fail "element method: the quasi-static table"
# A wrong answer in batch: status 1 and the batch error message.
echo "@DO semi400_wrong" | "$hawser" --batch > wrong.txt 2>&1
status=$?
[ "$status" -eq 1 ] || fail "wrong answer in batch: status $status, not 1"
grep -q "Error in batch mode" wrong.txt || fail "no batch error message"
# The end of standard input at a prompt: status 2.
printf 'n\n' | "$hawser" > eof.txt 2>&1
status=$?
[ "$status" -eq 2 ] || fail "end of input: status $status, not 2"
echo "menu session: equilibrium and tensions as the CLI's"
