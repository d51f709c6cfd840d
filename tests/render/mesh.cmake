# CPU mesh builders (no GL context needed): normals, orientation, watertightness, sizes.
rotviz_add_gtest(mesh_tests
  SOURCES mesh_test.cpp
  LIBS rotviz_render)

# The mesh cache (GL context): bounded under animated keys.
rotviz_add_gtest(mesh_cache_tests
  SOURCES mesh_cache_test.cpp
  LIBS rotviz_render)
