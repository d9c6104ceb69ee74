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

# The tests of the scripts (throughput.py, plot_throughput.py: test_throughput.py), when Debian's
# /usr/bin/python3 has VTK (python3-paraview), numpy and pytest.
execute_process(COMMAND /usr/bin/python3 -c "import vtkmodules.vtkIOXML, numpy, pytest"
                RESULT_VARIABLE tptd_vtk_scripts_python OUTPUT_QUIET ERROR_QUIET)
if(tptd_vtk_scripts_python EQUAL 0)
  add_test(NAME benchmarks.vtk_scripts
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(benchmarks.vtk_scripts PROPERTIES
                       ENVIRONMENT "TPTD_BIN=$<TARGET_FILE:tptd>;PYTHONDONTWRITEBYTECODE=1"
                       TIMEOUT 120)
else()
  message(STATUS "benchmarks/vtk: no VTK, numpy or pytest in /usr/bin/python3: script tests skipped")
endif()
