# Benchmarks: kernels with Google Benchmark; end-to-end workloads through scripts/bench.sh.
# Not part of the test suite; timings never fail a build.
find_package(benchmark REQUIRED)
add_executable(dexplan-bench-kernels bench_kernels.cpp)
dexplan_target(dexplan-bench-kernels)
target_link_libraries(dexplan-bench-kernels PRIVATE dexplan_core fcl benchmark::benchmark)
target_compile_definitions(dexplan-bench-kernels PRIVATE DEXPLAN_SAMPLES_DIR="${DEXPLAN_SAMPLES_DIR}")
