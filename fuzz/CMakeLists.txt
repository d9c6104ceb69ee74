# fuzz: the cube fuzzer (tptd fuzz): seeded cell distributions, the per-cell checks (the oracle's
# certificate for TPTD, cases' STD and CTD checks), shrinking, the failure corpus and its replay.
# Depends on cases, verify, volume (the CTD block checks), io (the corpus files), core and text;
# CGAL-free: only the public headers of verify/ and cases/.
if(NOT TARGET tptd_cases)
  return()
endif()
add_library(tptd_fuzz STATIC
  src/distributions.cpp
  src/check.cpp
  src/corpus.cpp
  src/fuzz_run.cpp
  src/reference_grids.cpp
  src/volumes.cpp)
target_include_directories(tptd_fuzz PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tptd_fuzz PUBLIC tptd_cases tptd_verify tptd_volume tptd_io tptd_core tptd_text)

if(TPTD_BUILD_TESTS)
  file(GLOB TPTD_FUZZ_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
  add_executable(tptd_fuzz_tests ${TPTD_FUZZ_TESTS})
  target_link_libraries(tptd_fuzz_tests PRIVATE tptd_fuzz GTest::gtest GTest::gtest_main)
  target_compile_definitions(tptd_fuzz_tests PRIVATE TPTD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(tptd_fuzz_tests DISCOVERY_TIMEOUT 60)
  add_test(NAME fuzz.cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz_cli_test.sh $<TARGET_FILE:tptd>
           ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
endif()
