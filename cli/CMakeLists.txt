# cli: the `tptd` program, a thin layer that parses arguments and formats what the libraries
# return. May depend on every library. Each *_command.cpp registers one subcommand.
set(TPTD_CLI_SOURCES
  args.cpp
  cell_command.cpp
  decompose_command.cpp
  demo_command.cpp
  intervol_command.cpp
  isosurface_command.cpp
  main.cpp
  volume_common.cpp)
set(TPTD_CLI_LIBRARIES tptd_volume tptd_io tptd_core tptd_text)
if(TARGET tptd_verify)
  list(APPEND TPTD_CLI_SOURCES
    certificate_report.cpp verify_command.cpp prove_command.cpp cases_command.cpp)
  list(APPEND TPTD_CLI_LIBRARIES tptd_cases tptd_verify)
endif()
if(TARGET tptd_fuzz)
  list(APPEND TPTD_CLI_SOURCES fuzz_command.cpp)
  list(APPEND TPTD_CLI_LIBRARIES tptd_fuzz)
endif()
add_executable(tptd ${TPTD_CLI_SOURCES})
target_link_libraries(tptd PRIVATE ${TPTD_CLI_LIBRARIES})
set_target_properties(tptd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(TPTD_BUILD_TESTS)
  add_test(NAME cli.single_cell_commands COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_test.sh $<TARGET_FILE:tptd>)
  add_test(NAME cli.volume_commands COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/volume_cli_test.sh $<TARGET_FILE:tptd>)
endif()
