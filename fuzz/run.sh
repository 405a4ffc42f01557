#!/usr/bin/env bash
# Runs the fuzz targets for a while each and says what they found.
#   fuzz/run.sh BUILD_DIR SECONDS [TARGET...]     (targets: task hand_profile urdf mesh result; default all)
# Each target starts from its checked-in corpus (fuzz/corpus/TARGET, copied: the checkout is not
# written) plus the project's own files of its kind as seeds, with its dictionary. Crashes, leaks,
# timeouts and out-of-memory inputs are kept under $FUZZ_OUT (default build dir/fuzz-out), and the
# grown corpus too. FUZZ_FLAGS adds libFuzzer flags (e.g. "-fork=1 -ignore_crashes=1" to go on
# after a crash). Exit status: 0 if no target found anything.
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:?usage: fuzz/run.sh BUILD_DIR SECONDS [TARGET...]}
seconds=${2:?usage: fuzz/run.sh BUILD_DIR SECONDS [TARGET...]}
shift 2
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(task hand_profile urdf mesh result)
out=${FUZZ_OUT:-$build/fuzz-out}
mkdir -p "$out"

# Seeds of each kind from the project's own files (a mesh seed is its extension's byte + the file).
seeds() {
    local target=$1 dir=$2 f
    mkdir -p "$dir"
    case $target in
        task) cp "$root"/samples/tasks/*.json "$root"/tests/data/tasks/*.json "$dir"/ ;;
        hand_profile) for f in "$root"/samples/hands/*/*.profile.json "$root"/tests/data/hands/*.profile.json \
                               "$root"/tests/data/hands/pkg/*.profile.json; do
                          cp "$f" "$dir/$(basename "$(dirname "$f")")_$(basename "$f")"; done ;;
        urdf) for f in "$root"/samples/hands/*/*.urdf "$root"/tests/data/hands/*.urdf \
                       "$root"/tests/data/hands/pkg/*/urdf/*.urdf; do cp "$f" "$dir"/; done ;;
        mesh) for f in "$root"/samples/objects/*.obj; do
                  { printf '\001'; cat "$f"; } > "$dir/obj_$(basename "$f")"; done ;;
        result) ;;
    esac
}

status=0
summary=()
for t in "${targets[@]}"; do
    bin="$build/fuzz/fuzz_$t"
    if [ ! -x "$bin" ]; then
        summary+=("$t: no executable $bin")
        status=1
        continue
    fi
    corpus="$out/corpus/$t"
    seed="$out/seeds/$t"
    rm -rf "$seed" && mkdir -p "$corpus" && cp -n "$root/fuzz/corpus/$t"/* "$corpus"/ 2>/dev/null
    seeds "$t" "$seed"
    dict=()
    [ -f "$root/fuzz/dicts/$t.dict" ] && dict=(-dict="$root/fuzz/dicts/$t.dict")
    log="$out/$t.log"
    # One process, one job: the machine is shared. -timeout: one input may take 10 s at most;
    # -rss_limit_mb: a reader may use 2 GiB at most.
    # shellcheck disable=SC2086
    ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1} \
    LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/fuzz/lsan.supp:print_suppressions=0} \
    UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
    ASAN_SYMBOLIZER_PATH=${ASAN_SYMBOLIZER_PATH:-$(command -v llvm-symbolizer || true)} \
        "$bin" "${dict[@]}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=32768 \
        -print_final_stats=1 ${FUZZ_FLAGS:-} -artifact_prefix="$out/$t-" "$corpus" "$seed" >"$log" 2>&1
    rc=$?
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1)
    found=$(ls "$out/$t"-* 2>/dev/null | wc -l)
    if [ $rc -ne 0 ] || [ "$found" -ne 0 ]; then
        status=1
        summary+=("$t: FOUND $found input(s) (exit $rc) after ${runs:-?} runs; see $log and $out/$t-*")
    else
        summary+=("$t: ${runs:-?} runs in ${seconds} s, ${cov:-cov: ?}, nothing found")
    fi
done
printf 'fuzz: %s\n' "${summary[@]}"
exit $status
