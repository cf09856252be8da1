#!/usr/bin/env bash
# `hawser lts` over MPI ranks: 3 ranks (oversubscribed), 1 rank and the threaded run give the
# same response and identification files byte for byte; a 3-rank job killed (every process, as a
# lost node would) and started again resumes from rank 0's store to the same files; the summary
# gives the ranks; a plain `hawser lts` does not initialise MPI.
# Usage: lts_mpi.sh HAWSER EXAMPLE_DIR WORK_DIR
set -u
hawser=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
example=$(cd "$2" && pwd)
work=$3
rm -rf "$work"
mkdir -p "$work"
cd "$work" || exit 2
failures=0
fail() {
    echo "FAIL $*"
    failures=$((failures + 1))
}
# mpirun refuses root unless told; --bind-to none: the ranks share the machine's cores with
# whatever else runs (a test machine), as the threaded run does.
mpirun=(mpirun --oversubscribe --bind-to none)
if [ "$(id -u)" -eq 0 ]; then mpirun+=(--allow-run-as-root); fi

# 60 sea states of the example: the design storm's direction, Hs from 3 to 9 m.
for k in $(seq 1 60); do
    hs=$(awk -v k="$k" 'BEGIN { printf "%.2f", 3 + 6 * ((k * 37) % 60) / 59 }')
    tp=$(awk -v h="$hs" 'BEGIN { printf "%.2f", 4.5 * sqrt(h) }')
    echo "2021 1 $(((k - 1) / 8 + 1)) $((((k - 1) % 8) * 3)) $k WA JO $hs $tp / 3.3 / / 180 0 WI I $(awk -v h="$hs" 'BEGIN { printf "%.1f", 3 * h }') 10 180 CU 0.5 180 0"
done > storm.env
picks="TIME5 on ENVFIL;X_pos Equilibrium;Max total tension, kN, line *;Surge LF StD"
lts() { "$hawser" lts "$example/case.toml" storm.env --pick "$picks" -q "$@"; }

# Exit 0, or 1 when some sea states have no answer: either way the files hold every sea state.
finished() { [ "$1" -le 1 ] && grep -q '^LTS: 60 sea states' "$2"; }

lts -o threads.dat --id threads_id.dat --threads 2 > threads.log 2>&1
finished $? threads.log || fail "the threaded run: $(tail -3 threads.log)"
if grep -q "MPI" threads.log; then fail "the threaded run speaks of MPI: $(cat threads.log)"; fi

"${mpirun[@]}" -np 3 "$hawser" lts "$example/case.toml" storm.env --pick "$picks" -q \
    -o three.dat --id three_id.dat --threads 1 > three.log 2>&1
finished $? three.log || fail "3 ranks: $(tail -5 three.log)"
grep -q "^ over 3 MPI ranks of 1 thread each" three.log || fail "3 ranks: the summary: $(cat three.log)"
[ "$(grep -c '^LTS: ' three.log)" -eq 1 ] || fail "3 ranks: not one summary: $(cat three.log)"
cmp -s threads.dat three.dat && cmp -s threads_id.dat three_id.dat && echo "ok   3 ranks: files identical to the threaded run's" ||
    fail "3 ranks: the files differ from the threaded run's"

"${mpirun[@]}" -np 1 "$hawser" lts "$example/case.toml" storm.env --pick "$picks" -q \
    -o one.dat --id one_id.dat > one.log 2>&1
finished $? one.log || fail "1 rank: $(tail -5 one.log)"
grep -q "^ over 1 MPI rank of" one.log || fail "1 rank: the summary: $(cat one.log)"
cmp -s threads.dat one.dat && cmp -s threads_id.dat one_id.dat && echo "ok   1 rank: files identical to the threaded run's" ||
    fail "1 rank: the files differ from the threaded run's"

# A 3-rank job killed (SIGKILL to mpirun and every rank) at random moments, then run to the end.
# The sea states in the store (0 without one), read beside the running job (SQLite's WAL).
stored_count() {
    /usr/bin/python3 -c 'import sqlite3, sys
try:
    print(sqlite3.connect("file:part.dat.lts.db?mode=ro", uri=True, timeout=5).execute("select count(*) from sea_state").fetchone()[0])
except sqlite3.Error:
    print(0)' 2> /dev/null || echo 0
}
for trial in 1 2 3; do
    rm -f part.dat* part_id.dat
    for kill in 1 2; do
        setsid "${mpirun[@]}" -np 3 "$hawser" lts "$example/case.toml" storm.env --pick "$picks" \
            -q -o part.dat --id part_id.dat --threads 1 > /dev/null 2>&1 &
        pid=$!
        # Once this job stored a sea state, a kill some moments later falls in the computation
        # (the 60 sea states take about half a second).
        before=$(stored_count)
        for _ in $(seq 1 200); do
            [ "$(stored_count)" -gt "$before" ] && break
            sleep 0.01
        done
        sleep "$(printf "0.%02d" $((RANDOM % 8)))"
        # mpirun starts each rank in a process group of its own, in mpirun's session (setsid:
        # the session is this job's alone): every process of the session, by its id.
        kill -9 $(ps -o pid= -s "$pid") 2> /dev/null
        wait "$pid" 2> /dev/null
        for _ in $(seq 1 100); do
            [ -z "$(ps -o pid= -s "$pid")" ] && break
            sleep 0.05
        done
    done
    "${mpirun[@]}" -np 3 "$hawser" lts "$example/case.toml" storm.env --pick "$picks" -q \
        -o part.dat --id part_id.dat --threads 1 > part.log 2>&1
    if ! finished $? part.log; then
        fail "trial $trial: the resumed job: $(tail -5 part.log)"
        continue
    fi
    counts=$(sed -n 's/^LTS: \([0-9]*\) sea states (\([0-9]*\) computed now, \([0-9]*\) from the store).*/\1 \2 \3/p' part.log)
    read -r total now stored <<< "$counts"
    if [ "${total:-0}" -ne 60 ] || [ $((now + stored)) -ne 60 ]; then
        fail "trial $trial: counts '$counts'"
    fi
    if cmp -s threads.dat part.dat && cmp -s threads_id.dat part_id.dat; then
        echo "ok   trial $trial: killed twice, resumed with $stored of 60 stored: files identical"
    else
        fail "trial $trial: the resumed job's files differ from the threaded run's"
    fi
done

# A store of another run: rank 0 says so once and the job exits 2, the other ranks quietly (a
# rank that exited non-zero first would make mpirun kill rank 0 before it wrote its message: a
# race, so tried a few times).
for attempt in 1 2 3 4; do
    output=$("${mpirun[@]}" -np 3 "$hawser" lts "$example/case.toml" storm.env -q -o three.dat \
        --id three_id.dat 2>&1)
    status=$?
    if [ "$status" -ne 2 ] || [ "$(grep -c "another run" <<< "$output")" -ne 1 ]; then
        fail "a store of another run under MPI, attempt $attempt: exit $status: $output"
        break
    fi
done
[ "$status" -eq 2 ] && echo "ok   a store of another run under MPI (exit 2, said once)"
# An input error every rank finds alike (a pick no case has): rank 0 says it once, exit 2.
output=$("${mpirun[@]}" -np 3 "$hawser" lts "$example/case.toml" storm.env --pick "No such pick" \
    -q -o bad.dat 2>&1)
status=$?
if [ "$status" -ne 2 ] || [ "$(grep -c "no pick item is named" <<< "$output")" -ne 1 ]; then
    fail "an input error under MPI: exit $status: $output"
else
    echo "ok   an input error under MPI (exit 2, said once)"
fi
# A plain `hawser lts` does not start MPI: MPI_Init would load Open MPI's components (mca_*).
if command -v strace > /dev/null; then
    strace -f -e trace=openat -o plain.strace "$hawser" lts "$example/case.toml" storm.env \
        --pick "$picks" -q -o threads.dat --id threads_id.dat > /dev/null 2>&1
    if grep -q "mca_" plain.strace; then
        fail "a plain hawser lts initialised MPI"
    else
        echo "ok   a plain hawser lts does not initialise MPI"
    fi
fi
[ "$failures" -eq 0 ] || exit 1
