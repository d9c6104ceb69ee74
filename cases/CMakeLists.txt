# cases (tptd_cases, include/tptd/cases/, namespace tptd::cases): the case catalogue, the table
# and picture generators and the proof run. Depends on verify (only through its CGAL-free headers;
# tptd_verify links CGAL privately), volume, core and text. Needs the oracle.
if(NOT TARGET tptd_verify)
  return()
endif()
add_library(tptd_cases STATIC
  src/symmetry.cpp
  src/mc33.cpp
  src/text.cpp
  src/cell_stream.cpp
  src/cell_checks.cpp
  src/catalogue.cpp
  src/tables.cpp
  src/prove.cpp
  src/pictures.cpp
  src/homology.cpp
  src/ctd.cpp
  src/brute_force_reference.cpp
  src/reference_comparison.cpp)
target_include_directories(tptd_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tptd_cases PUBLIC tptd_verify tptd_volume tptd_core tptd_text)

if(TPTD_BUILD_TESTS)
  file(GLOB TPTD_CASES_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
  add_executable(tptd_cases_tests ${TPTD_CASES_TESTS})
  target_link_libraries(tptd_cases_tests PRIVATE tptd_cases GTest::gtest GTest::gtest_main)
  target_compile_definitions(tptd_cases_tests PRIVATE TPTD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(tptd_cases_tests DISCOVERY_TIMEOUT 60)
  # The proof run CI uses: the whole catalogue plus 20,000 random cells, seed 1 (fixed, not chosen);
  # TPTD, STD (with the oracle's STD face rule) and CTD (with the catalogue's CTD cells and blocks,
  # and 1,000 random 2-cell blocks, ~1 s) are all required to certify.
  # Under sanitizers (TPTD_SANITIZE, ~20x slower) the random part is cut to 2,000 cells and 100
  # blocks; the whole catalogue is still proved (docs/sanitizers-and-libfuzzer.md).
  set(TPTD_PROVE_RANDOM 20000)
  set(TPTD_PROVE_BLOCKS 1000)
  if(TPTD_SANITIZE)
    set(TPTD_PROVE_RANDOM 2000)
    set(TPTD_PROVE_BLOCKS 100)
  endif()
  add_test(NAME cases.prove_catalogue_and_random COMMAND tptd prove --random ${TPTD_PROVE_RANDOM} --seed 1
           --random-blocks ${TPTD_PROVE_BLOCKS} --require tptd,std,ctd)
  # The brute-force reference validates verify's global method, so it includes nothing of ours
  # but its own header (the validation's independence, docs/verification.md).
  add_test(NAME cases.reference_is_independent COMMAND bash -c
           "! grep -nE '#[ \t]*include[ \t]*[<\"]tptd/' \"$1\" \"$2\" | grep -v 'tptd/cases/brute_force_reference.h'"
           _ ${CMAKE_CURRENT_SOURCE_DIR}/src/brute_force_reference.cpp
           ${CMAKE_CURRENT_SOURCE_DIR}/include/tptd/cases/brute_force_reference.h)
  add_test(NAME cases.cli_regenerate COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_regenerate_test.sh
           $<TARGET_FILE:tptd> ${PROJECT_SOURCE_DIR})
endif()
