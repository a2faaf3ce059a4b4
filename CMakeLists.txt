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
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -g)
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

# One target per module: core <- geometry <- scene <- {io, refine, contacts};
# contacts <- statics <- decision.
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

add_library(unpile_core INTERFACE)
add_library(unpile::core ALIAS unpile_core)
set_target_properties(unpile_core PROPERTIES EXPORT_NAME core)
target_include_directories(unpile_core INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(unpile_core INTERFACE Eigen3::Eigen)
install(TARGETS unpile_core EXPORT unpileTargets)

unpile_module(geometry
  SOURCES src/geometry/polyhedron.cpp src/geometry/shape.cpp src/geometry/sat.cpp src/geometry/broadphase.cpp
  PUBLIC unpile::core
  PRIVATE Qhull::qhull_r)

unpile_module(scene
  SOURCES src/scene/scene.cpp src/scene/container.cpp src/scene/overlaps.cpp src/scene/pile_kind.cpp
          src/scene/stacked_pile.cpp
  PUBLIC unpile::geometry)

unpile_module(io
  SOURCES src/io/scene_reader.cpp src/io/scene_writer.cpp src/io/json_fields.cpp src/io/field_typos.cpp
  PUBLIC unpile::scene nlohmann_json::nlohmann_json)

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

# Simulated range scans (thesis Table 3.1 sensors) by ray casting with Embree 3.
unpile_module(sensing
  SOURCES src/sensing/sensor.cpp src/sensing/scan.cpp src/sensing/cloud_io.cpp
  PUBLIC unpile::scene
  PRIVATE embree TBB::tbb)

# JSON reports and text summaries of refinement, analysis, plans and scans (CLI and Python share them).
unpile_module(report
  SOURCES src/report/reports.cpp src/report/scan_report.cpp
  PUBLIC unpile::decision unpile::io unpile::refine unpile::sensing)

# Physics-settled piles, removal ground truth and agreement (Bullet, double build, margin 0).
unpile_module(simulation
  SOURCES src/simulation/physics_world.cpp src/simulation/generate.cpp src/simulation/oracle.cpp
          src/simulation/agreement.cpp src/simulation/dataset.cpp src/simulation/verify.cpp
  PUBLIC unpile::decision unpile::io
  PRIVATE PkgConfig::BULLET TBB::tbb)

# The whole library: unpile::unpile.
add_library(unpile INTERFACE)
add_library(unpile::unpile ALIAS unpile)
target_link_libraries(unpile INTERFACE unpile::geometry unpile::scene unpile::io unpile::refine
                                       unpile::contacts unpile::statics unpile::decision unpile::report unpile::sensing
                                       unpile::simulation)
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
