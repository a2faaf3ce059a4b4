find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per module; each test file mirrors a source file.
function(unpile_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE UNPILE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             UNPILE_BINARY="$<TARGET_FILE:unpile_cli>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB GEOMETRY_TESTS CONFIGURE_DEPENDS geometry/*_test.cpp)
unpile_test(geometry_tests SOURCES ${GEOMETRY_TESTS} LIBS unpile::geometry PkgConfig::BULLET)
