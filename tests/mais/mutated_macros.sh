#!/usr/bin/env bash
# Bad answers at every prompt of a batch session (macros.md 11, dialogue.md IN-1): the example's
# study (examples/semi-400m/study.mac with its LTS cycle study-cycle.mac) run once for every
# answer line with that line's answer replaced by a wrong one (in turn a word, a number out of
# every range, a negative number, a huge number, an unknown MAIS command). Each run must end by
# itself with status 0 (the prompt took the answer: a text or a file name), 1 with the batch
# error message of the manual's input system, or 2 (standard input ended); never a crash or a
# hang.
set -u
hawser=$1
example=$2
work=$3
fail() { echo "FAIL: $1"; exit 1; }
rm -rf "$work" && mkdir -p "$work" || fail "no work directory"
bad=("zzz" "1e999" "-7" "99999999" "@NOSUCH")
runs=0
errors=0
declare -A by_status=([0]=0 [1]=0 [2]=0)
for macro in study.mac study-cycle.mac; do
    lines=$(wc -l < "$example/$macro")
    for ((i = 1; i <= lines; i++)); do
        line=$(sed -n "${i}p" "$example/$macro")
        # Comment lines, blank lines and MAIS commands are not answers.
        first=$(printf '%s' "$line" | sed 's/^[[:space:]]*//' | cut -c1)
        [ -z "$first" ] || [ "$first" = "'" ] || [ "$first" = "@" ] && continue
        answer=${bad[$((runs % ${#bad[@]}))]}
        dir="$work/run$runs"
        mkdir -p "$dir"
        for f in study.mac study-cycle.mac mooring.mim vessel.mos hindcast.env; do
            cp "$example/$f" "$dir/"
        done
        # The answer replaced, the identifier kept (so the wrong answer reaches its prompt).
        identifier=""
        case "$line" in *"'"*) identifier=" '${line#*\'}" ;; esac
        awk -v n="$i" -v text="$answer$identifier" 'NR == n { print text; next } { print }' \
            "$example/$macro" > "$dir/$macro"
        (cd "$dir" && echo "@DO study" | timeout 60 "$hawser" /BATCH=ON > screen.txt 2>&1)
        status=$?
        runs=$((runs + 1))
        [ "$status" -le 2 ] && by_status[$status]=$((by_status[$status] + 1))
        case "$status" in
        0 | 2) ;;
        1)
            grep -q "Error in batch mode - MIMOSA terminated" "$dir/screen.txt" || {
                echo "$macro line $i ($answer): status 1 without the batch error message"
                errors=$((errors + 1)); }
            ;;
        *)
            echo "$macro line $i ($answer): status $status"; tail -3 "$dir/screen.txt"
            errors=$((errors + 1))
            ;;
        esac
        [ "$status" -le 2 ] && rm -rf "$dir"
    done
done
[ "$runs" -ge 60 ] || fail "only $runs answer lines mutated"
[ "$errors" -eq 0 ] || fail "$errors of $runs mutated sessions did not end cleanly"
echo "mutated macros: $runs sessions, each a bad answer at one prompt, all ended cleanly"
echo "(status 0: ${by_status[0]}, status 1: ${by_status[1]}, status 2: ${by_status[2]})"
