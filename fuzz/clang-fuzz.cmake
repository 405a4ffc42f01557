# Toolchain for the fuzz build: clang with libFuzzer's coverage, AddressSanitizer and
# UndefinedBehaviorSanitizer on every target, the core library included.
#   cmake -S . -B build/fuzz -G Ninja --toolchain fuzz/clang-fuzz.cmake -DCMAKE_BUILD_TYPE=RelWithDebInfo \
#         -DDEXPLAN_BUILD_FUZZERS=ON -DDEXPLAN_BUILD_GUI=OFF -DDEXPLAN_BUILD_TESTS=OFF
#
# clang 16 is needed: libstdc++ 12 declares std::expected only when __cpp_concepts >= 202002L,
# which no clang of Debian 12 announces; clang 16 implements what <expected> relies on
# (conditionally trivial special members, P0848), so clang_cxx23_concepts.h raises the macro in
# C++23 sources (the C++17 one keeps its own). clang 14 fails on the header even then.
find_program(DEXPLAN_FUZZ_CXX NAMES clang++-16 REQUIRED)
set(CMAKE_CXX_COMPILER "${DEXPLAN_FUZZ_CXX}")
set(DEXPLAN_FUZZ_SANITIZERS "-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer")
set(CMAKE_CXX_FLAGS_INIT
    "-include ${CMAKE_CURRENT_LIST_DIR}/clang_cxx23_concepts.h -Wno-builtin-macro-redefined ${DEXPLAN_FUZZ_SANITIZERS} -fsanitize=fuzzer-no-link")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${DEXPLAN_FUZZ_SANITIZERS}")
set(CMAKE_SHARED_LINKER_FLAGS_INIT "${DEXPLAN_FUZZ_SANITIZERS}")
# Optimised enough to fuzz quickly, with assertions kept on.
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO_INIT "-O1 -g")
