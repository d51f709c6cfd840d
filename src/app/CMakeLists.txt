add_executable(rotviz
  main.cpp
  convert.cpp
)
target_include_directories(rotviz PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotviz PRIVATE rotviz_so3 CLI11::CLI11 nlohmann_json::nlohmann_json)
# The binary is build/rotviz, as the README's commands expect.
set_target_properties(rotviz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
