# The exact global trilinear topology (verify/global_topology.h) on a real-size grid: seconds per
# isovalue, side by side with the isosurface extraction of the same grid at the same isovalue.
if(TARGET tptd_verify)
  add_executable(tptd_bench_global global_benchmark.cpp)
  target_link_libraries(tptd_bench_global PRIVATE tptd_verify tptd_volume tptd_core benchmark::benchmark)
endif()
