# verify (tptd_verify, include/tptd/verify/, namespace tptd::verify): the exact oracle. Depends on
# core (types and the schemes it checks, never core's predicates to decide truth) and text; never on
# volume/ or io/. CGAL and GMP appear here and nowhere else: the translation units that include
# src/exact_number.h see them, the public headers do not.
find_package(CGAL REQUIRED)
find_package(PkgConfig QUIET)
add_library(tptd_verify STATIC
  src/exact_analysis.cpp
  src/pl_topology.cpp
  src/morse.cpp
  src/mc33.cpp
  src/mc33_configuration.cpp
  src/combinatorial_validity.cpp
  src/tptd_decisions.cpp
  src/certificate.cpp
  src/method_comparison.cpp
  src/global_exact.cpp
  src/global_topology.cpp
  src/monotone_cell.cpp
  src/mesh_topology.cpp
  src/exact_point_merge.cpp
  src/cell_pieces.cpp)
target_include_directories(tptd_verify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tptd_verify PUBLIC tptd_core tptd_text)
# CGAL (header-only) + GMP/MPFR only for the exact translation unit.
target_link_libraries(tptd_verify PRIVATE CGAL::CGAL)

if(TPTD_BUILD_TESTS)
  file(GLOB TPTD_VERIFY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
  add_executable(tptd_verify_tests ${TPTD_VERIFY_TESTS})
  # tptd_volume: mesh_topology's agreement test runs on our interval volumes and isosurfaces.
  target_link_libraries(tptd_verify_tests PRIVATE tptd_verify tptd_volume tptd_core GTest::gtest
                        GTest::gtest_main)
  gtest_discover_tests(tptd_verify_tests DISCOVERY_TIMEOUT 60)
  # The whole-grid topology against the brute-force reference (cases/brute_force_reference.h, no
  # code shared with the method; the comparisons in cases/reference_comparison.h and the random
  # grids in fuzz/reference_grids.h, which `tptd prove --random-grids` runs too). tptd_cases and
  # tptd_fuzz are defined later.
  add_executable(tptd_global_reference_tests tests/reference/global_reference_test.cpp)
  target_link_libraries(tptd_global_reference_tests PRIVATE tptd_verify tptd_fuzz tptd_cases
                        GTest::gtest GTest::gtest_main)
  gtest_discover_tests(tptd_global_reference_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()

# The command line: exit status 0 (certified), 1 (a mismatch), 2 (bad input), and --json keys.
if(TPTD_BUILD_TESTS)
  add_test(NAME verify_cli.certified COMMAND tptd verify 1 -1.1 -1.2 -1.3 -1.4 -1.5 -1.6 1.05)
  add_test(NAME verify_cli.six_fold_mismatch COMMAND tptd verify 1 -1.1 -1.2 -1.3 -1.4 -1.5 -1.6 1.05 --scheme 6fold)
  set_tests_properties(verify_cli.six_fold_mismatch PROPERTIES WILL_FAIL TRUE)
  add_test(NAME verify_cli.bad_count COMMAND tptd verify 1 2 3)
  add_test(NAME verify_cli.bad_number COMMAND tptd verify 1 2 3 4 5 6 7 nan)
  add_test(NAME verify_cli.bad_scheme COMMAND tptd verify 1 2 3 4 5 6 7 8 --scheme std)
  foreach(t bad_count bad_number bad_scheme)
    set_tests_properties(verify_cli.${t} PROPERTIES PASS_REGULAR_EXPRESSION "tptd verify:")
  endforeach()
  add_test(NAME verify_cli.json COMMAND tptd verify 10 -1.1 -1.2 -1.3 -1.4 -1.5 -1.6 10.5 --json)
  set_tests_properties(verify_cli.json PROPERTIES PASS_REGULAR_EXPRESSION
    "\"intervals\":\\[\\{\"index\":0.*\"isovalue\":\"-3/1\".*\"trilinear\".*\"pl\".*\"match\":true")
  add_test(NAME verify_cli.json_keys COMMAND tptd verify 10 -1.1 -1.2 -1.3 -1.4 -1.5 -1.6 10.5 --json)
  set_tests_properties(verify_cli.json_keys PROPERTIES PASS_REGULAR_EXPRESSION "\"valid\":true.*\"disagreements\":\\[\\]")
  # The MC33 column names the full configuration: the tunnel cell is 4.1.2 at w = 0 (its isovalue
  # 0/1), 4.1.1 just below the two positive corners (8/1).
  set(tunnel_cell 10 -1.1 -1.2 -1.3 -1.4 -1.5 -1.6 10.5)
  set(other_fields "(\"[a-z]+\":(\\{[^}]*\\}|[a-z]+),)*")  # the keys between isovalue and mc33
  string(CONCAT mc33_json_regex
    "\"isovalue\":\"0/1\",${other_fields}\"mc33\":\"4\\.1\\.2\".*"
    "\"isovalue\":\"8/1\",${other_fields}\"mc33\":\"4\\.1\\.1\"")
  add_test(NAME verify_cli.mc33_names_json COMMAND tptd verify ${tunnel_cell} --json)
  set_tests_properties(verify_cli.mc33_names_json PROPERTIES
    PASS_REGULAR_EXPRESSION "${mc33_json_regex}")
  add_test(NAME verify_cli.mc33_names_text COMMAND tptd verify ${tunnel_cell})
  set_tests_properties(verify_cli.mc33_names_text PROPERTIES PASS_REGULAR_EXPRESSION
    "\n +9 [^\n]* 0/1 [^\n]* yes +4\\.1\\.2\n +10 [^\n]* 8/1 [^\n]* yes +4\\.1\\.1\n")
  add_test(NAME verify_cli.help COMMAND tptd verify --help)
  add_test(NAME verify_cli.fuzz COMMAND tptd verify --fuzz 300 --seed 3 --scheme 6fold)
  set_tests_properties(verify_cli.fuzz PROPERTIES WILL_FAIL TRUE)
endif()
