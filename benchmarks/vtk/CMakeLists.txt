# Side by side with VTK's tetrahedral interval volume, in one process (the old benchmark). VTK is
# an optional, benchmark-only dependency (benchmarks/install-benchmark-deps.sh --vtk9 installs
# libvtk9-dev, which conflicts with python3-paraview); without it this folder builds nothing.
# The numbers of docs/results.md come from run.sh (throughput.py: whole jobs against ParaView's
# bundled VTK, no build needed).
find_package(VTK QUIET COMPONENTS CommonCore CommonDataModel CommonExecutionModel FiltersCore
             FiltersGeneral)
if(VTK_FOUND)
  add_executable(tptd_bench_vtk vtk_benchmark.cpp)
  target_link_libraries(tptd_bench_vtk PRIVATE tptd_volume tptd_io tptd_core ${VTK_LIBRARIES})
  vtk_module_autoinit(TARGETS tptd_bench_vtk MODULES ${VTK_LIBRARIES})
  # VTK 9.1's vtkSMPTools.h does not compile as C++20 (template-id constructors).
  set_target_properties(tptd_bench_vtk PROPERTIES CXX_STANDARD 17)
  target_compile_options(tptd_bench_vtk PRIVATE -Wno-deprecated-declarations)
else()
  message(STATUS "VTK not found: benchmarks/vtk skipped (see benchmarks/install-benchmark-deps.sh)")
endif()
