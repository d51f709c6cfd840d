# CPU mesh builders (no GL context needed): normals, orientation, watertightness, sizes.
rotviz_add_gtest(mesh_tests
  SOURCES mesh_test.cpp
  LIBS rotviz_render)
