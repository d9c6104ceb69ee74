# volume (tptd_volume, include/tptd/volume/, namespace tptd::volume): whole volumes. The grid
# sweep (chunks, threads, merge), the shared-vertex table, the per-cell policy (CTD choice, forced
# faces), emission (tets, Nielson-Sung clip, marching) and the synthetic volumes. Depends on core
# only; knows no file format.
find_package(Threads REQUIRED)
# volume_mesh.cpp: the public API; grid_sweep: the traversal (chunks, threads) and chunk_merge the
# join; *_cells: the per-cell functor of each algorithm; cell_policy: scheme choice and forced
# faces; cell_vertices, chunk_vertices, vertex_table: global keys and shared vertex ids.
add_library(tptd_volume STATIC
  src/cell_policy.cpp
  src/cell_vertices.cpp
  src/chunk_merge.cpp
  src/chunk_mesh.cpp
  src/clip_table.cpp
  src/chunk_vertices.cpp
  src/decompose_cells.cpp
  src/exact_sides.cpp
  src/grid_sweep.cpp
  src/huge_pages.cpp
  src/interval_cells.cpp
  src/interval_clip.cpp
  src/isosurface_cells.cpp
  src/stream_mesh.cpp
  src/level_lift.cpp
  src/synthetic.cpp
  src/vertex_table.cpp
  src/volume_mesh.cpp)
target_include_directories(tptd_volume PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tptd_volume PUBLIC tptd_core PRIVATE Threads::Threads)

if(TPTD_BUILD_TESTS)
  file(GLOB TPTD_VOLUME_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  add_executable(tptd_volume_tests ${TPTD_VOLUME_TESTS})
  # The tests of the internal pieces (vertex table, cell policy, grid sweep) include src/ headers.
  target_include_directories(tptd_volume_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  # file_determinism_test writes the volume meshes through io/ (a test may join two libraries).
  target_link_libraries(tptd_volume_tests PRIVATE tptd_volume tptd_io GTest::gtest GTest::gtest_main)
  gtest_discover_tests(tptd_volume_tests DISCOVERY_TIMEOUT 60)
endif()
