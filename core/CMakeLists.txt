# core (tptd_core, include/tptd/, namespace tptd): one cell. Cells and saddles, the 5-fold, 6-fold
# and TPTD cases (i)-(v), STD for one cell, exact filtered predicates, the tiling check, and the
# plain Volume / TetMesh / TriMesh types. Depends on nothing of ours, never on CGAL/GMP.
add_library(tptd_core STATIC
  src/body_saddle.cpp
  src/body_saddle_exit_face.cpp
  src/body_saddle_quick.cpp
  src/body_saddle_roots.cpp
  src/cell.cpp
  src/cube.cpp
  src/decompose.cpp
  src/decomposition.cpp
  src/decomposition_builder.cpp
  src/exact_arithmetic.cpp
  src/exact_orient3d.cpp
  src/exact_vertex_positions.cpp
  src/exact_vertex_signs.cpp
  src/example_cells.cpp
  src/face_saddle.cpp
  src/face_saddle_order.cpp
  src/five_fold.cpp
  src/geometry.cpp
  src/pl_threshold_topology.cpp
  src/saddles.cpp
  src/six_fold.cpp
  src/std_single.cpp
  src/tiling_check.cpp
  src/tptd.cpp
  src/tptd_case.cpp
  src/tptd_case_i_six_fold.cpp
  src/tptd_case_ii_face_apex.cpp
  src/tptd_case_iii_body_apex.cpp
  src/tptd_case_iv_diamond.cpp
  src/tptd_case_v_two_pyramids.cpp
  src/two_apex_prisms.cpp
  src/vertex_value_order.cpp)
target_include_directories(tptd_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(TPTD_BUILD_TESTS)
  file(GLOB TPTD_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  add_executable(tptd_core_tests ${TPTD_CORE_TESTS})
  target_link_libraries(tptd_core_tests PRIVATE tptd_core GTest::gtest GTest::gtest_main)
  # The exact predicates' tests reach the internal headers (core/src/exact_*.h).
  target_include_directories(tptd_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  gtest_discover_tests(tptd_core_tests DISCOVERY_TIMEOUT 60)
endif()
