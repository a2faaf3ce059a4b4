cmake_minimum_required(VERSION 3.22)
project(unpile VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# As a subproject (add_subdirectory, FetchContent) unpile leaves the parent's
# build type, output folders and cache alone, and builds no tests or benchmarks.
if(PROJECT_IS_TOP_LEVEL)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
  endif()
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

option(UNPILE_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(UNPILE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(UNPILE_BUILD_PYTHON "Build the Python module (pybind11, numpy)" ${PROJECT_IS_TOP_LEVEL})
# libFuzzer programs for tests/fuzz (clang only; docs/hardening.md): everything is
# built with coverage instrumentation, AddressSanitizer and UBSan.
option(UNPILE_BUILD_FUZZERS "Build the libFuzzer harnesses of tests/fuzz (clang)" OFF)
if(UNPILE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "UNPILE_BUILD_FUZZERS needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()
include(GNUInstallDirs)
if(PROJECT_IS_TOP_LEVEL)
  option(BUILD_SHARED_LIBS "Build the unpile libraries as shared libraries" OFF)
  # Installed programs and the Python module find the shared libraries beside them.
  set(CMAKE_INSTALL_RPATH $ORIGIN/../${CMAKE_INSTALL_LIBDIR})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Qhull REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
# Bullet's double-precision build, used as an independent reference in tests and benchmarks.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
# The one parallel loop (src/core/parallel.hpp; Debian libtbb-dev 2021.8, oneTBB).
find_package(TBB REQUIRED)
# Ray casting for simulated range scans (Debian libembree-dev 3.13).
find_package(embree 3 REQUIRED)
# Learned support probabilities (thesis §5.3.1): OpenCV ml (random forest, MLP;
# Debian libopencv-ml-dev ships no CMake or pkg-config file), libsvm, XGBoost.
find_path(OPENCV_INCLUDE_DIR opencv2/ml.hpp PATH_SUFFIXES opencv4 REQUIRED)
find_library(OPENCV_CORE_LIBRARY opencv_core REQUIRED)
find_library(OPENCV_ML_LIBRARY opencv_ml REQUIRED)
find_path(LIBSVM_INCLUDE_DIR libsvm/svm.h REQUIRED)
find_library(LIBSVM_LIBRARY svm REQUIRED)
# (Debian's xgboost CMake file also wants the xgboost program: the library alone is found.)
find_path(XGBOOST_INCLUDE_DIR xgboost/c_api.h REQUIRED)
find_library(XGBOOST_LIBRARY xgboost REQUIRED)

# One target per module: core <- geometry <- scene <- {io, refine, contacts};
# contacts <- statics <- decision; core <- worlds; {learning, worlds} <- evaluation.
# Each module is installed and exported as unpile::<name> (cmake/unpileConfig.cmake.in).
function(unpile_module name)
  cmake_parse_arguments(M "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(unpile_${name} ${M_SOURCES})
  add_library(unpile::${name} ALIAS unpile_${name})
  set_target_properties(unpile_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(unpile_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                            PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(unpile_${name} PUBLIC ${M_PUBLIC} PRIVATE ${M_PRIVATE})
  install(TARGETS unpile_${name} EXPORT unpileTargets)
endfunction()

# Third-party backends that most commands never use are plugins, loaded when
# first used (src/io/backend_plugin.hpp): linked into every program, their
# libraries cost each start ~15 ms CPU of mapping and relocation (docs/benchmarks.md,
# "unpile decide end to end"). A plugin is a part of its module, not a target of
# its own for users: it is built into <build>/<libdir>/unpile, installed into
# <prefix>/<libdir>/unpile, and holds no unpile code but its own sources.
set(UNPILE_PLUGIN_SUBDIR ${CMAKE_INSTALL_LIBDIR}/unpile)
function(unpile_plugin module name)
  cmake_parse_arguments(P "" "" "SOURCES;PRIVATE" ${ARGN})
  set(target unpile_${name}_plugin)
  add_library(${target} MODULE ${P_SOURCES})
  set_target_properties(${target} PROPERTIES PREFIX "" OUTPUT_NAME unpile_${name}-${PROJECT_VERSION}
                        LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${UNPILE_PLUGIN_SUBDIR}
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${target} PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json ${P_PRIVATE})
  if(NOT UNPILE_BUILD_FUZZERS AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")  # (a sanitized plugin takes the sanitizer's runtime from the program)
    target_link_options(${target} PRIVATE LINKER:--no-undefined)  # nothing wanted from the program
  endif()
  install(TARGETS ${target} LIBRARY DESTINATION ${UNPILE_PLUGIN_SUBDIR})
  add_dependencies(unpile_${module} ${target})  # whatever links the module gets its plugin built
endfunction()

add_library(unpile_core INTERFACE)
add_library(unpile::core ALIAS unpile_core)
set_target_properties(unpile_core PROPERTIES EXPORT_NAME core)
target_include_directories(unpile_core INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(unpile_core INTERFACE Eigen3::Eigen)
install(TARGETS unpile_core EXPORT unpileTargets)

unpile_module(geometry
  SOURCES src/geometry/polyhedron.cpp src/geometry/shape.cpp src/geometry/sat.cpp src/geometry/broadphase.cpp
          src/geometry/inertia.cpp
  PUBLIC unpile::core
  PRIVATE Qhull::qhull_r)

unpile_module(scene
  SOURCES src/scene/scene.cpp src/scene/container.cpp src/scene/overlaps.cpp src/scene/pile_kind.cpp
          src/scene/stacked_pile.cpp
  PUBLIC unpile::geometry)

# Mesh shapes are read with assimp (Debian libassimp-dev 5.2).
find_package(assimp REQUIRED)
unpile_module(io
  SOURCES src/io/scene_reader.cpp src/io/scene_writer.cpp src/io/json_fields.cpp src/io/field_typos.cpp
          src/io/mesh_file.cpp src/io/backend_plugin.cpp
  PUBLIC unpile::scene nlohmann_json::nlohmann_json
  PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(unpile_io PRIVATE UNPILE_PLUGIN_VERSION="${PROJECT_VERSION}"
                           UNPILE_PLUGIN_SUBDIR="${UNPILE_PLUGIN_SUBDIR}"
                           UNPILE_PLUGIN_BUILD_DIR="${PROJECT_BINARY_DIR}/${UNPILE_PLUGIN_SUBDIR}"
                           UNPILE_PLUGIN_INSTALL_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/unpile")
unpile_plugin(io assimp SOURCES src/io/assimp_mesh_reader.cpp PRIVATE assimp::assimp)

unpile_module(refine
  SOURCES src/refine/refine.cpp src/refine/search_state.cpp src/refine/astar.cpp src/refine/dls.cpp
          src/refine/slp.cpp src/refine/settle.cpp src/refine/perturb.cpp
  PUBLIC unpile::scene
  PRIVATE PkgConfig::CLP)

unpile_module(contacts
  SOURCES src/contacts/contacts.cpp src/contacts/convex2d.cpp
  PUBLIC unpile::scene)

unpile_module(statics
  SOURCES src/statics/equilibrium.cpp src/statics/support.cpp
  PUBLIC unpile::contacts
  PRIVATE PkgConfig::CLP TBB::tbb)

unpile_module(decision
  SOURCES src/decision/decision.cpp src/decision/plan.cpp
  PUBLIC unpile::statics)

# Possible worlds of support relations and the expected-cost decision (thesis §5.3.3, §5.4).
unpile_module(worlds
  SOURCES src/worlds/possible_worlds.cpp src/worlds/support_matrix.cpp src/worlds/exact_worlds.cpp
          src/worlds/world_sampler.cpp src/worlds/expected_cost.cpp
  PUBLIC unpile::core)

# Simulated range scans (thesis Table 3.1 sensors) by ray casting with Embree 3.
unpile_module(sensing
  SOURCES src/sensing/sensor.cpp src/sensing/scan.cpp src/sensing/cloud_io.cpp src/sensing/cloud_fields.cpp
          src/sensing/pcd_read.cpp src/sensing/ply_read.cpp src/sensing/lzf.cpp src/sensing/scene_cloud.cpp
  PUBLIC unpile::io
  PRIVATE embree TBB::tbb)

# JSON reports and text summaries of refinement, analysis, plans and scans (CLI and Python share them).
unpile_module(report
  SOURCES src/report/reports.cpp src/report/scan_report.cpp src/report/support_graph.cpp
          src/report/decide_report.cpp
  PUBLIC unpile::decision unpile::io unpile::refine unpile::sensing unpile::worlds)

# Physics-settled piles, removal ground truth and agreement (Bullet, double build, margin 0).
unpile_module(simulation
  SOURCES src/simulation/physics_world.cpp src/simulation/generate.cpp src/simulation/oracle.cpp
          src/simulation/agreement.cpp src/simulation/dataset.cpp src/simulation/verify.cpp
  PUBLIC unpile::decision unpile::io
  PRIVATE PkgConfig::BULLET TBB::tbb)

# Scenes out to MuJoCo (MJCF), ROS (URDF) and mesh tools (OBJ).
unpile_module(exchange
  SOURCES src/exchange/mjcf.cpp src/exchange/urdf.cpp src/exchange/obj.cpp
  PUBLIC unpile::scene)

# Pair features, training sets and support classifiers for incomplete detections
# (thesis §5.3.1-5.3.2, §5.5.1); the shipped model is embedded in the library.
set(UNPILE_DEFAULT_MODEL ${PROJECT_SOURCE_DIR}/data/models/default.model)
set(UNPILE_DEFAULT_MODEL_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/default_model.cpp)
set(UNPILE_DEFAULT_MODEL_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/embed_file.cmake)
if(EXISTS ${UNPILE_DEFAULT_MODEL})
  list(APPEND UNPILE_DEFAULT_MODEL_DEPENDS ${UNPILE_DEFAULT_MODEL})
endif()
add_custom_command(OUTPUT ${UNPILE_DEFAULT_MODEL_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${UNPILE_DEFAULT_MODEL} -DOUTPUT=${UNPILE_DEFAULT_MODEL_CPP}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_file.cmake
  DEPENDS ${UNPILE_DEFAULT_MODEL_DEPENDS}
  COMMENT "Embedding data/models/default.model")
unpile_module(learning
  SOURCES src/learning/features.cpp src/learning/training_set.cpp src/learning/training.cpp
          src/learning/support_model.cpp src/learning/classifier.cpp src/learning/xgboost_learner.cpp
          ${UNPILE_DEFAULT_MODEL_CPP}
  PUBLIC unpile::io unpile::sensing
  PRIVATE ${XGBOOST_LIBRARY} ${CMAKE_DL_LIBS})
target_include_directories(unpile_learning SYSTEM PRIVATE ${XGBOOST_INCLUDE_DIR})
# The shipped model is XGBoost's; the other learners are a plugin.
unpile_plugin(learning learners
  SOURCES src/learning/learners_plugin.cpp src/learning/opencv_learners.cpp src/learning/svm_learner.cpp
  PRIVATE ${OPENCV_ML_LIBRARY} ${OPENCV_CORE_LIBRARY} ${LIBSVM_LIBRARY})
target_include_directories(unpile_learners_plugin SYSTEM PRIVATE ${OPENCV_INCLUDE_DIR} ${LIBSVM_INCLUDE_DIR})
# The DBAF sums must give the same bits on every x86-64 build, -march=native (FMA)
# included: the compiler may not fuse their multiply-adds (one rounding, not two),
# nor those of the rotation into the world frame that cloudInWorld shares with them.
set_source_files_properties(src/learning/features.cpp src/sensing/scene_cloud.cpp PROPERTIES COMPILE_OPTIONS $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>)
install(FILES ${UNPILE_DEFAULT_MODEL} DESTINATION ${CMAKE_INSTALL_DATADIR}/unpile/models OPTIONAL)

# `unpile evaluate`: classifiers and their decision makers on held-out piles (thesis §5.5.4).
unpile_module(evaluation
  SOURCES src/evaluation/metrics.cpp src/evaluation/evaluation.cpp src/evaluation/evaluation_report.cpp
  PUBLIC unpile::learning unpile::worlds)

# The whole library: unpile::unpile.
add_library(unpile INTERFACE)
add_library(unpile::unpile ALIAS unpile)
target_link_libraries(unpile INTERFACE unpile::geometry unpile::scene unpile::io unpile::refine
                                       unpile::contacts unpile::statics unpile::decision unpile::report unpile::sensing
                                       unpile::simulation unpile::exchange unpile::learning unpile::worlds
                                       unpile::evaluation)
install(TARGETS unpile EXPORT unpileTargets)
install(DIRECTORY include/unpile TYPE INCLUDE)
install(FILES LICENSE README.md TYPE DOC)
include(cmake/package.cmake)

add_subdirectory(apps/unpile)

if(UNPILE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(UNPILE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(PROJECT_IS_TOP_LEVEL)
  add_executable(make_stacked_pile tools/make_stacked_pile.cpp)
  target_link_libraries(make_stacked_pile PRIVATE unpile CLI11::CLI11)
  add_subdirectory(examples)
endif()

# After enable_testing(): python/ registers its pytest suite with ctest.
if(UNPILE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
