# The Python module's pytest suites (Debian python3-pytest), one ctest test per file, run on the
# package as built (build/python/rotviz) and beside the command line it must agree with.
rotviz_add_gtest(python_arrays_test SOURCES convert_arrays_test.cpp LIBS rotviz_python_core)

if(NOT TARGET rotviz_python)
  return()
endif()
# notebook and lecture_notebook: rotviz in Jupyter (issue 27, items 1-2), inline figures, videos
# and the sliders driven from Python (no browser), and examples/lecture.ipynb executed in a python3
# kernel by nbclient and exported to HTML (about 15 s; skipped without Debian's python3-nbclient).
# PYDEVD_DISABLE_FILE_VALIDATION: ipykernel's debugger warns on stderr otherwise.
set(ROTVIZ_PYTHON_SUITES convert math_and_scenes figure tracks stubs notebook lecture_notebook)
foreach(_suite ${ROTVIZ_PYTHON_SUITES})
  add_test(NAME python.${_suite}
    COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/test_${_suite}.py)
  set_tests_properties(python.${_suite} PROPERTIES
    ENVIRONMENT "${ROTVIZ_TEST_ENV};PYTHONPATH=${PROJECT_BINARY_DIR}/python;ROTVIZ=$<TARGET_FILE:rotviz>;ROTVIZ_SOURCE=${PROJECT_SOURCE_DIR};PYDEVD_DISABLE_FILE_VALIDATION=1"
    TIMEOUT 300)
endforeach()
# docs/python.md's and README.md's examples (">>>" lines) run as doctests and must print what
# the page shows.
add_test(NAME python.docs
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider --doctest-glob=python.md
          --doctest-glob=README.md ${PROJECT_SOURCE_DIR}/docs/python.md
          ${PROJECT_SOURCE_DIR}/README.md
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python.docs PROPERTIES
  ENVIRONMENT "${ROTVIZ_TEST_ENV};PYTHONPATH=${PROJECT_BINARY_DIR}/python" TIMEOUT 300)
# The pytest plugin rotviz.pytest (issue 27, item 3), run through pytest's own pytester: each
# inner run is a pytest session of a project with rotviz_golden checks.
add_test(NAME python.pytest_plugin
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider -p pytester
          ${CMAKE_CURRENT_SOURCE_DIR}/test_pytest_plugin.py)
set_tests_properties(python.pytest_plugin PROPERTIES
  ENVIRONMENT "${ROTVIZ_TEST_ENV};PYTHONPATH=${PROJECT_BINARY_DIR}/python" TIMEOUT 300)
# docs/notebooks.md's examples, as python.docs runs docs/python.md's.
add_test(NAME python.docs_notebooks
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider --doctest-glob=notebooks.md
          ${PROJECT_SOURCE_DIR}/docs/notebooks.md)
set_tests_properties(python.docs_notebooks PROPERTIES
  ENVIRONMENT "${ROTVIZ_TEST_ENV};PYTHONPATH=${PROJECT_BINARY_DIR}/python" TIMEOUT 300)
