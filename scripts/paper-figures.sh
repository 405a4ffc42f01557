#!/usr/bin/env bash
# Regenerates every number, table and image of docs/paper-comparison.md from the sample tasks:
# builds dexplan-cli, times the map builds, plans each of the paper's problems twice (the lower
# planning time is reported; the two results must agree), runs the variants and the reference
# evaluator, then fills the document's generated blocks and writes docs/images/
# (scripts/paper-figures.py). About ten minutes on two cores.
#   scripts/paper-figures.sh
# Environment: DEXPLAN_BUILD_DIR (default build/paper), DEXPLAN_THREADS (default: all cores).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
build=${DEXPLAN_BUILD_DIR:-$root/build/paper}
threads=${DEXPLAN_THREADS:-$(nproc)}
cli=$build/app/dexplan-cli
work=$build/paper-figures

if [ ! -f "$build/CMakeCache.txt" ]; then
    cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDEXPLAN_BUILD_GUI=OFF >/dev/null
fi
cmake --build "$build" -j "$(nproc)" --target dexplan-cli >/dev/null

rm -rf "$work"
mkdir -p "$work/cache"
tasks=samples/tasks

{
    echo "cores=$(nproc)"
    echo "cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
    echo "threads=$threads"
    echo "date=$(date -u +%Y-%m-%d)"
    echo "load=$(cut -d' ' -f1-3 /proc/loadavg)"
    echo "version=$("$cli" --version | head -1)"
    echo "build=$(git -C "$root" describe --always --dirty 2>/dev/null || echo unknown)"
} >"$work/meta.txt"

now() { date +%s.%N; }

# The maps of each hand, built from scratch and timed, then cached for the planning runs.
: >"$work/maps_times.txt"
for t in paper_problem1_2d paper_problem2_dlr paper_problem3_2d dlr_problem3_sphere; do
    start=$(now)
    "$cli" maps "$tasks/$t.json" --no-cache --threads "$threads" >"$work/$t.maps.txt" 2>&1
    echo "$t $(awk -v a="$start" -v b="$(now)" 'BEGIN { printf "%.3f", b - a }')" >>"$work/maps_times.txt"
    "$cli" maps "$tasks/$t.json" --cache "$work/cache" --threads "$threads" >/dev/null 2>&1
done

# plan NAME OUTPUT [options]: exit 0 (solved) and 6 (no start pose valid) are both results.
plan() {
    local name=$1 out=$2
    shift 2
    local rc=0
    "$cli" plan "$tasks/$name.json" -o "$work/$out.json" --cache "$work/cache" --threads "$threads" -v "$@" \
        >"$work/$out.log" 2>&1 || rc=$?
    if [ "$rc" -ne 0 ] && [ "$rc" -ne 6 ]; then
        echo "paper-figures: dexplan-cli plan $name failed ($rc); see $work/$out.log" >&2
        exit 1
    fi
    echo "  $out: $(grep -m1 '^problem' "$work/$out.log")"
}

for t in paper_problem1_2d paper_problem3_2d dlr_problem3_sphere dlr_problem3_ycb; do
    if "$cli" info "$tasks/$t.json" >"$work/$t.info.txt" 2>&1; then
        extra=()
        case $t in
            paper_problem3_2d) extra=(--heatmap "$work/$t.png") ;;
            dlr_problem3_sphere) extra=(--heatmap "$work/$t.png" --heatmap-axes xz) ;;
        esac
        plan "$t" "$t.run1" --csv "$work/$t.csv" "${extra[@]}"
        plan "$t" "$t.run2"
    else
        echo "  $t: skipped ($(tail -1 "$work/$t.info.txt"))"
    fi
done
"$cli" info "$tasks/paper_problem2_dlr.json" >"$work/paper_problem2_dlr.info.txt"
plan paper_problem2_dlr paper_problem2_dlr.run1 --csv "$work/paper_problem2_dlr.csv" \
    --heatmap "$work/paper_problem2_dlr.xz.png" --heatmap-axes xz
plan paper_problem2_dlr paper_problem2_dlr.run2 --heatmap "$work/paper_problem2_dlr.xy.png" --heatmap-axes xy

for v in paper_problem1_2d_variant_friction paper_problem1_2d_variant_lambda2 paper_problem2_dlr_variant_paper_points \
    paper_problem3_2d_variant_lambda2; do
    plan "$v" "$v"
done

# The paper's Algorithms 1-3 literally (one thread, no pruning), for the times and as a cross-check.
for t in paper_problem1_2d paper_problem2_dlr paper_problem3_2d dlr_problem3_sphere dlr_problem3_ycb; do
    if [ -f "$work/$t.run1.json" ]; then
        plan "$t" "$t.reference" --reference
    fi
done

python3 "$root/scripts/paper-figures.py" "$work" "$root"
