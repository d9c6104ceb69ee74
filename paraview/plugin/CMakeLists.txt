# The ParaView plugin TPTDFilters ("TPTD Interval Volume", "TPTD Isosurface"): a project of its
# own, built against Debian's ParaView 5.11 and the VTK inside it (never libvtk9-dev, which the
# benchmarks use). The main project builds it with -DTPTD_PARAVIEW=ON (paraview/CMakeLists.txt)
# and passes tptd's volume and core libraries, compiled position independent.
cmake_minimum_required(VERSION 3.20)
project(tptd_paraview LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(BUILD_SHARED_LIBS ON)  # a plugin ParaView can load

# Only the components the plugin needs: the others would pull in the Qt, MPI, ... dev packages.
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore RemotingServerManager)
find_package(Threads REQUIRED)

foreach(lib volume core)
  if(NOT TPTD_${lib}_LIBRARY)
    message(FATAL_ERROR "pass -DTPTD_${lib}_LIBRARY=<libtptd_${lib}.a> (the main project does)")
  endif()
  add_library(tptd_${lib} STATIC IMPORTED)
  set_target_properties(tptd_${lib} PROPERTIES IMPORTED_LOCATION ${TPTD_${lib}_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${TPTD_SOURCE_DIR}/${lib}/include)
endforeach()

include(GNUInstallDirs)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})

paraview_plugin_scan(
  PLUGIN_FILES ${CMAKE_CURRENT_SOURCE_DIR}/TPTDFilters/paraview.plugin
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON
  PROVIDES_PLUGINS plugins
  REQUIRES_MODULES required_modules)
foreach(module IN LISTS required_modules)
  if(NOT TARGET ${module})
    message(FATAL_ERROR "ParaView lacks the module ${module}")
  endif()
endforeach()
paraview_plugin_build(
  RUNTIME_DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY_DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY_SUBDIRECTORY paraview-5.11/plugins
  PLUGINS ${plugins})
