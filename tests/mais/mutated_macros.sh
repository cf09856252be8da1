#!/usr/bin/env bash
# Bad answers at the prompts of batch sessions (macros.md 11, dialogue.md IN-1): the example's
# study (examples/semi-400m/study.mac with its LTS cycle study-cycle.mac), and the sessions of
# semi400_items.mac, semi400_draw.mac, semi400_distances.mac and semi400_optimise.mac, each run
# once for a mutated answer line with that line's answer replaced by a wrong one (in turn a word,
# a number out of every range, a negative number, a huge number, an unknown MAIS command). A
# sample of the answer lines is mutated, to keep the run short (about a minute): every second of
# the study's, every $stride-th of the items, draw and distances sessions', every
# (2 x $stride)-th of the optimisation's (mostly its per-line weights), each macro from a
# different first line. Each run must end by itself with status 0 (the prompt took the answer: a
# text or a file name), 1 with the batch error message of the manual's input system, or 2
# (standard input ended); never a crash or a hang.
set -u
. "$(dirname "$0")/session.sh"
rm -rf "$work" && mkdir -p "$work" || fail "no work directory"
bad=("zzz" "1e999" "-7" "99999999" "@NOSUCH")
stride=5
runs=0
errors=0
declare -A by_status=([0]=0 [1]=0 [2]=0)
# mutate DIR MACRO ENTRY STEP FIRST FILE...: MACRO (in DIR) with each STEP-th answer line from
# the FIRST-th mutated in turn, the session started by `@DO ENTRY` in a folder with the FILEs.
mutate() {
    local from=$1 macro=$2 entry=$3 step=$4 first=$5
    shift 5
    local lines i line answer dir identifier status count=0
    lines=$(wc -l < "$from/$macro")
    for ((i = 1; i <= lines; i++)); do
        line=$(sed -n "${i}p" "$from/$macro")
        # Comment lines, blank lines and MAIS commands are not answers.
        first_char=$(printf '%s' "$line" | sed 's/^[[:space:]]*//' | cut -c1)
        [ -z "$first_char" ] || [ "$first_char" = "'" ] || [ "$first_char" = "@" ] && continue
        count=$((count + 1))
        [ $(((count - first) % step)) -eq 0 ] || continue
        answer=${bad[$((runs % ${#bad[@]}))]}
        dir="$work/run$runs"
        mkdir -p "$dir"
        cp "$@" "$dir/" || fail "cp"
        # The answer replaced, the identifier kept (so the wrong answer reaches its prompt).
        identifier=""
        case "$line" in *"'"*) identifier=" '${line#*\'}" ;; esac
        awk -v n="$i" -v text="$answer$identifier" 'NR == n { print text; next } { print }' \
            "$from/$macro" > "$dir/$macro"
        (cd "$dir" && echo "@DO $entry" | timeout 60 "$hawser" /BATCH=ON > screen.txt 2>&1)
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
}
study_files=("$example"/{study.mac,study-cycle.mac,mooring.mim,vessel.mos,hindcast.env})
mutate "$example" study.mac study 2 0 "${study_files[@]}"
mutate "$example" study-cycle.mac study 2 1 "${study_files[@]}"
study_runs=$runs
mutate "$here" semi400_items.mac semi400_items "$stride" 1 \
    "$example"/{mooring.mim,vessel.mos,case.toml} "$here/semi400_items.mac"
mutate "$here" semi400_draw.mac semi400_draw "$stride" 2 \
    "$example"/{mooring.mim,vessel.mos} "$here/semi400_draw.mac"
mutate "$here" semi400_distances.mac semi400_distances "$stride" 3 \
    "$example"/{mooring.mim,vessel.mos} "$here/semi400_distances.mac"
mutate "$here" semi400_optimise.mac semi400_optimise $((2 * stride)) 4 \
    "$example"/{mooring.mim,vessel.mos} "$here/semi400_optimise.mac"
[ "$study_runs" -ge 30 ] || fail "only $study_runs answer lines of the study mutated"
[ $((runs - study_runs)) -ge 15 ] || fail "only $((runs - study_runs)) answer lines of the items and draw sessions mutated"
[ "$errors" -eq 0 ] || fail "$errors of $runs mutated sessions did not end cleanly"
echo "mutated macros: $runs sessions ($study_runs of the study), each a bad answer at one prompt, all ended cleanly"
echo "(status 0: ${by_status[0]}, status 1: ${by_status[1]}, status 2: ${by_status[2]})"
