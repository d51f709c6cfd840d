# output: PNG files and sequences, videos through ffmpeg, image comparison, atomic writes (no GL).
add_library(rotviz_output STATIC
  atomic_file.cpp
  child_process.cpp
  downsample.cpp
  image_diff.cpp
  frame_writer.cpp
  png.cpp
  png_sequence.cpp
  video_writer.cpp
)
target_include_directories(rotviz_output PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotviz_output PUBLIC PNG::PNG PkgConfig::DEFLATE Threads::Threads)
