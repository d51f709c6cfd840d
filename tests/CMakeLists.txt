# Tests pin the software rasterizer so that goldens are reproducible: llvmpipe picks its code
# path from the CPU's features (FMA changes rounding) and its thread count changes binning.
set(ROTVIZ_TEST_ENV "LP_NUM_THREADS=2;LP_NATIVE_VECTOR_WIDTH=128")

# rotviz_add_gtest(NAME SOURCES... LIBS libs...): one gtest executable, each test a ctest test.
function(rotviz_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  add_dependencies(rotviz_test_programs ${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
    # One value per property: gtest_discover_tests would split an ENVIRONMENT list.
    PROPERTIES ENVIRONMENT "LP_NUM_THREADS=2"
               ENVIRONMENT_MODIFICATION "LP_NATIVE_VECTOR_WIDTH=set:128"
    DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(so3)
add_subdirectory(scene)
add_subdirectory(output)
add_subdirectory(render)
add_subdirectory(vector)
add_subdirectory(cli)
add_subdirectory(layering)
add_subdirectory(docs)
add_subdirectory(package)
add_subdirectory(python)
