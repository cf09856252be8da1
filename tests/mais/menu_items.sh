#!/usr/bin/env bash
# The menu items that call the analyses of `hawser motion`, `worst-environment`, `restoring`,
# `move`, `transient`, `characteristics` and `line` (semi400_items.mac, in batch on the shipped example):
# each table in the report file is the command line's table, line for line; then the MODIFY
# SYSTEM items: a duration of one hour (the WF motion of a case with [statistics] duration_h = 1),
# line 1 deleted and a fixed force of 500 kN (the equilibrium of `hawser equilibrium --broken 1`
# on a case with that [fixed_force]).
set -u
. "$(dirname "$0")/session.sh"
session_folder "$example/mooring.mim" "$example/vessel.mos" "$example/case.toml" \
    "$here/semi400_items.mac"
run_batch '@DO semi400_items\n'
[ -f ITEMS.REP ] || fail "no report file"
# The block of title "* $1 *" in file $2: from the title to the next title, blank lines at its
# end dropped.
block() {
    awk -v title="* $1 *" '
        index($0, title) == 2 { on = 1; print; next }
        on && /^ \* .* \*$/ { exit }
        on { print }' "$2" | sed -e :a -e '/^[[:space:]]*$/{$d;N;ba' -e '}'
}
same() { # title, CLI output file
    local expected
    expected=$(block "$1" "$2")
    [ -n "$expected" ] || fail "no \"$1\" in $2"
    [ "$(block "$1" ITEMS.REP)" = "$expected" ] || {
        diff <(block "$1" ITEMS.REP) <(echo "$expected"); fail "\"$1\" differs from the CLI's"; }
}
"$hawser" motion case.toml > cli_motion.txt 2>/dev/null || fail "hawser motion"
same "WF MOTION" cli_motion.txt
same "LF MOTION" cli_motion.txt
same "WF + LF MOTION" cli_motion.txt
"$hawser" motion case.toml --point 0,0,-20 > cli_point.txt 2>/dev/null || fail "hawser motion --point"
same "SPECIFIC FORCE (m/s2), VARYING PART" cli_point.txt
"$hawser" worst-environment case.toml > cli_worst.txt 2>/dev/null || fail "hawser worst-environment"
same "MAXIMUM FORCE (worst combination of environment)" cli_worst.txt
"$hawser" restoring case.toml --direction 0 --offsets 0:50:5 > cli_restoring.txt 2>/dev/null ||
    fail "hawser restoring"
same "RESTORING FORCE, OFFSET TOWARDS 0.0 DEG" cli_restoring.txt
"$hawser" restoring case.toml --yaw 0:10:1 > cli_yaw.txt 2>/dev/null || fail "hawser restoring --yaw"
same "RESTORING MOMENT, HEADING ROTATION" cli_yaw.txt
"$hawser" move case.toml --to 17.5,-8,20 > cli_move.txt 2>/dev/null || fail "hawser move"
same "VESSEL MOVED" cli_move.txt
same "LINE TENSIONS AFTER MOVE" cli_move.txt
# The vessel stays where it was moved: the second move, back to the file's position with the
# winches locked, starts from 17.5 m north, as `hawser move` does on the moved system's file.
"$hawser" move case.toml --to 17.5,-8,20 --write-mooring moved_17.mim > /dev/null 2>&1 ||
    fail "hawser move --write-mooring"
sed 's|^mooring *=.*|mooring = "moved_17.mim"|' case.toml > moved_17.toml
"$hawser" move moved_17.toml --to 12.5,-8,20 > cli_move_back.txt 2>/dev/null ||
    fail "hawser move (back)"
second_block() { # title, file: its second occurrence
    awk -v title="* $1 *" '
        index($0, title) == 2 { n++ }
        n == 2 && on && /^ \* .* \*$/ { exit }
        n == 2 { on = 1; print }' "$2" | sed -e :a -e '/^[[:space:]]*$/{$d;N;ba' -e '}'
}
[ -n "$(block "VESSEL MOVED" cli_move_back.txt)" ] || fail "no move back from hawser move"
[ "$(second_block "VESSEL MOVED" ITEMS.REP)" = "$(block "VESSEL MOVED" cli_move_back.txt)" ] || {
    diff <(second_block "VESSEL MOVED" ITEMS.REP) <(block "VESSEL MOVED" cli_move_back.txt)
    fail "the second move did not start where the first left the vessel"; }
"$hawser" transient case.toml --break 1 --dt 2 --duration 200 > cli_transient.txt 2>/dev/null ||
    fail "hawser transient"
same "TRANSIENT MOTION" cli_transient.txt
"$hawser" characteristics mooring.mim --line 1 > cli_characteristic.txt 2>/dev/null ||
    fail "hawser characteristics"
same "LINE CHARACTERISTIC NO.  1" cli_characteristic.txt
# STATIC FORCE FROM MOORING SYSTEM: each line's fairlead tension at the file's position is the
# one `hawser line` prints (there with 2 decimals, here with 1: 0.05 kN is the rounding).
"$hawser" line mooring.mim > cli_line.txt 2>/dev/null || fail "hawser line"
awk '/Line number/ { n = $NF } /^ Line tension/ { print n, $(NF - 1) }' cli_line.txt > cli_tensions.txt
block "LINE TENSIONS" ITEMS.REP | awk '$1 ~ /^[0-9]+$/ { print $1, $2 }' > menu_tensions.txt
[ "$(wc -l < cli_tensions.txt)" -ge 12 ] || fail "no line tensions from hawser line"
awk 'NR == FNR { t[$1] = $2; next }
     { if (!($1 in t) || (t[$1] - $2 > 0.051 || $2 - t[$1] > 0.051)) bad = bad " " $1; seen++ }
     END { if (bad != "" || seen < 12) { print "lines" bad; exit 1 } }' \
    cli_tensions.txt menu_tensions.txt || fail "mooring force table: tensions differ from hawser line"
# SET STATISTICAL PARAMETERS, duration 1 hour: the second WF table of the report file is the
# WF motion of the case with that duration.
{ cat case.toml; printf '\n[statistics]\nduration_h = 1.0\n'; } > case_1h.toml
"$hawser" motion case_1h.toml --wf > cli_1h.txt 2>/dev/null || fail "hawser motion (1 h)"
second_wf() {
    awk 'index($0, "* WF MOTION *") == 2 { n++ } n == 2 && /^ *$/ { exit } n == 2' ITEMS.REP
}
[ "$(second_wf)" = "$(block "WF MOTION" cli_1h.txt)" ] || {
    diff <(second_wf) <(block "WF MOTION" cli_1h.txt); fail "WF motion over 1 hour differs"; }
[ "$(second_wf)" != "$(block "WF MOTION" cli_motion.txt)" ] ||
    fail "the duration of 1 hour did not change the WF maxima"
# Line 1 deleted, a fixed force of 500 kN north and a reference point: the equilibrium of the
# CLI's.
{ sed '/^\[constants\]/,$d' case.toml; printf '[fixed_force]\nforce_kN = [500.0, 0.0, 0.0]\n';
  sed -n '/^\[constants\]/,$p' case.toml; } > case_fixed.toml
"$hawser" equilibrium case_fixed.toml --broken 1 --reference-point 10,20,0 > cli_fixed.txt 2>/dev/null ||
    fail "hawser equilibrium"
position() { sed -n '/\* EQUILIBRIUM POSITION \*/,/^ *$/p' "$1" | grep -E 'X1|X2|[Hh]eading|[Oo]ffset'; }
[ -n "$(position cli_fixed.txt)" ] || fail "no position in the CLI's equilibrium"
[ "$(position screen.txt)" = "$(position cli_fixed.txt)" ] || {
    diff <(position screen.txt) <(position cli_fixed.txt); fail "modified system: position differs"; }
# DEFINE REFERENCE POINT (10, 20, 0): its block after the position, as the CLI's.
refpoint() { # the block's lines: the title, its dashes, then the "... :" lines
    awk 'index($0, "* REFERENCE POINT *") == 2 { on = 1; next }
         on && /^ -+$/ { next }
         on && /\.\.\. :/ { print; next }
         on { exit }' "$1"
}
[ -n "$(refpoint cli_fixed.txt)" ] || fail "no reference point in the CLI's equilibrium"
[ "$(refpoint screen.txt)" = "$(refpoint cli_fixed.txt)" ] || {
    diff <(refpoint screen.txt) <(refpoint cli_fixed.txt); fail "reference point differs"; }
"$hawser" equilibrium case.toml > cli_intact.txt 2>/dev/null || fail "hawser equilibrium (intact)"
[ "$(position screen.txt)" != "$(position cli_intact.txt)" ] ||
    fail "the deleted line and the fixed force did not change the equilibrium"
# LINE CHARACTERISTICS DATA, segment 1 of characteristic 1 750 m long (700 m in the file): the
# initial line data of line 1 (the report file's second initialisation) are those of
# `hawser line` on the mooring file with that length.
awk '!done && $0 == "1 0 35 0 700.0 1 8497.3" { print "1 0 35 0 750.0 1 8497.3"; done = 1; next }
     { print }' mooring.mim > longer.mim
cmp -s mooring.mim longer.mim && fail "no segment record to lengthen in mooring.mim"
"$hawser" line longer.mim --line 1 > cli_longer.txt 2>/dev/null || fail "hawser line (longer)"
initial() { # initialisation $1 written to the report file: every line's data block
    awk -v wanted="$1" 'index($0, "* INITIAL LINE DATA *") == 2 { n++; next } n == wanted' ITEMS.REP |
        sed '/^ *$/d'
}
"$hawser" line longer.mim > cli_longer_all.txt 2>/dev/null || fail "hawser line (longer, all)"
[ "$(initial 1)" = "$(sed '/^ *$/d' cli_longer_all.txt)" ] || {
    diff <(initial 1) <(sed '/^ *$/d' cli_longer_all.txt); fail "longer segment: the lines differ"; }
grep -q "Horizontal distance to anchor .*1733.43" cli_longer.txt &&
    fail "the longer segment changed nothing"
# RESET VESSEL POSITION to X1 = 20 m (12.5 m in the file): the next initialisation is that of
# `hawser line` on the file with that position (and the longer segment).
awk '!done && $0 == "12.5 -8.0 0.0 20.0" { print "20.0 -8.0 0.0 20.0"; done = 1; next } { print }' \
    longer.mim > moved.mim
cmp -s longer.mim moved.mim && fail "no vessel position record in mooring.mim"
"$hawser" line moved.mim > cli_moved.txt 2>/dev/null || fail "hawser line (moved)"
[ "$(initial 2)" = "$(sed '/^ *$/d' cli_moved.txt)" ] || {
    diff <(initial 2) <(sed '/^ *$/d' cli_moved.txt); fail "moved vessel: the lines differ"; }
cmp -s cli_moved.txt cli_longer_all.txt && fail "the new vessel position changed nothing"
echo "menu items: motion, specific force, maximum force, restoring, mooring force, move, transient,"
echo "characteristics and the modified system as the command line's"
