# The frame's cost by stage (evaluate, draw, resolve, text, read-back, encode, write), through
# the renderer's stage observer and the PNG writer; docs/benchmarks.md quotes it.
# The heap set up as rotviz's main does (app/process/huge_pages: a file without dependencies).
add_executable(frame_stages frame_stages.cpp ${PROJECT_SOURCE_DIR}/src/app/process/huge_pages.cpp)
target_link_libraries(frame_stages PRIVATE rotviz_output rotviz_render rotviz_scene)
