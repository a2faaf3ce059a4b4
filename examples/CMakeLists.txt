# Built inside unpile's tree, or on its own against an installed unpile:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=PREFIX
cmake_minimum_required(VERSION 3.22)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(unpile_examples LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  find_package(unpile CONFIG REQUIRED)
endif()

add_executable(safest_object safest_object.cpp)
target_link_libraries(safest_object PRIVATE unpile::unpile)
