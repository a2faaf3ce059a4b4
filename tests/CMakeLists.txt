find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per module; each test file mirrors a source file.
function(unpile_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  # The code under test is the library's, optimised as configured. The test
  # bodies themselves (gtest's macros, Eigen expressions) took more than half of
  # a Release build at -O3 and compile a quarter faster at -O1 (docs/hardening.md).
  # Not -O0: their brute-force references (SAT, contacts) then run 4-10 times slower.
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O1>)
  target_compile_definitions(${name} PRIVATE UNPILE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             UNPILE_BINARY="$<TARGET_FILE:unpile_cli>")
  add_dependencies(${name} unpile_cli)  # some test programs run the CLI
  if(T_LABELS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

foreach(module core geometry scene io refine cli contacts statics decision scale sensing simulation exchange learning worlds evaluation)
  file(GLOB ${module}_sources CONFIGURE_DEPENDS ${module}/*_test.cpp)
endforeach()
# The parallel loop is private to the modules (src/core/parallel.hpp): its test reaches into src.
unpile_test(core_tests SOURCES ${core_sources} LIBS unpile::core TBB::tbb)
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
unpile_test(geometry_tests SOURCES ${geometry_sources} LIBS unpile::geometry PkgConfig::BULLET)
if(scene_sources)
  unpile_test(scene_tests SOURCES ${scene_sources} LIBS unpile::scene)
endif()
if(io_sources)
  unpile_test(io_tests SOURCES ${io_sources} LIBS unpile::io)
  # The plugin loader is private to the modules (src/io/backend_plugin.hpp): its test reaches into src.
  target_include_directories(io_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(io_tests PRIVATE UNPILE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/${UNPILE_PLUGIN_SUBDIR}")
endif()
if(refine_sources)
  unpile_test(refine_tests SOURCES ${refine_sources} LIBS unpile::refine unpile::io)
endif()
if(cli_sources)
  unpile_test(cli_tests SOURCES ${cli_sources} LIBS unpile::io)
endif()
if(contacts_sources)
  unpile_test(contacts_tests SOURCES ${contacts_sources} LIBS unpile::contacts unpile::io)
endif()
if(statics_sources)
  unpile_test(statics_tests SOURCES ${statics_sources} LIBS unpile::statics unpile::io)
endif()
if(decision_sources)
  unpile_test(decision_tests SOURCES ${decision_sources} LIBS unpile::decision unpile::io)
endif()
# The largest scenes of docs/format.md's limits, labelled: the sanitized run leaves them out.
unpile_test(scale_tests SOURCES ${scale_sources} LIBS unpile::decision LABELS scale)
if(sensing_sources)
  unpile_test(sensing_tests SOURCES ${sensing_sources} LIBS unpile::sensing unpile::io)
endif()
if(worlds_sources)
  unpile_test(worlds_tests SOURCES ${worlds_sources} LIBS unpile::worlds)
endif()
if(simulation_sources)
  unpile_test(simulation_tests SOURCES ${simulation_sources} LIBS unpile::simulation unpile::io)
endif()
if(learning_sources)
  unpile_test(learning_tests SOURCES ${learning_sources} LIBS unpile::learning unpile::decision)
endif()
if(evaluation_sources)
  unpile_test(evaluation_tests SOURCES ${evaluation_sources} LIBS unpile::evaluation)
endif()

# Exports read back by the tools they are for: MuJoCo, urdfdom (ROS), assimp.
find_package(mujoco REQUIRED)
find_package(urdfdom REQUIRED)
unpile_test(exchange_tests SOURCES ${exchange_sources}
            LIBS unpile::exchange unpile::io unpile::simulation mujoco::mujoco urdfdom::urdfdom_model assimp::assimp)

# Fuzz harnesses: their corpora replayed here; libFuzzer programs with UNPILE_BUILD_FUZZERS.
add_subdirectory(fuzz)

# The installed package and the subproject build, as a user's project sees them.
add_test(NAME package.installed_consumer
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/consumer_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:safest_object>)
add_test(NAME package.subproject COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/subproject_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(package.installed_consumer package.subproject PROPERTIES TIMEOUT 600)

# docs/schema against every bundled scene and every report the CLI writes, judged
# by Debian's python3-jsonschema (scripts/install-deps.sh).
add_test(NAME schema.pytest COMMAND /usr/bin/python3 -m pytest -q ${CMAKE_CURRENT_SOURCE_DIR}/schema)
set_tests_properties(schema.pytest PROPERTIES ENVIRONMENT "UNPILE_BINARY=$<TARGET_FILE:unpile_cli>;PYTHONDONTWRITEBYTECODE=1" TIMEOUT 300)

# generate --count, agree and oracle killed (SIGKILL, SIGINT) at seeded points and resumed:
# the same bytes as an uninterrupted run, no temporary left (docs/hardening.md).
add_test(NAME cli.kill_resume
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/cli/kill_resume_test.py)
set_tests_properties(cli.kill_resume PROPERTIES ENVIRONMENT "UNPILE_BINARY=$<TARGET_FILE:unpile_cli>;PYTHONDONTWRITEBYTECODE=1"
                                                TIMEOUT 300)

# The viewer's page in Debian's headless Chromium (playwright-core from web/node_modules):
# it renders, colours by cost where objects are drawn, clicks and the plan slider work.
# Its screenshots are left in the build folder (view-screenshots/).
add_test(NAME view.browser
         COMMAND ${NODE_EXECUTABLE} ${PROJECT_SOURCE_DIR}/web/test/browser_test.mjs $<TARGET_FILE:unpile_cli>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/analysis/stack3.json ${CMAKE_BINARY_DIR}/view-screenshots)
set_tests_properties(view.browser PROPERTIES TIMEOUT 180)

# scripts/plot-figures.sh: docs/figures/ regenerated from the tables in docs/ (Debian's python3-matplotlib).
add_test(NAME plots.pytest COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/plots)
set_tests_properties(plots.pytest PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1" TIMEOUT 300)
