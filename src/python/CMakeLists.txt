# python: the package `rotviz` for Python 3 (pybind11), a thin binding of the layers below, the
# same library the command line is built from. Built when Debian's pybind11-dev and python3-dev
# are installed (tools/setup.sh --tests); it lands, ready to import, in
# ${PROJECT_BINARY_DIR}/python/rotviz (PYTHONPATH=build/python).
# The module's own C++ (no Python in it), tested by gtest in every build, the sanitizers' too.
add_library(rotviz_python_core STATIC convert_arrays.cpp)
target_link_libraries(rotviz_python_core PUBLIC rotviz_so3)

# Debian's own Python, the one its python3-numpy (and the .deb) is for, not one earlier on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "rotviz: the Python module is not built (needs pybind11-dev and python3-dev)")
  return()
endif()

set(ROTVIZ_PYTHON_PACKAGE ${PROJECT_BINARY_DIR}/python/rotviz)
pybind11_add_module(rotviz_python MODULE module.cpp diff_statistics.cpp figure_object.cpp
                    golden_check.cpp parameter_table.cpp scene_error_place.cpp track_object.cpp)
set_target_properties(rotviz_python PROPERTIES OUTPUT_NAME _rotviz
                      LIBRARY_OUTPUT_DIRECTORY ${ROTVIZ_PYTHON_PACKAGE})
target_link_libraries(rotviz_python PRIVATE rotviz_python_core rotviz_suite)

# The package's Python files beside the compiled part, copied again whenever one changes (a
# copy made only when the module links would leave the tests running an edited file's old copy).
file(GLOB ROTVIZ_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rotviz/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/rotviz/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/rotviz/py.typed)
set(ROTVIZ_PYTHON_COPIES)
foreach(_file ${ROTVIZ_PYTHON_FILES})
  get_filename_component(_name ${_file} NAME)
  add_custom_command(OUTPUT ${ROTVIZ_PYTHON_PACKAGE}/${_name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_file} ${ROTVIZ_PYTHON_PACKAGE}/${_name}
    DEPENDS ${_file} VERBATIM)
  list(APPEND ROTVIZ_PYTHON_COPIES ${ROTVIZ_PYTHON_PACKAGE}/${_name})
endforeach()
add_custom_target(rotviz_python_files ALL DEPENDS ${ROTVIZ_PYTHON_COPIES})
add_dependencies(rotviz_python rotviz_python_files)

# Installed where Debian's python3 finds packages (the .deb ships it: docs/python.md).
install(TARGETS rotviz_python LIBRARY DESTINATION lib/python3/dist-packages/rotviz)
install(FILES ${ROTVIZ_PYTHON_FILES} DESTINATION lib/python3/dist-packages/rotviz)
# The pytest plugin's entry point (rotviz.pytest, docs/pytest.md): pytest loads the `pytest11`
# entry points of the .dist-info folders beside the installed packages. Its name is the module's,
# so `-p rotviz.pytest` or `pytest_plugins = ["rotviz.pytest"]` given as well loads it once. Not
# in the build tree: there the plugin is enabled by name, as the tests do.
set(ROTVIZ_DIST_INFO ${CMAKE_CURRENT_BINARY_DIR}/rotviz-${PROJECT_VERSION}.dist-info)
file(WRITE ${ROTVIZ_DIST_INFO}/METADATA
     "Metadata-Version: 2.1\nName: rotviz\nVersion: ${PROJECT_VERSION}\n"
     "Summary: figures and animations of 3D rotations, rendered off-screen\n")
file(WRITE ${ROTVIZ_DIST_INFO}/entry_points.txt "[pytest11]\nrotviz.pytest = rotviz.pytest\n")
install(DIRECTORY ${ROTVIZ_DIST_INFO} DESTINATION lib/python3/dist-packages)
