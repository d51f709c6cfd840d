# image: pixels without GL (an RGBA image, rectangles of pixels), below render so that PNG files,
# image diffs and frame sinks need no GL header.
add_library(rotviz_image INTERFACE)
target_include_directories(rotviz_image INTERFACE ${PROJECT_SOURCE_DIR}/src)
