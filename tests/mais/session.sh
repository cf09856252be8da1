# What the tests of batch sessions of the menu program share (sourced, not run): the arguments
# HAWSER EXAMPLE_DIR WORK_DIR as $hawser, $example and $work, this folder as $here, `fail`, a
# fresh work folder with the session's files, and a batch run that must end with status 0.
hawser=$1
example=$2
work=$3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
fail() {
    echo "FAIL: $1"
    exit 1
}
# session_folder FILE...: $work emptied and made, the files copied into it, and it the current
# folder.
session_folder() {
    rm -rf "$work" && mkdir -p "$work" || fail "no work directory"
    cp "$@" "$work/" || fail "cp"
    cd "$work" || fail "cd"
}
# run_batch TEXT: the program in batch with TEXT (printf's format) on standard input, its screen
# in screen.txt; fails the test unless it ends with status 0.
run_batch() {
    printf "$1" | "$hawser" /BATCH=ON > screen.txt 2>&1
    status=$?
    [ "$status" -eq 0 ] || {
        tail -30 screen.txt
        fail "the session ended with status $status"
    }
}
