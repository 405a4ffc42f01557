#!/usr/bin/env bash
# The reliability checks CI runs after the test suite (docs/reliability.md):
#   asan  the asan preset (AddressSanitizer + UBSan at -O1) built without the GUI and its tests run
#   asan-gui  the same with the GUI, in build/asan-gui, and the widget tests run (the two that
#         render through Mesa without leak checking: its driver is unloaded before LeakSanitizer
#         reports, so its allocations cannot be told from ours)
#   tsan  a ThreadSanitizer build of the core, running the planning, map and fault tests
#   fuzz  each fuzz target for a short while from its checked-in corpus
#   tidy  clang-tidy (bugprone-*, performance-*) on core/
#   scripts/ci-checks.sh              all four
#   scripts/ci-checks.sh tsan fuzz    only those
# Every step runs even when an earlier one failed; the summary at the end says what failed, and
# the exit status is 1 if anything did. FUZZ_SECONDS sets the time per fuzz target (default 45).
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=1
jobs=$(nproc)
steps=("$@")
[ ${#steps[@]} -eq 0 ] && steps=(asan asan-gui tsan fuzz tidy)
fuzz_seconds=${FUZZ_SECONDS:-45}
logs="$root/build/ci-checks"
mkdir -p "$logs"
summary=()
failed=0

note() { printf '\n=== %s\n' "$*"; }
record() { # step status seconds detail
    summary+=("$(printf '%-8s %-4s %5ss  %s' "$1" "$2" "$3" "$4")")
    [ "$2" = PASS ] || failed=1
}

# The tools these checks need beyond the build's (clang 16: see fuzz/clang-fuzz.cmake).
need=()
command -v clang++-16 >/dev/null || need+=(clang-16)
[ -n "$(find /usr/lib/llvm-16 -name 'libclang_rt.fuzzer-x86_64.a' 2>/dev/null | head -1)" ] || need+=(libclang-rt-16-dev)
command -v clang-tidy-16 >/dev/null || need+=(clang-tidy-16)
if [ ${#need[@]} -gt 0 ]; then
    note "installing ${need[*]}"
    sudo=""
    [ "$(id -u)" -ne 0 ] && sudo=sudo
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null \
        || { $sudo apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq \
             --no-install-recommends "${need[@]}" >/dev/null; }
fi

lsan_supp="$root/fuzz/lsan.supp"

# Sanitized tests run 5 to 15 times slower than the TIMEOUT each test declares for the release
# build: scale the declared timeouts in a build folder's ctest files, and QtTest's own limit of
# 300 s per test function (QTEST_FUNCTION_TIMEOUT, ms) in the sanitizer steps.
scale_timeouts() { # build-dir factor
    find "$1" -name CTestTestfile.cmake -exec \
        perl -pi -e 's/ TIMEOUT "([0-9.]+)"/" TIMEOUT \"" . int($1 * '"$2"') . "\""/ge' {} +
}

ctest_detail() { # log -> "N tests, M failed"
    local line
    line=$(grep -E '[0-9]+% tests passed' "$1" | tail -1)
    echo "${line:-no ctest summary}"
}

asan_env() { # command...: runs it with the sanitizer settings of the asan steps
    QTEST_FUNCTION_TIMEOUT=2400000 \
    ASAN_OPTIONS="detect_leaks=${ASAN_LEAKS:-1}:strict_string_checks=1:detect_stack_use_after_return=1:suppressions=$root/fuzz/asan.supp" \
    LSAN_OPTIONS="suppressions=$lsan_supp:print_suppressions=0" \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        "$@"
}

step_asan() {
    local log="$logs/asan.log"
    note "asan: asan preset (ASan + UBSan at -O1, without the GUI), build and test suite; log $log"
    {
        cmake --preset asan -DDEXPLAN_BUILD_GUI=OFF &&
        cmake --build --preset asan -j "$jobs" &&
        scale_timeouts "$root/build/asan" 8 &&
        asan_env ctest --preset asan -j "$jobs"
    } >"$log" 2>&1
    local rc=$?
    tail -25 "$log"
    return $rc
}

step_asan-gui() {
    local log="$logs/asan-gui.log" dir="$root/build/asan-gui" gl='^(tst_viewport|tst_main_window)$'
    note "asan-gui: asan preset with the GUI, the widget tests; log $log"
    {
        cmake --preset asan -B "$dir" -DDEXPLAN_BUILD_GUI=ON &&
        cmake --build "$dir" -j "$jobs" &&
        scale_timeouts "$dir" 8 &&
        asan_env ctest --test-dir "$dir" -L widgets -E "$gl" -j "$jobs" --output-on-failure &&
        ASAN_LEAKS=0 asan_env ctest --test-dir "$dir" -L widgets -R "$gl" -j "$jobs" --output-on-failure
    } >"$log" 2>&1
    local rc=$?
    tail -25 "$log"
    return $rc
}

step_tsan() {
    local log="$logs/tsan.log" dir="$root/build/rel-tsan"
    note "tsan: ThreadSanitizer build of the core; planning, map and fault tests; log $log"
    {
        cmake -S "$root" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDEXPLAN_BUILD_GUI=OFF \
              -DCMAKE_CXX_FLAGS="-fsanitize=thread -fno-omit-frame-pointer" \
              -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread -DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=thread &&
        cmake --build "$dir" -j "$jobs" --target tst_planner tst_workspace_map tst_faults &&
        scale_timeouts "$dir" 8 &&
        QTEST_FUNCTION_TIMEOUT=2400000 TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:history_size=4:die_after_fork=0" \
            ctest --test-dir "$dir" -R '^(tst_planner|tst_workspace_map|tst_faults)$' --output-on-failure
    } >"$log" 2>&1
    local rc=$?
    tail -15 "$log"
    return $rc
}

step_fuzz() {
    local log="$logs/fuzz.log" dir="$root/build/rel-fuzz"
    note "fuzz: $fuzz_seconds s per target; log $log"
    {
        cmake -S "$root" -B "$dir" -G Ninja --toolchain "$root/fuzz/clang-fuzz.cmake" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
              -DDEXPLAN_BUILD_FUZZERS=ON -DDEXPLAN_BUILD_GUI=OFF -DDEXPLAN_BUILD_TESTS=OFF &&
        cmake --build "$dir" -j "$jobs" --target fuzz_task fuzz_hand_profile fuzz_urdf fuzz_mesh fuzz_result &&
        rm -rf "$dir/fuzz-out" &&
        bash "$root/fuzz/run.sh" "$dir" "$fuzz_seconds"
    } >"$log" 2>&1
    local rc=$?
    grep '^fuzz: ' "$log" || tail -15 "$log"
    return $rc
}

step_tidy() {
    local log="$logs/tidy.log" dir="$root/build/rel-tidy"
    note "tidy: clang-tidy on core/; log $log"
    {
        # A compile database of the project's own (GCC) flags, in the spelling clang 16 reads.
        cmake -S "$root" -B "$dir/config" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDEXPLAN_BUILD_GUI=OFF \
              -DDEXPLAN_BUILD_TESTS=OFF >/dev/null &&
        sed 's/-std=c++23/-std=c++2b/g' "$dir/config/compile_commands.json" >"$dir/compile_commands.json" &&
        run-clang-tidy-16 -p "$dir" -clang-tidy-binary "$(command -v clang-tidy-16)" -j "$jobs" -quiet \
            -extra-arg="-include$root/fuzz/clang_cxx23_concepts.h" -extra-arg=-Wno-builtin-macro-redefined \
            -extra-arg=-Wno-unknown-warning-option "$root/core/.*\\.cpp"
    } >"$log" 2>&1
    local rc=$?
    local findings
    findings=$(grep -cE '^/.*: (warning|error): ' "$log")
    grep -E '^/.*: (warning|error): ' "$log" | sed "s|$root/||" | sort -u
    [ "$rc" -eq 0 ] && [ "$findings" -eq 0 ]
}

step_detail() { # step -> one line for the summary
    case $1 in
        asan) ctest_detail "$logs/asan.log" ;;
        asan-gui) echo "$(grep -cE 'Test +#[0-9]+: .* Passed' "$logs/asan-gui.log" 2>/dev/null) widget tests passed" ;;
        tsan) ctest_detail "$logs/tsan.log" ;;
        fuzz) echo "$(grep -c 'nothing found' "$logs/fuzz.log" 2>/dev/null) of 5 targets found nothing" ;;
        tidy) echo "$(grep -cE '^/.*: (warning|error): ' "$logs/tidy.log" 2>/dev/null) findings" ;;
    esac
}

for s in "${steps[@]}"; do
    case $s in
        asan | asan-gui | tsan | fuzz | tidy) ;;
        *) echo "ci-checks: unknown step $s (asan, asan-gui, tsan, fuzz, tidy)" >&2; exit 2 ;;
    esac
    start=$(date +%s)
    "step_$s"
    rc=$?
    status=FAIL
    [ $rc -eq 0 ] && status=PASS
    record "$s" "$status" "$(( $(date +%s) - start ))" "$(step_detail "$s")"
done

printf '\n=== ci-checks summary\n'
printf '%s\n' "${summary[@]}"
[ $failed -eq 0 ] && echo "ci-checks: all passed" || echo "ci-checks: FAILED (logs in $logs)"
exit $failed
