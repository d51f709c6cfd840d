# Vector layer (no GL of its own): the plane geometry of the display list.
rotviz_add_gtest(vector_tests
  SOURCES plane_geometry_test.cpp
  LIBS rotviz_vector)
