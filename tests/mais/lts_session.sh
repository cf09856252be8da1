#!/usr/bin/env bash
# Acceptance scenario S-16 (macros.md 13): the manual's long-term simulation example (manual
# 3.8.6: MAIN.MAC calling `@do CYCLE 2`, CYCLE.MAC, ENV.DAT, as printed, on the shipped example's
# files) in batch. Its RES.DAT and ID_RES.DAT are those of formats.md 9 (4 lines, the sets start
# with T1 T2 = 1 1 and 1 2; the 8 names), and RES.DAT is byte for byte what `hawser lts` writes
# for the same records and picks on the same files.
set -u
. "$(dirname "$0")/session.sh"
session_folder "$example/mooring.mim" "$example/vessel.mos" "$here/MAIN.MAC" "$here/CYCLE.MAC" \
    "$here/ENV.DAT"
mkdir -p cli || fail "no cli directory"
run_batch '@DO MAIN\n99\n'
[ -f RES.DAT ] || fail "no RES.DAT"
[ "$(wc -l < RES.DAT)" -eq 4 ] || { cat RES.DAT; fail "RES.DAT has not 4 lines"; }
[ "$(awk '{ print NF }' RES.DAT | tr '\n' ' ')" = "5 3 5 3 " ] ||
    fail "RES.DAT lines are not 5 and 3 values per set"
[ "$(awk 'NR == 1 || NR == 3 { print $1, $2 }' RES.DAT | tr '\n' ' ')" = "1.00000 1.00000 1.00000 2.00000 " ] ||
    { cat RES.DAT; fail "T1 T2 of the sets are not (1, 1) and (1, 2)"; }
cat > expected_id.txt <<'IDS'
    1  TIME1 on ENVFIL
    2  TIME2 on ENVFIL
    3  X_pos Equilibrium
    4  Y_pos Equilibrium
    5  YAW      Equilibrium
    6  Total environmental force,     kN
    7  Environmental force direction, deg
    8  Total yaw moment, kNm
IDS
cmp -s ID_RES.DAT expected_id.txt || { diff ID_RES.DAT expected_id.txt; fail "ID_RES.DAT differs from formats.md 9.2"; }
sed -n 2,3p REPORT.DAT | tr '\n' '|' | grep -q "Long-term test| Two environments|" ||
    fail "the report file does not start with the identification texts"
# The same records and picks through `hawser lts`: the same RES.DAT, byte for byte.
cat > lts_case.toml <<'CASE'
mooring = "mooring.mim"
vessel = "vessel.mos"
dof = 3
CASE
"$hawser" lts lts_case.toml ENV.DAT -q --values-per-record 5 -o cli/RES.DAT --id cli/ID_RES.DAT \
    --pick "TIME1 on ENVFIL;TIME2 on ENVFIL;X_pos Equilibrium;Y_pos Equilibrium" \
    --pick "YAW      Equilibrium;Total environmental force,;Environmental force direction" \
    --pick "Total yaw moment, kNm" > cli.txt 2>&1 || { cat cli.txt; fail "hawser lts"; }
cmp RES.DAT cli/RES.DAT || { diff RES.DAT cli/RES.DAT; fail "RES.DAT differs from hawser lts's"; }
cmp ID_RES.DAT cli/ID_RES.DAT || fail "ID_RES.DAT differs from hawser lts's"
# S-17: the default of `Values per record (5,10 or 100)` (10): 2 lines of 8 values.
mkdir -p s17 && cp mooring.mim vessel.mos MAIN.MAC ENV.DAT s17/ || fail "cp s17"
sed "s|^5                   ' Values per record|/                   ' Values per record|" CYCLE.MAC > s17/CYCLE.MAC
grep -q "^/ .*Values per record" s17/CYCLE.MAC || fail "S-17: no values-per-record line to change"
(cd s17 && printf '@DO MAIN\n99\n' | "$hawser" /BATCH=ON > screen.txt 2>&1) || fail "S-17 session"
[ "$(awk '{ print NF }' s17/RES.DAT | tr '\n' ' ')" = "8 8 " ] || { cat s17/RES.DAT; fail "S-17: not 2 lines of 8"; }
# Past the last record: the application error of LE-8, in batch status 1.
printf '@DO MAIN\n@DO CYCLE\n' | "$hawser" /BATCH=ON > past.txt 2>&1
status=$?
[ "$status" -eq 1 ] || fail "a third record: status $status, not 1"
grep -q "End of environment file ENV.DAT" past.txt || fail "no end-of-file message"
echo "LTS session: RES.DAT and ID_RES.DAT as hawser lts writes them"
