#!/usr/bin/env bash
# Acceptance scenarios S-07 and S-08 of macros.md 13, which need the menu program's own MODIFY
# SYSTEM and SET STATISTICAL PARAMETERS menus (the input system's scenarios run on a small
# menu tree in tests/unit/mais/test_acceptance.cpp), and the manual's Appendix D macro:
#   S-07: "a" at MODIFY SYSTEM matches two items; in batch, status 1 and both candidates named.
#   S-08: menu answers by prefix ("mod", "stat", "m") and a choice prompt; no error, the SYSTEM
#         menu shown again when the macro ends.
#   Appendix D (D3.3): APPD.MAC, the wave and wind answers with the wave direction from the
#         terminal (*), run interactively on the example's mooring; the printout shows them.
set -u
. "$(dirname "$0")/session.sh"
startup='N\n3\nREPORT.DAT\nN\nScenario\nMenus\n'

rm -rf "$work" && mkdir -p "$work" && cd "$work" || fail "no work directory"
printf "MODIFY SYSTEM ' SYSTEM\na ' MODIFY SYSTEM\n" > A.MAC
printf "${startup}@DO A\n" | "$hawser" /BATCH=ON > s07.txt 2>&1
status=$?
[ "$status" -eq 1 ] || { tail -20 s07.txt; fail "S-07: status $status, not 1"; }
grep -q "Error in batch mode" s07.txt || fail "S-07: no batch error message"
grep "Ambiguous" s07.txt | grep -q "ATA SYSTEM ON/OFF" || fail "S-07: ATA SYSTEM ON/OFF not named"
grep "Ambiguous" s07.txt | grep -q "AUTOMATIC THRUSTER ASSISTANCE DATA" ||
    fail "S-07: AUTOMATIC THRUSTER ASSISTANCE DATA not named"

cat > Q.MAC <<'MAC'
mod ' SYSTEM
stat ' MODIFY SYSTEM
Value ' SET STATISTICAL PARAMETERS
0.95 ' Value of quantile
m ' SET STATISTICAL
Return ' SET STATISTICAL PARAMETERS
Return ' MODIFY SYSTEM
MAC
printf "${startup}@DO Q\n99\n" | "$hawser" > s08.txt 2>&1
status=$?
[ "$status" -eq 0 ] || { tail -20 s08.txt; fail "S-08: status $status"; }
grep -q "Most probable maxima will be calculated" s08.txt || fail "S-08: no 'Most probable maxima'"
! grep -q "^\*\*\* .*\(Error\|Ambiguous\|not\)" s08.txt || { grep "^\*\*\*" s08.txt; fail "S-08: an error"; }
# After the macro's last answer (Return at MODIFY SYSTEM) the SYSTEM menu comes back, and 99 at
# it ends the run.
last_system=$(grep -n "^I *SYSTEM$" s08.txt | tail -1 | cut -d: -f1)
last_modify=$(grep -n "^I *MODIFY SYSTEM$" s08.txt | tail -1 | cut -d: -f1)
[ -n "$last_system" ] && [ -n "$last_modify" ] && [ "$last_system" -gt "$last_modify" ] ||
    fail "S-08: the SYSTEM menu is not shown after the macro"
cp "$here/APPD.MAC" "$example/mooring.mim" "$example/vessel.mos" . || fail "cp"
read_system='READ SYSTEM\nMOORING SYSTEM\nmooring.mim\nALL DATA\nvessel.mos\nY\n115\nReturn\n'
printf "${startup}${read_system}@DO APPD\n45\n99\n" | "$hawser" > appd.txt 2>&1
status=$?
[ "$status" -eq 0 ] || { tail -20 appd.txt; fail "Appendix D: status $status"; }
! grep -q "^\*\*\* .*\(Error\|mismatch\|stopped\|Illegal\)" appd.txt ||
    { grep "^\*\*\*" appd.txt; fail "Appendix D: an error"; }
for expected in "Wave spectrum \.* : JONSWAP" "Significant wave height \.* : *5\.00 m" \
    "Peak period \.* : *7\.00 s" "Gamma \.* : *3\.30" "Sigma B \.* : *0\.09" \
    "Wave direction \.* : *45\.00 deg" "Wind spectrum \.* : ISO 19901-1" \
    "Wind speed \.* : *22\.00 m/s" "Wind direction \.* : *180\.00 deg"; do
    grep -q "$expected" appd.txt || fail "Appendix D: no '$expected' in the printout"
done
echo "S-07, S-08 and the Appendix D macro passed"
