# cli: the `tptd` program, a thin layer that parses arguments and formats what the libraries
# return. May depend on every library. Each *_command.cpp registers one subcommand.

# Argument parsing and the volume commands' shared flow (volume_run.h), apart from the commands so
# that the cli tests link them too.
add_library(tptd_cli_common STATIC
  args.cpp
  memory_budget.cpp
  mpi_context.cpp
  shard_merge.cpp
  volume_common.cpp
  volume_run.cpp
  volume_stats.cpp
  volume_stream.cpp)
target_include_directories(tptd_cli_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tptd_cli_common PUBLIC tptd_volume tptd_io tptd_core tptd_text)
# MPI (optional, -DTPTD_MPI=ON): mpi_context.cpp alone sees it (docs/volumes.md, "Streaming and
# memory"; the README's mpirun example).
if(TPTD_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_link_libraries(tptd_cli_common PRIVATE MPI::MPI_CXX)
  target_compile_definitions(tptd_cli_common PRIVATE TPTD_HAVE_MPI=1)
endif()

set(TPTD_CLI_SOURCES
  cell_command.cpp
  decompose_command.cpp
  demo_command.cpp
  intervol_command.cpp
  isosurface_command.cpp
  main.cpp)
set(TPTD_CLI_LIBRARIES tptd_cli_common tptd_volume tptd_io tptd_core tptd_text)
if(TARGET tptd_verify)
  list(APPEND TPTD_CLI_SOURCES
    certificate_report.cpp verify_command.cpp prove_command.cpp prove_merge.cpp prove_report.cpp
    cases_command.cpp certify_command.cpp certify_report.cpp)
  list(APPEND TPTD_CLI_LIBRARIES tptd_cases tptd_verify)
endif()
if(TARGET tptd_fuzz)
  list(APPEND TPTD_CLI_SOURCES fuzz_command.cpp fuzz_merge.cpp fuzz_report.cpp
    fuzz_volumes_command.cpp)
  list(APPEND TPTD_CLI_LIBRARIES tptd_fuzz)
endif()
add_executable(tptd ${TPTD_CLI_SOURCES})
target_link_libraries(tptd PRIVATE ${TPTD_CLI_LIBRARIES})
set_target_properties(tptd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(TPTD_BUILD_TESTS)
  file(GLOB TPTD_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
  add_executable(tptd_cli_tests ${TPTD_CLI_TESTS})
  target_link_libraries(tptd_cli_tests PRIVATE tptd_cli_common GTest::gtest GTest::gtest_main)
  gtest_discover_tests(tptd_cli_tests DISCOVERY_TIMEOUT 60)
  add_test(NAME cli.single_cell_commands COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_test.sh $<TARGET_FILE:tptd>)
  add_test(NAME cli.volume_commands COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/volume_cli_test.sh $<TARGET_FILE:tptd>)
  # Streaming by slabs (issue 13): streamed = in memory byte for byte, .pvtu pieces, refusals.
  add_test(NAME cli.streaming COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/stream_cli_test.sh $<TARGET_FILE:tptd>)
  if(TPTD_MPI)
    # The same, plus 2 MPI ranks on this machine only: shared memory and loopback, no network.
    set(TPTD_MPIRUN "${MPIEXEC_EXECUTABLE} --oversubscribe --allow-run-as-root --mca btl self,vader --mca oob_tcp_if_include lo")
    add_test(NAME cli.streaming_mpi_2_ranks COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/stream_cli_test.sh $<TARGET_FILE:tptd> "${TPTD_MPIRUN}")
  endif()
endif()
if(TPTD_BUILD_TESTS AND TARGET tptd_verify)
  # tptd certify: exit statuses 0/1/2/3, the --json keys, and meshes written by our own commands
  # read back with --mesh.
  add_test(NAME cli.certify_commands COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/certify_cli_test.sh $<TARGET_FILE:tptd>)
  add_test(NAME cli.certify_reads_our_meshes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/certify_roundtrip_test.sh $<TARGET_FILE:tptd>)
  add_test(NAME cli.certify_findings_c1_c2_c3 COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/certify_findings_test.sh $<TARGET_FILE:tptd>)
  # Singular isovalues: clean meshes of the side below at saddle and sample values, certified
  add_test(NAME cli.certify_singular_isovalues COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/certify_singular_test.sh $<TARGET_FILE:tptd>)
  if(TARGET tptd_fuzz)
    # tptd prove --random-grids: the brute-force reference validation (~20 s).
    add_test(NAME cli.prove_random_grids COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/prove_random_grids_test.sh $<TARGET_FILE:tptd>)
    # tptd prove --merge / tptd fuzz --merge: shards added up == the unsharded run; bad merges.
    add_test(NAME cli.prove_fuzz_merge_shards COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/shard_merge_test.sh $<TARGET_FILE:tptd>)
    if(TPTD_MPI)
      # Under mpirun (2 ranks, this machine only): the same reports as one process.
      add_test(NAME cli.prove_fuzz_under_mpirun COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/mpirun_prove_fuzz_test.sh $<TARGET_FILE:tptd> ${MPIEXEC_EXECUTABLE})
    endif()
    add_test(NAME cli.fuzz_volumes_short COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz_volumes_test.sh $<TARGET_FILE:tptd>)
    add_test(NAME cli.fuzz_volumes_corpus_replay COMMAND tptd fuzz --volumes --replay ${PROJECT_SOURCE_DIR}/fuzz/corpus/volumes)
  endif()
endif()
