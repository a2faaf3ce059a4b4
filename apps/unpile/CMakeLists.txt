add_executable(unpile_cli main.cpp command_suggestion.cpp option_checks.cpp refine_commands.cpp analysis_commands.cpp
                          analysis_options.cpp simulation_commands.cpp scan_command.cpp
                          pile_inputs.cpp learning_commands.cpp worlds_commands.cpp)
set_target_properties(unpile_cli PROPERTIES OUTPUT_NAME unpile)
target_compile_definitions(unpile_cli PRIVATE UNPILE_VERSION="${PROJECT_VERSION}")
target_link_libraries(unpile_cli PRIVATE unpile CLI11::CLI11)
target_include_directories(unpile_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)  # io's edit distance
install(TARGETS unpile_cli)
