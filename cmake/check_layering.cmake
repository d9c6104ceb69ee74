# The layering check (ctest: layering.includes): every library may include only the libraries it
# depends on (README, "Layout"). Run as
#   cmake -DROOT=<source dir> -P cmake/check_layering.cmake
# and fails (non-zero exit) listing each forbidden #include. Library code is a folder's src/ and
# include/; tests may join libraries and are not checked.
#
# Allowed arrows:   core -> (nothing of ours)        text -> (nothing of ours)
#                   io -> core (plain types only)    volume -> core
#                   verify -> core, text             cases -> verify, volume, core, text
#                   fuzz -> cases, verify, volume, io, core, text          cli -> everything
# CGAL, GMP, MPFR and Boost only inside verify/.
if(NOT ROOT)
  message(FATAL_ERROR "check_layering: pass -DROOT=<source dir>")
endif()

# Per library: the include prefixes of ours it may use. "core" stands for "tptd/<name>.h".
set(allowed_core core)
set(allowed_text text)
set(allowed_io io core_types)
set(allowed_volume volume core)
set(allowed_verify verify core text)
set(allowed_cases cases verify volume core text)
set(allowed_fuzz fuzz cases verify volume io core text)
set(allowed_cli cli cases verify volume io core text fuzz)
# io sees core's plain types and nothing else of it, and the two streaming interfaces it
# implements, which hold nothing but plain types (LayerSource: read_volume_layers.h; the mesh
# sinks: write_mesh_stream.h).
set(core_types_headers tptd/mesh.h tptd/volume.h tptd/samples.h tptd/geometry.h
    tptd/layer_source.h tptd/mesh_sink.h)
set(libraries core text io volume verify cases fuzz cli)

set(violations "")
foreach(lib ${libraries})
  if(NOT IS_DIRECTORY "${ROOT}/${lib}")
    continue()
  endif()
  if(lib STREQUAL "cli")
    file(GLOB files "${ROOT}/cli/*.cpp" "${ROOT}/cli/*.h")
  else()
    file(GLOB_RECURSE files "${ROOT}/${lib}/src/*" "${ROOT}/${lib}/include/*")
  endif()
  foreach(f ${files})
    if(NOT f MATCHES "\\.(h|hpp|cpp|cc|inc)$")
      continue()
    endif()
    file(STRINGS "${f}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
    file(RELATIVE_PATH rel "${ROOT}" "${f}")
    foreach(line ${lines})
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]*)[>\"].*$" "\\1" inc "${line}")
      if(inc MATCHES "^(CGAL|boost)/" OR inc MATCHES "^(gmp|gmpxx|mpfr)\\.h$")
        if(NOT lib STREQUAL "verify")
          list(APPEND violations "${rel}: #include <${inc}> (CGAL/GMP/MPFR/Boost only in verify/)")
        endif()
        continue()
      endif()
      if(NOT inc MATCHES "^tptd/")
        continue()
      endif()
      if(inc MATCHES "^tptd/([a-z_]+)/")
        set(target "${CMAKE_MATCH_1}")
      else()
        set(target core)
        if(lib STREQUAL "io")
          list(FIND core_types_headers "${inc}" type_index)
          if(type_index GREATER -1)
            continue()
          endif()
        endif()
      endif()
      list(FIND allowed_${lib} "${target}" found)
      if(found EQUAL -1)
        if(lib STREQUAL "io" AND target STREQUAL "core")
          list(APPEND violations "${rel}: #include \"${inc}\" (io sees only core's plain types)")
        else()
          list(APPEND violations "${rel}: #include \"${inc}\" (${lib} may not depend on ${target})")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()

if(violations)
  list(LENGTH violations n)
  string(REPLACE ";" "\n  " text "${violations}")
  message(FATAL_ERROR "check_layering: ${n} forbidden include(s):\n  ${text}")
endif()
message(STATUS "check_layering: every include in ${ROOT} follows the allowed arrows")
