# The documentation: every relative link and #anchor of README.md and docs/*.md resolves
# (links_test.py).
add_test(NAME docs.links
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/links_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.links PROPERTIES TIMEOUT 60)

# Every shell example of README.md and docs/*.md runs as shown (examples_test.py): one ctest
# test a page, each in a scratch directory. They render real figures and videos: the longest
# page (animations.md) takes about 25 CPU-seconds.
# The pages are found at configure time; editing a page configures again.
file(GLOB ROTVIZ_DOC_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md
             ${ROTVIZ_DOC_SOURCES})
execute_process(
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/examples_test.py --pages ${PROJECT_SOURCE_DIR}
  OUTPUT_VARIABLE ROTVIZ_DOC_PAGES OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
string(REPLACE "\n" ";" ROTVIZ_DOC_PAGES "${ROTVIZ_DOC_PAGES}")
foreach(_page ${ROTVIZ_DOC_PAGES})
  string(REGEX REPLACE "^docs/|\\.md$" "" _name ${_page})
  add_test(NAME docs.examples.${_name}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/examples_test.py $<TARGET_FILE:rotviz>
            ${PROJECT_SOURCE_DIR} ${_page})
  set_tests_properties(docs.examples.${_name} PROPERTIES ENVIRONMENT "${ROTVIZ_TEST_ENV}"
                       TIMEOUT 600)
endforeach()

# The README's first command in a fresh clone of the committed sources (it builds the binary
# again there, with the compiler cache) leaves `git status` clean: renders/ is what the binary
# makes (first_command_test.py). Skipped outside a git checkout.
add_test(NAME docs.first_command_leaves_a_clean_clone
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/first_command_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.first_command_leaves_a_clean_clone PROPERTIES
  ENVIRONMENT "${ROTVIZ_TEST_ENV}" TIMEOUT 1800 SKIP_RETURN_CODE 77)

# docs/architecture.md names only paths and environment variables that exist
# (architecture_test.py).
add_test(NAME docs.architecture
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/architecture_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.architecture PROPERTIES TIMEOUT 60)

# docs/tutorial.md shows every value each step file of examples/tutorial/ changes, and no value
# the file does not hold (tutorial_test.py).
add_test(NAME docs.tutorial
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tutorial_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.tutorial PROPERTIES TIMEOUT 60)
