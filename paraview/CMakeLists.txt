# paraview: the ParaView plugin TPTDFilters (docs/paraview.md), with -DTPTD_PARAVIEW=ON only.
# ParaView 5.11 carries its own VTK, separate from libvtk9-dev's that the benchmarks use, so the
# plugin is a CMake project of its own (paraview/plugin), built here as an external project: no
# target of this project ever sees ParaView's VTK. Install: paraview/install-paraview-deps.sh.
option(TPTD_PARAVIEW "Build the ParaView plugin (needs Debian's paraview-dev)" OFF)
if(NOT TPTD_PARAVIEW)
  return()
endif()

include(ExternalProject)
# The plugin links tptd's volume and core libraries into a shared object.
set_target_properties(tptd_volume tptd_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
set(TPTD_PLUGIN_BINARY_DIR ${CMAKE_CURRENT_BINARY_DIR}/plugin)
ExternalProject_Add(tptd_paraview_plugin
  SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/plugin
  BINARY_DIR ${TPTD_PLUGIN_BINARY_DIR}
  CMAKE_ARGS
    -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -DTPTD_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DTPTD_volume_LIBRARY=$<TARGET_FILE:tptd_volume>
    -DTPTD_core_LIBRARY=$<TARGET_FILE:tptd_core>
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON
  CONFIGURE_HANDLED_BY_BUILD ON  # the plugin's own build re-runs its cmake when needed
  DEPENDS tptd_volume tptd_core)
set(TPTD_PLUGIN ${TPTD_PLUGIN_BINARY_DIR}/lib/paraview-5.11/plugins/TPTDFilters/TPTDFilters.so)

if(TPTD_BUILD_TESTS)
  find_program(TPTD_PVPYTHON pvpython REQUIRED)
  # Headless: both filters on a Wavelet source and on a file read by ParaView's own reader,
  # checked against the CLI on the same data.
  add_test(NAME paraview.plugin_against_cli
           COMMAND ${TPTD_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_plugin.py
                   ${TPTD_PLUGIN} $<TARGET_FILE:tptd> ${CMAKE_CURRENT_BINARY_DIR}/test_files)
  set_tests_properties(paraview.plugin_against_cli PROPERTIES TIMEOUT 300)
endif()
