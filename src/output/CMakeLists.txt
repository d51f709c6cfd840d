# output: PNG files and sequences, videos through ffmpeg, image comparison, atomic writes (no GL).

# PNG files, image comparison and downsampling, and the atomic writes beneath them need image/
# alone: a library of their own, with nothing of render/ or vector/ (no GL, Dear ImGui or
# FreeType), for whatever compares or writes pixels without drawing them
# (tests/output/image_files_tests links it alone).
add_library(rotviz_image_files STATIC
  atomic_file.cpp
  directory.cpp
  downsample.cpp
  image_diff.cpp
  png.cpp
)
target_include_directories(rotviz_image_files PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotviz_image_files PUBLIC rotviz_image PNG::PNG PkgConfig::DEFLATE)

add_library(rotviz_output STATIC
  confinement.cpp
  cairo_library.cpp
  child_process.cpp
  font_face.cpp
  latex_overlay.cpp
  markup_text.cpp
  pdf_writer.cpp
  frame_writer.cpp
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
target_link_libraries(rotviz_output PUBLIC rotviz_image_files Threads::Threads
  rotviz_vector PRIVATE PkgConfig::FREETYPE)
