cmake_minimum_required(VERSION 3.25)
project(rotviz VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the renderer and the benchmarks are meant to be fast.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ROTVIZ_BUILD_TESTS "Build the test suite" ON)
option(ROTVIZ_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(ROTVIZ_FUZZ "Build the fuzz targets as libFuzzer programs (clang; see tools/fuzz.sh)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(ROTVIZ_FUZZ)
  # Every library is instrumented for libFuzzer's coverage and checked by ASan and UBSan.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency is a Debian 12 package (see tools/setup.sh); nothing is downloaded.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
# Dear ImGui (Debian builds the core, with its FreeType font builder, as a static library).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui freetype2)

include(cmake/embed.cmake)

add_subdirectory(src/so3)
add_subdirectory(src/scene)
add_subdirectory(src/render)
add_subdirectory(src/vector)
add_subdirectory(src/output)
add_subdirectory(src/app)

if(ROTVIZ_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

# The fuzz targets: libFuzzer programs with ROTVIZ_FUZZ, corpus-replay tests otherwise.
if(ROTVIZ_FUZZ OR ROTVIZ_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()

if(ROTVIZ_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
