#!/usr/bin/env bash
# Installs the Debian packages hawser needs to build, test and benchmark.
# Only packages that are missing are installed, so a second run does nothing.
set -euo pipefail

packages=(
    cmake g++ make pkg-config
    libeigen3-dev      # linear algebra
    libfmt-dev         # formatting
    libcli11-dev       # command line
    nlohmann-json3-dev # JSON output
    libtomlplusplus-dev # TOML case files
    libboost-dev       # Boost.Math (root bracketing, special functions)
    libtbb-dev         # oneTBB: the lines of a system, the sea states of a study in parallel
    libsqlite3-dev     # the result store of a long-term simulation (resumable after a stop)
    coinor-libclp-dev  # COIN-OR Clp: the linear programmes of the tension optimisation
    libopenmpi-dev openmpi-bin # `hawser lts` over the ranks of an MPI job (clusters)
    libedit-dev        # line editing and history at the MAIS terminal (BSD licence)
    libgtest-dev libgmock-dev
    libbenchmark-dev
    clang libclang-rt-14-dev # libFuzzer targets
    clang-format       # the format test (Debian 12: version 14, the pinned one)
    python3-dev pybind11-dev python3-numpy python3-pytest # the Python module and its tests
    python3-matplotlib python3-venv                       # its example; pip install into a venv
    libplplot-dev plplot-driver-cairo # plots (hawser plot): PLplot and its SVG/PNG/PDF drivers
    tmux               # the menu program tried in a real terminal (tests/mais/menu_tmux.sh)
)

missing=()
for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$p")
    fi
done

if [ ${#missing[@]} -eq 0 ]; then
    exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
    sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
