# libFuzzer harnesses (docs/sanitizers-and-libfuzzer.md). Built only with -DTPTD_LIBFUZZER=ON
# (clang), normally together with -DTPTD_SANITIZE=address,undefined; run them with
# libfuzzer/run.sh. Each harness is one executable linked with -fsanitize=fuzzer.
set(TPTD_LIBFUZZER_HARNESSES fuzz_read_nifti fuzz_read_nrrd fuzz_read_metaimage fuzz_read_vti
  fuzz_read_mesh)
if(TARGET tptd_verify)
  list(APPEND TPTD_LIBFUZZER_HARNESSES fuzz_cell_oracle)
endif()
foreach(h ${TPTD_LIBFUZZER_HARNESSES})
  add_executable(${h} ${h}.cpp)
  target_link_libraries(${h} PRIVATE tptd_io tptd_core)
  target_link_options(${h} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${h} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
if(TARGET fuzz_cell_oracle)
  target_link_libraries(fuzz_cell_oracle PRIVATE tptd_verify)
endif()
add_custom_target(libfuzzer_harnesses DEPENDS ${TPTD_LIBFUZZER_HARNESSES})

# The committed seeds replayed once by ctest (no mutation: -runs=0), so the sanitizer test run
# also checks every seed against the harnesses' crash criteria.
if(TPTD_BUILD_TESTS)
  foreach(h ${TPTD_LIBFUZZER_HARNESSES})
    add_test(NAME libfuzzer.${h}.seeds COMMAND ${h} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${h})
  endforeach()
endif()
