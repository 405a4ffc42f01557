#!/usr/bin/env bash
# Benchmarks: the kernel costs (Google Benchmark) and the end-to-end workloads of
# docs/performance.md through dexplan-cli, with 1 and 2 threads, peak memory and the speed-up
# over the reference evaluator. Timings are printed, never checked.
#   scripts/bench.sh            everything
#   scripts/bench.sh --quick    the end-to-end table only, one repetition
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" >/dev/null
cli=build/release/app/dexplan-cli
cache=$(mktemp -d)
out=$(mktemp -d)
trap 'rm -rf "$cache" "$out"' EXIT

echo "machine: $(nproc) cores, $(awk '/MemTotal/ {printf "%.0f GiB", $2/1048576}' /proc/meminfo), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "date:    $(date -u +%Y-%m-%d)"
echo

# measure NAME TASK THREADS [extra args]: prints wall seconds, peak MiB and the CLI's own counts.
measure() {
    local name=$1 task=$2 threads=$3
    shift 3
    local log="$out/$name.log"
    /usr/bin/time -f "%e %M" -o "$out/time" "$cli" plan "$task" -o "$out/$name.json" --threads "$threads" \
        --cache "$cache" "$@" >"$log" 2>&1 || true
    read -r wall rss <"$out/time"
    local evals plan_s
    evals=$(grep -o '"evaluations": [0-9]*' "$out/$name.json" | head -1 | grep -o '[0-9]*$' || echo 0)
    plan_s=$(grep -o '"elapsed_s": [0-9.e+-]*' "$out/$name.json" | grep -o '[0-9.e+-]*$' || echo 0)
    printf "%-34s %2s threads  %8.3f s planning  %8.3f s total  %10s evaluations  %7.0f evals/s  %6.0f MiB\n" \
        "$name" "$threads" "$plan_s" "$wall" "$evals" "$(awk -v e="$evals" -v s="$plan_s" 'BEGIN{print (s>0)?e/s:0}')" \
        "$(awk -v k="$rss" 'BEGIN{print k/1024}')"
}

echo "== map building (no cache)"
for task in samples/tasks/paper_problem1_2d.json samples/tasks/paper_problem2_dlr.json; do
    /usr/bin/time -f "%e %M" -o "$out/time" "$cli" maps "$task" --no-cache | head -1
    read -r wall rss <"$out/time"
    printf "   %s: %.2f s wall, %.0f MiB\n" "$(basename "$task")" "$wall" "$(awk -v k="$rss" 'BEGIN{print k/1024}')"
done
echo

echo "== end to end (maps cached)"
for task in paper_problem1_2d paper_problem2_dlr paper_problem3_2d dlr_problem3_sphere dlr_problem3_ycb; do
    f=samples/tasks/$task.json
    "$cli" maps "$f" --cache "$cache" >/dev/null
    measure "$task" "$f" 1
    measure "$task" "$f" 2
done
echo

echo "== fast path against the reference evaluator (same run, one thread)"
# The reference evaluator (Algorithms 1-3 literally) on Problem 1 and on reduced instances of the
# others (benchmarks/tasks/), which it finishes in seconds.
for f in samples/tasks/paper_problem1_2d.json benchmarks/tasks/problem2_reduced.json \
    benchmarks/tasks/problem3_2d_reduced.json benchmarks/tasks/problem3_sphere_reduced.json; do
    task=$(basename "$f" .json)
    "$cli" maps "$f" --cache "$cache" >/dev/null
    measure "$task (reference)" "$f" 1 --reference
    measure "$task (fast)" "$f" 1
    awk -v r="$(grep -o '"elapsed_s": [0-9.e+-]*' "$out/$task (reference).json" | grep -o '[0-9.e+-]*$')" \
        -v f="$(grep -o '"elapsed_s": [0-9.e+-]*' "$out/$task (fast).json" | grep -o '[0-9.e+-]*$')" \
        'BEGIN { if (f > 0) printf "   speed-up of the fast path: %.1fx\n", r / f }'
done
echo

if [ "${1:-}" != "--quick" ]; then
    echo
    echo "== kernels"
    build/release/benchmarks/dexplan-bench-kernels --benchmark_min_time=0.2
fi
