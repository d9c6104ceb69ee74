cmake_minimum_required(VERSION 3.20)
project(tptd VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)
# Warnings as errors: on in the builds setup.sh makes (so CI's), off by default for other compilers.
option(TPTD_WERROR "Treat compiler warnings as errors" OFF)
if(TPTD_WERROR)
  add_compile_options(-Werror)
endif()
# GCC 12 reports -Wrestrict inside libstdc++'s std::string concatenation at -O2 (GCC bug 105329),
# a false positive in the standard library's own code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

option(TPTD_BUILD_TESTS "Build the GoogleTest suites" ON)
option(TPTD_BUILD_VERIFY "Build the exact oracle (needs CGAL, GMP, Boost)" ON)
option(TPTD_MPI "Build tptd with MPI (Open MPI): mpirun -n P tptd intervol ... -o OUT.pvtu" OFF)
option(TPTD_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

# Sanitizers for every target (docs/sanitizers-and-libfuzzer.md): e.g.
#   -DTPTD_SANITIZE=address,undefined   (any -fsanitize= list the compiler accepts)
# UBSan findings abort (-fno-sanitize-recover) so that ctest and the fuzzers see them.
set(TPTD_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (empty: none)")
# The libFuzzer harnesses in libfuzzer/ (clang only). Everything else is compiled with
# -fsanitize=fuzzer-no-link (coverage feedback for the fuzzers) and still links and runs as usual,
# so one build directory serves the sanitizer ctest run and the harnesses.
option(TPTD_LIBFUZZER "Build the libFuzzer harnesses in libfuzzer/ (clang only)" OFF)
if(TPTD_SANITIZE)
  add_compile_options(-fsanitize=${TPTD_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${TPTD_SANITIZE})
  if(TPTD_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
    add_link_options(-fno-sanitize-recover=undefined)
  endif()
endif()
if(TPTD_LIBFUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TPTD_LIBFUZZER needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
  add_link_options(-fsanitize=fuzzer-no-link)
endif()

if(TPTD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# The layering check: library code includes only what its library may depend on (README,
# "Layout"), and the check itself rejects a tree that breaks the rules.
if(TPTD_BUILD_TESTS)
  add_test(NAME layering.includes COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
           -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
  # The tree that breaks the rules is written into the build tree, so that the source tree holds
  # no CGAL include outside verify/, not even a fixture.
  set(violation ${CMAKE_BINARY_DIR}/layering_violation)
  file(WRITE ${violation}/core/src/uses_cgal.cpp
       "#include <CGAL/Gmpq.h>  // CGAL only in verify\n")
  file(WRITE ${violation}/io/src/decomposes.cpp
       "#include \"tptd/tptd.h\"  // io sees core types only\n")
  file(WRITE ${violation}/volume/src/reads_a_file.cpp
       "#include \"tptd/io/read_volume.h\"  // volume may not depend on io\n")
  add_test(NAME layering.check_rejects_forbidden_includes COMMAND ${CMAKE_COMMAND}
           -DROOT=${violation} -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
  set_tests_properties(layering.check_rejects_forbidden_includes PROPERTIES PASS_REGULAR_EXPRESSION
    "3 forbidden include.*uses_cgal.cpp.*decomposes.cpp.*reads_a_file.cpp")
endif()

add_subdirectory(core)
add_subdirectory(text)
add_subdirectory(io)
add_subdirectory(volume)
if(TPTD_BUILD_VERIFY)
  add_subdirectory(verify)
endif()
add_subdirectory(cases)
add_subdirectory(fuzz)
add_subdirectory(cli)
add_subdirectory(python)  # the tptd Python module, option TPTD_PYTHON (python/CMakeLists.txt)
add_subdirectory(paraview)  # the ParaView plugin, option TPTD_PARAVIEW (off by default)
if(TPTD_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(TPTD_LIBFUZZER)
  add_subdirectory(libfuzzer)
endif()
