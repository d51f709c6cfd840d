# output: PNG files and sequences, videos through ffmpeg, image comparison, atomic writes (no GL).
add_library(rotviz_output STATIC
  atomic_file.cpp
  confinement.cpp
  directory.cpp
  cairo_library.cpp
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
  text_lines.cpp
  video_writer.cpp
)
target_include_directories(rotviz_output PUBLIC ${PROJECT_SOURCE_DIR}/src)
# libcairo is opened by the first PDF (cairo_library.cpp, through render/shared_library): only its
# headers at build time (cairo-ft for FreeType font faces, in libcairo.so.2 itself); the package's
# Depends declare it (../../CMakeLists.txt). FreeType is linked: font_face.cpp reads the fonts' metrics
# for SVG and PDF (and the figure's text atlas, render/, links it through Dear ImGui).
pkg_check_modules(CAIRO REQUIRED cairo cairo-pdf cairo-ft)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
target_include_directories(rotviz_output PRIVATE ${CAIRO_INCLUDE_DIRS})
target_link_libraries(rotviz_output PUBLIC PNG::PNG PkgConfig::DEFLATE Threads::Threads
  rotviz_vector PRIVATE PkgConfig::FREETYPE)
