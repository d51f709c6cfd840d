# output: PNG files and sequences, videos through ffmpeg, image comparison, atomic writes (no GL).
add_library(rotviz_output STATIC
  atomic_file.cpp
  child_process.cpp
  downsample.cpp
  font_face.cpp
  image_diff.cpp
  latex_overlay.cpp
  markup_text.cpp
  pdf_writer.cpp
  frame_writer.cpp
  png.cpp
  png_sequence.cpp
  svg_writer.cpp
  video_writer.cpp
)
target_include_directories(rotviz_output PUBLIC ${PROJECT_SOURCE_DIR}/src)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf cairo-ft)
target_link_libraries(rotviz_output PUBLIC PNG::PNG PkgConfig::DEFLATE Threads::Threads
  rotviz_vector PkgConfig::CAIRO)
