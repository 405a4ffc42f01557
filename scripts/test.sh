#!/usr/bin/env bash
# Installs what is missing, builds Dexplan (release preset) and runs the whole test suite.
#   scripts/test.sh            the suite on the release build
#   scripts/test.sh --asan     also the suite on the AddressSanitizer + UBSan debug build
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
bash scripts/install-deps.sh
# Let ccache share compiled objects between clones in different folders.
export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=1

jobs=$(nproc)
run_suite() {
    local preset=$1
    cmake --preset "$preset" >/dev/null
    cmake --build --preset "$preset" -j "$jobs"
    ctest --preset "$preset" -j "$jobs"
}

run_suite release
if [ "${1:-}" = "--asan" ]; then
    run_suite debug
fi
