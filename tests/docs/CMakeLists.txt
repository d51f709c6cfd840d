# The documentation: every relative link and #anchor of README.md and docs/*.md resolves
# (links_test.py).
add_test(NAME docs.links
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/links_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.links PROPERTIES TIMEOUT 60)
