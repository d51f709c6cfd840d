# Install rules and the Debian package: `cmake --install`, `cpack -G DEB`, `dpkg -x` into a
# scratch root and the installed rotviz, man page and bash completion run from there
# (tests/package/package_test.py). Both need `all` built (the man page and the completion).
foreach(_case install_tree deb_package)
  add_test(NAME package.${_case}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/package_test.py ${PROJECT_BINARY_DIR}
            ${_case})
  set_tests_properties(package.${_case} PROPERTIES ENVIRONMENT "${ROTVIZ_TEST_ENV}" TIMEOUT 120)
endforeach()
