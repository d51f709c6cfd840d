# Output layer (no GL): PNG files, image comparison, atomic writes, the frame writer, child
# processes.
rotviz_add_gtest(output_tests
  SOURCES frame_writer_test.cpp child_process_test.cpp confinement_test.cpp
          text_escaping_test.cpp
  LIBS rotviz_output)

# PNG files, image comparison, downsampling and atomic writes, linked against
# rotviz_image_files alone: that the program links shows that those files call nothing of
# render/, vector/ or the rest of output/ (static libraries: an undefined symbol fails the link).
rotviz_add_gtest(image_files_tests
  SOURCES png_test.cpp image_diff_test.cpp atomic_file_test.cpp downsample_test.cpp
  LIBS rotviz_image_files)
