#!/usr/bin/env bash
# Installs what is missing, builds Dexplan (release preset) and starts the desktop application
# on the bundled sample task. Extra arguments go to the application.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
bash scripts/install-deps.sh
# Let ccache share compiled objects between clones in different folders.
export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=1
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
task="$root/samples/tasks/paper_problem1_2d.json"
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
    echo "run: no display; starting under xvfb-run (nothing will be visible)" >&2
    exec xvfb-run -a -s '-screen 0 1280x800x24' build/release/app/dexplan "$task" "$@"
fi
exec build/release/app/dexplan "$task" "$@"
