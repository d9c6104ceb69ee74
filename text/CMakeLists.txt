# text (tptd_text, include/tptd/text/, namespace tptd::text): the one JSON writer (and a reader
# for our own outputs), the one shortest-round-trip number formatter and CSV quoting, for every
# text output (verify, cases, fuzz, cli). Depends on nothing of ours.
add_library(tptd_text STATIC
  src/csv.cpp
  src/json_reader.cpp
  src/json_writer.cpp
  src/number.cpp)
target_include_directories(tptd_text PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(TPTD_BUILD_TESTS)
  file(GLOB TPTD_TEXT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
  add_executable(tptd_text_tests ${TPTD_TEXT_TESTS})
  target_link_libraries(tptd_text_tests PRIVATE tptd_text GTest::gtest GTest::gtest_main)
  gtest_discover_tests(tptd_text_tests DISCOVERY_TIMEOUT 60)
endif()
