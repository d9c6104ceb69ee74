# Whole-volume benchmark: the columns of the paper's Table 1 (tets and time per scheme) on the
# synthetic set and, when present, the real MRI volumes (benchmarks/install-benchmark-deps.sh).
add_executable(tptd_bench_volume volume_benchmark.cpp)
target_link_libraries(tptd_bench_volume PRIVATE tptd_volume tptd_io tptd_core)
