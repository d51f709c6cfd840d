# so3 benchmarks: rotviz's conversions beside Eigen's (speed), and their accuracy side by side.
add_executable(so3_bench bench_so3.cpp)
target_link_libraries(so3_bench PRIVATE rotviz_so3 benchmark::benchmark)
add_executable(so3_accuracy so3_accuracy.cpp)
target_link_libraries(so3_accuracy PRIVATE rotviz_so3)
