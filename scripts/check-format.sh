#!/usr/bin/env bash
# Fails when a C++ file of the repository is not formatted as .clang-format says (run
# `make format` to fix). clang-format 14 is the pinned version (style.md 3.7): other versions
# format some constructs differently, so with another one the check is skipped locally (exit 77,
# ctest's SKIP_RETURN_CODE) and fails in CI (CI=true).
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
cd "$root"
pinned=14
clang_format=${CLANG_FORMAT:-clang-format}
version=$("$clang_format" --version 2>/dev/null | sed -nE 's/.*clang-format version ([0-9]+).*/\1/p' || true)
if [ "$version" != "$pinned" ]; then
    echo "check-format: needs clang-format $pinned, found '${version:-none}' ($clang_format)"
    [ "${CI:-}" = true ] && exit 1
    exit 77
fi
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
    mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
else # a source tree without git (an unpacked archive)
    mapfile -t files < <(find src tests bench -name '*.cpp' -o -name '*.hpp' | sort)
fi
if ! "$clang_format" --dry-run --Werror "${files[@]}"; then
    echo "check-format: the files above differ from .clang-format; run 'make format'"
    exit 1
fi
echo "check-format: ${#files[@]} files formatted"
