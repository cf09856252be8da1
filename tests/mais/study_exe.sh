#!/usr/bin/env bash
# The menu program's study as a "command" of the robustness tool mutate_case.py (in
# ../shared/tools beside the checkout), which runs `EXE SUBCOMMAND case.toml` in a copy of the
# example folder with one file mutated: SUBCOMMAND is ignored, and the study (study.mac,
# reading mooring.mim and vessel.mos of that folder) runs in batch in the case's folder. HAWSER
# names the program (default: build/release/hawser of this checkout).
here=$(cd "$(dirname "$0")" && pwd)
hawser=${HAWSER:-$here/../../build/release/hawser}
cd "$(dirname "$2")" || exit 2
echo "@DO study" | exec "$hawser" /BATCH=ON
