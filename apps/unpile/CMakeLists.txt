# The viewer's page (unpile view): web/build.mjs bundles web/src with three.js
# (npm, web/node_modules: scripts/install-deps.sh runs npm ci) into a C++ source.
find_program(NODE_EXECUTABLE node REQUIRED)
set(web_dir ${PROJECT_SOURCE_DIR}/web)
if(NOT EXISTS ${web_dir}/node_modules/three/package.json OR NOT EXISTS ${web_dir}/node_modules/esbuild/package.json)
  message(FATAL_ERROR "the viewer needs three.js and esbuild from npm: run scripts/install-deps.sh "
                      "(or npm ci in ${web_dir})")
endif()
file(GLOB viewer_sources CONFIGURE_DEPENDS ${web_dir}/src/*)
set(viewer_page ${CMAKE_CURRENT_BINARY_DIR}/viewer_page.cpp)
add_custom_command(OUTPUT ${viewer_page}
                   COMMAND ${NODE_EXECUTABLE} ${web_dir}/build.mjs ${viewer_page}
                   DEPENDS ${web_dir}/build.mjs ${web_dir}/package-lock.json ${viewer_sources}
                   COMMENT "Bundling the viewer page (three.js, esbuild)")

add_executable(unpile_cli main.cpp command_suggestion.cpp option_checks.cpp refine_commands.cpp analysis_commands.cpp
                          analysis_options.cpp simulation_commands.cpp scan_command.cpp view_command.cpp view_data.cpp
                          export_command.cpp pile_inputs.cpp learning_commands.cpp worlds_commands.cpp stop_signals.cpp
                          evaluate_command.cpp
                          ${viewer_page})
set_target_properties(unpile_cli PROPERTIES OUTPUT_NAME unpile)
target_compile_definitions(unpile_cli PRIVATE UNPILE_VERSION="${PROJECT_VERSION}")
target_link_libraries(unpile_cli PRIVATE unpile CLI11::CLI11)
target_include_directories(unpile_cli PRIVATE ${PROJECT_SOURCE_DIR}/src  # io's edit distance and field checks
                                              ${CMAKE_CURRENT_SOURCE_DIR})
install(TARGETS unpile_cli)
