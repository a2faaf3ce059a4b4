add_executable(unpile_cli main.cpp)
set_target_properties(unpile_cli PROPERTIES OUTPUT_NAME unpile)
target_link_libraries(unpile_cli PRIVATE unpile CLI11::CLI11)
