# Output layer (no GL): PNG files, image comparison, atomic writes, the frame writer, child
# processes.
rotviz_add_gtest(output_tests
  SOURCES png_test.cpp image_diff_test.cpp atomic_file_test.cpp frame_writer_test.cpp
          child_process_test.cpp
          downsample_test.cpp confinement_test.cpp text_escaping_test.cpp
  LIBS rotviz_output)
