# core: the production decomposer. Depends on nothing of ours and never on CGAL/GMP.
file(GLOB_RECURSE TPTD_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(tptd_core STATIC ${TPTD_CORE_SOURCES})
target_include_directories(tptd_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
target_link_libraries(tptd_core PUBLIC Threads::Threads ZLIB::ZLIB)

if(TPTD_BUILD_TESTS)
  file(GLOB_RECURSE TPTD_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  add_executable(tptd_core_tests ${TPTD_CORE_TESTS})
  target_link_libraries(tptd_core_tests PRIVATE tptd_core GTest::gtest GTest::gtest_main)
  # The exact predicates' tests reach the internal headers (core/src/exact_*.h).
  target_include_directories(tptd_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  gtest_discover_tests(tptd_core_tests DISCOVERY_TIMEOUT 60)
endif()
