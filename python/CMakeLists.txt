# python: the `tptd` Python module (pybind11), numpy in and numpy out (docs/python.md). Built
# into build/python/ (import it with PYTHONPATH=build/python) and installed by cmake --install.
# Binds the libraries through their public headers only, like any other user of them.

# Debian's /usr/bin/python3 carries numpy and pybind11; a pyenv python earlier on PATH does not.
# -DPython3_EXECUTABLE=... chooses another interpreter.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the tptd module is built for")
endif()
find_package(Python3 QUIET COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()

set(TPTD_PYTHON_DEFAULT OFF)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  set(TPTD_PYTHON_WHY "pybind11 or numpy not found for ${Python3_EXECUTABLE} "
                      "(Debian: apt-get install pybind11-dev python3-dev python3-numpy)")
elseif(TPTD_SANITIZE OR TPTD_LIBFUZZER)
  # An instrumented extension module needs the sanitizer runtime preloaded into python.
  set(TPTD_PYTHON_WHY "off by default under TPTD_SANITIZE / TPTD_LIBFUZZER")
else()
  set(TPTD_PYTHON_DEFAULT ON)
endif()
option(TPTD_PYTHON "Build the tptd Python module (needs pybind11 and numpy)" ${TPTD_PYTHON_DEFAULT})
if(NOT TPTD_PYTHON)
  message(STATUS "tptd Python module: not built (${TPTD_PYTHON_WHY})")
  return()
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "TPTD_PYTHON is ON but ${TPTD_PYTHON_WHY}")
endif()
message(STATUS "tptd Python module: for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, "
               "numpy ${Python3_NumPy_VERSION}, pybind11 ${pybind11_VERSION})")

set(TPTD_PYTHON_SOURCES
  src/array_volume.cpp
  src/cell_functions.cpp
  src/mesh_object.cpp
  src/module.cpp
  src/read_functions.cpp
  src/volume_functions.cpp)
set(TPTD_PYTHON_LIBRARIES tptd_volume tptd_io tptd_core tptd_text)
if(TARGET tptd_verify)
  list(APPEND TPTD_PYTHON_SOURCES src/global_functions.cpp src/verify_functions.cpp)
  list(APPEND TPTD_PYTHON_LIBRARIES tptd_verify)
endif()

# NO_EXTRAS: no link-time optimisation of the binding code alone (the libraries are not LTO).
pybind11_add_module(tptd_python MODULE NO_EXTRAS ${TPTD_PYTHON_SOURCES})
target_link_libraries(tptd_python PRIVATE ${TPTD_PYTHON_LIBRARIES})
target_compile_definitions(tptd_python PRIVATE TPTD_VERSION="${PROJECT_VERSION}")
if(TARGET tptd_verify)
  target_compile_definitions(tptd_python PRIVATE TPTD_PYTHON_VERIFY=1)
endif()
set_target_properties(tptd_python PROPERTIES OUTPUT_NAME tptd
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# The static libraries end up inside a shared object, so they are compiled position independent.
set_target_properties(${TPTD_PYTHON_LIBRARIES} PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Installed where that interpreter looks for modules under CMAKE_INSTALL_PREFIX
# (lib/python3.X/dist-packages on Debian, whose python3 searches /usr/local/lib/python3.X/...).
if(NOT DEFINED TPTD_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c [=[
import sysconfig
scheme = sysconfig.get_default_scheme()
path = sysconfig.get_path("platlib", scheme, {"platbase": "", "base": ""}).lstrip("/")
# Debian's posix_local scheme puts "local/" in front of its paths for the prefix /usr.
print(path[len("local/"):] if scheme == "posix_local" and path.startswith("local/") else path)
]=]
    OUTPUT_VARIABLE TPTD_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(TPTD_PYTHON_INSTALL_DIR ${TPTD_PYTHON_SITE} CACHE STRING
      "Where cmake --install puts the tptd module (relative to CMAKE_INSTALL_PREFIX)")
endif()
install(TARGETS tptd_python LIBRARY DESTINATION ${TPTD_PYTHON_INSTALL_DIR})

if(TPTD_BUILD_TESTS)
  # The pytest suite (python/tests): the module against the CLI on the same data.
  add_test(NAME python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set(TPTD_PYTEST_ENV PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} TPTD_CLI=$<TARGET_FILE:tptd>
                      PYTHONDONTWRITEBYTECODE=1)
  set_tests_properties(python.pytest PROPERTIES ENVIRONMENT "${TPTD_PYTEST_ENV}" TIMEOUT 300)
endif()
