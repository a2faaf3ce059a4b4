#!/usr/bin/env bash
# unpile as a subproject (add_subdirectory) leaves the parent's build type and
# output folders alone and builds no tests or benchmarks (issue 11).
#   subproject_test.sh SOURCE_DIR
set -euo pipefail
source=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/parent"
cat > "$work/parent/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.22)
project(parent LANGUAGES CXX)
add_subdirectory("$source" unpile)
if(NOT TARGET unpile::unpile)
  message(FATAL_ERROR "no unpile::unpile target")
endif()
if(TARGET geometry_tests OR TARGET analysis_bench)
  message(FATAL_ERROR "a subproject build must not build unpile's tests or benchmarks")
endif()
CMAKE
cmake -S "$work/parent" -B "$work/build" > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
build_type=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$work/build/CMakeCache.txt")
if [ -n "$build_type" ]; then
  echo "the parent's CMAKE_BUILD_TYPE was set to '$build_type'"; exit 1
fi
for variable in CMAKE_RUNTIME_OUTPUT_DIRECTORY BUILD_SHARED_LIBS Python3_EXECUTABLE; do
  if grep -q "^$variable:" "$work/build/CMakeCache.txt"; then
    echo "the parent's cache got $variable"; exit 1
  fi
done
echo "subproject: parent's cache untouched, no unpile tests or benchmarks"
