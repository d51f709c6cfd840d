# The layering of src/ (so3 < scene < image < render < vector < output < app; GL reached only
# from render/, through any chain of headers), read from the #include lines:
# tests/layering/include_layers_test.py; and that it catches includes planted in a copy of src/.
add_test(NAME layering.includes
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/include_layers_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(layering.includes PROPERTIES TIMEOUT 60)
add_test(NAME layering.includes_catches_planted
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/include_layers_selftest.py
          ${PROJECT_SOURCE_DIR})
set_tests_properties(layering.includes_catches_planted PROPERTIES TIMEOUT 60)

# Every JSON parse has a depth limit: nlohmann's parse only inside scene::parse_json_text.
add_test(NAME layering.one_json_parser
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/one_json_parser_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(layering.one_json_parser PROPERTIES TIMEOUT 60)
