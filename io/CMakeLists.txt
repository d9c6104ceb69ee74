# io (tptd_io, include/tptd/io/, namespace tptd::io): file formats only. Volume readers (raw,
# NRRD, NIfTI, MetaImage, VTI) and writers, mesh readers (one file per format) and writers
# (whole meshes, or streamed piece by piece: write_mesh_stream.h), atomic files. Uses core's
# plain types (Volume, TetMesh, TriMesh) and the mesh sinks it implements (TetSink, TriSink),
# nothing else of ours; zlib is private to it.
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
add_library(tptd_io STATIC
  src/atomic_file.cpp
  src/input_file.cpp
  src/io_internal.cpp
  src/mesh_builder.cpp
  src/mesh_cursor.cpp
  src/mesh_layouts.cpp
  src/mesh_out.cpp
  src/parallel_blocks.cpp
  src/read_medit.cpp
  src/read_mesh.cpp
  src/read_metaimage.cpp
  src/read_msh.cpp
  src/read_nifti.cpp
  src/read_nrrd.cpp
  src/read_obj.cpp
  src/read_ply.cpp
  src/read_pvtu.cpp
  src/read_stl.cpp
  src/read_volume.cpp
  src/read_volume_layers.cpp
  src/read_vti.cpp
  src/read_vtk_cells.cpp
  src/read_vtk_legacy.cpp
  src/read_vtp.cpp
  src/read_vtu.cpp
  src/region_file.cpp
  src/spool_file.cpp
  src/volume_layout.cpp
  src/vtk_xml.cpp
  src/vtk_xml_cells.cpp
  src/vtu_writer.cpp
  src/write_mesh.cpp
  src/write_mesh_stream.cpp
  src/write_pvtu.cpp
  src/write_volume.cpp
  src/xml_scan.cpp)
target_include_directories(tptd_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tptd_io PUBLIC tptd_core PRIVATE ZLIB::ZLIB Threads::Threads)

if(TPTD_BUILD_TESTS)
  file(GLOB TPTD_IO_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  add_executable(tptd_io_tests ${TPTD_IO_TESTS})
  # The tests write gzip files of their own to read back.
  target_link_libraries(tptd_io_tests PRIVATE tptd_io ZLIB::ZLIB GTest::gtest GTest::gtest_main)
  gtest_discover_tests(tptd_io_tests DISCOVERY_TIMEOUT 60)
endif()
