# The Python module `unpile`: a package directory assembled in the build tree
# (build/python/unpile: __init__.py and the _unpile extension), importable with
# PYTHONPATH=build/python, and installed into the interpreter's site-packages.

# Debian's interpreter has numpy and pybind11; a pyenv or venv python3 first on
# PATH usually has neither.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the module is built for")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 CONFIG REQUIRED)

# site-packages relative to the install prefix: Debian's python searches
# /usr/local/lib/python3.X/dist-packages, so `--prefix /usr/local` lands there.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
          "import os, sysconfig; print(os.path.relpath(sysconfig.get_path('platlib'), sysconfig.get_path('data')))"
  OUTPUT_VARIABLE unpile_default_python_dir OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
set(UNPILE_PYTHON_INSTALL_DIR "${unpile_default_python_dir}" CACHE STRING
    "where `cmake --install` puts the unpile package, relative to the install prefix")

set(package_dir ${PROJECT_BINARY_DIR}/python/unpile)

# NO_EXTRAS: no link-time optimisation (a slow serial link, and GCC 12's false
# -Wstringop-overflow alarms in it) and no stripping.
pybind11_add_module(_unpile NO_EXTRAS
  src/module.cpp src/json_convert.cpp src/scene_bindings.cpp src/analysis_bindings.cpp
  src/refine_bindings.cpp src/simulation_bindings.cpp src/scan_bindings.cpp)
target_link_libraries(_unpile PRIVATE unpile)
set_target_properties(_unpile PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_compile_definitions(_unpile PRIVATE UNPILE_VERSION="${PROJECT_VERSION}")

file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unpile/*.py)
foreach(source ${package_sources})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${package_dir}/${name} COPYONLY)
endforeach()

# With shared unpile libraries (installed by the main component), the module finds them from its own place.
file(RELATIVE_PATH module_to_libdir /prefix/${UNPILE_PYTHON_INSTALL_DIR}/unpile /prefix/${CMAKE_INSTALL_LIBDIR})
set_target_properties(_unpile PROPERTIES INSTALL_RPATH $ORIGIN/${module_to_libdir})
install(TARGETS _unpile LIBRARY DESTINATION ${UNPILE_PYTHON_INSTALL_DIR}/unpile COMPONENT python)
# The plugins in the folder `unpile` beside the module (io/backend_plugin.hpp).
install(TARGETS unpile_assimp_plugin unpile_learners_plugin
        LIBRARY DESTINATION ${UNPILE_PYTHON_INSTALL_DIR}/unpile/unpile COMPONENT python)
install(FILES ${package_sources} DESTINATION ${UNPILE_PYTHON_INSTALL_DIR}/unpile COMPONENT python)

if(UNPILE_BUILD_TESTS)
  set(test_environment "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "UNPILE_BINARY=$<TARGET_FILE:unpile_cli>")
  # One ctest test per pytest file, so that ctest's output names what passed.
  file(GLOB python_test_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/python/test_*.py)
  set(python_tests python_example_plan_pile)
  foreach(file ${python_test_files})
    get_filename_component(name ${file} NAME_WE)
    add_test(NAME python.${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file})
    list(APPEND python_tests python.${name})
  endforeach()
  add_test(NAME python_example_plan_pile
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/plan_pile.py
                   ${PROJECT_SOURCE_DIR}/examples/boxes20_detected.json)
  set_tests_properties(${python_tests} PROPERTIES ENVIRONMENT "${test_environment}")

  # The installed package works on its own: install into a scratch prefix, run the example from there.
  set(scratch_prefix ${PROJECT_BINARY_DIR}/python-install-test)
  add_test(NAME python_install
           COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --component python --prefix ${scratch_prefix})
  add_test(NAME python_installed_example
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/plan_pile.py
                   ${PROJECT_SOURCE_DIR}/examples/boxes20_detected.json)
  add_test(NAME python_installed_location
           COMMAND ${Python3_EXECUTABLE} -c
                   "import unpile, sys; sys.exit(not unpile.__file__.startswith('${scratch_prefix}/'))")
  set_tests_properties(python_install PROPERTIES FIXTURES_SETUP python_installed)
  set_tests_properties(python_installed_example python_installed_location PROPERTIES
                       FIXTURES_REQUIRED python_installed WORKING_DIRECTORY ${scratch_prefix}
                       ENVIRONMENT "PYTHONPATH=${scratch_prefix}/${UNPILE_PYTHON_INSTALL_DIR}")
endif()
