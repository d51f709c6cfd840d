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
# Position-independent code everywhere: the Python module (src/python) is a shared object that
# links the same static libraries as the executable. No semantic interposition, so that GCC
# still inlines and calls directly within each library as it does for the executable.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(ROTVIZ_BUILD_TESTS "Build the test suite" ON)
option(ROTVIZ_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(ROTVIZ_FUZZ "Build the fuzz targets as libFuzzer programs (clang; see tools/fuzz.sh)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                    -fno-semantic-interposition)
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
# libOSMesa, libSDL2 and libcairo: their headers at build time; the libraries themselves are
# opened when first needed (the first GL context, src/render/context.cpp; the viewer's window,
# src/app/viewer/sdl_library.cpp; the first PDF, src/output/cairo_library.cpp), so they are not
# linked and are declared in the package's Depends below. SDL2 is optional: without its headers
# `rotviz view` is headless only.
pkg_check_modules(OSMESA REQUIRED osmesa)
pkg_check_modules(SDL2 sdl2)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
# Dear ImGui (Debian builds the core, with its FreeType font builder, as a static library).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui freetype2)

include(cmake/embed.cmake)

add_subdirectory(src/so3)
add_subdirectory(src/scene)
add_subdirectory(src/image)
add_subdirectory(src/render)
add_subdirectory(src/vector)
add_subdirectory(src/output)
add_subdirectory(src/figure)
add_subdirectory(src/suite)
add_subdirectory(src/app)
add_subdirectory(src/python)

# --- What was built: version and git revision, regenerated on every build -------------------
set(ROTVIZ_BUILD_INFO ${PROJECT_BINARY_DIR}/generated/build_info.cpp)
add_custom_target(rotviz_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${ROTVIZ_BUILD_INFO}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${ROTVIZ_BUILD_INFO}
  COMMENT "Reading the git revision"
  VERBATIM)
target_sources(rotviz PRIVATE ${ROTVIZ_BUILD_INFO})
add_dependencies(rotviz rotviz_build_info)

# --- Man page and bash completion, generated from the binary's own --help -------------------
# help2man reads `rotviz --help` (the version is given, not read from `rotviz --version`: that
# also names the build machine's git tree and renderer, which a man page must not); every
# subcommand's --help is read by tools/cli_reference.py for the man page's SUBCOMMANDS section and for the completion, so a new
# subcommand or flag appears in both with nothing to list by hand. Part of `all`, not of the
# `rotviz` target: the first set-up command builds only the binary. The sanitizer build runs
# the instrumented binary here, outside ctest's LSan suppressions: no leak check for these runs.
include(GNUInstallDirs)
find_program(HELP2MAN help2man)
set(ROTVIZ_RUN_TOOL ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0)
# The generated files' folder, made here: Ninja creates an output's folder itself, Make does not
# (`cmake -S . -B b && cmake --build b`, the default generator, failed without it; issue 24 item 7).
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share)
set(ROTVIZ_COMPLETION ${PROJECT_BINARY_DIR}/share/rotviz.bash-completion)
add_custom_command(OUTPUT ${ROTVIZ_COMPLETION}
  COMMAND ${ROTVIZ_RUN_TOOL} /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/cli_reference.py
          bash-completion $<TARGET_FILE:rotviz> ${ROTVIZ_COMPLETION}
  DEPENDS rotviz ${PROJECT_SOURCE_DIR}/tools/cli_reference.py
  COMMENT "Generating the bash completion from rotviz --help"
  VERBATIM)
set(ROTVIZ_DOC_OUTPUTS ${ROTVIZ_COMPLETION})
install(TARGETS rotviz RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${ROTVIZ_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME rotviz)
if(HELP2MAN)
  set(ROTVIZ_MAN_INCLUDE ${PROJECT_BINARY_DIR}/share/rotviz.h2m)
  set(ROTVIZ_MAN ${PROJECT_BINARY_DIR}/share/rotviz.1)
  add_custom_command(OUTPUT ${ROTVIZ_MAN}
    COMMAND ${ROTVIZ_RUN_TOOL} /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/cli_reference.py
            man-include $<TARGET_FILE:rotviz> ${ROTVIZ_MAN_INCLUDE}
    COMMAND ${ROTVIZ_RUN_TOOL} ${HELP2MAN} --no-info --section=1 --version-string=${PROJECT_VERSION}
            "--name=figures and animations of 3D rotations, rendered off-screen"
            --include=${ROTVIZ_MAN_INCLUDE} --output=${ROTVIZ_MAN} $<TARGET_FILE:rotviz>
    DEPENDS rotviz ${PROJECT_SOURCE_DIR}/tools/cli_reference.py
    COMMENT "Generating rotviz.1 with help2man"
    VERBATIM)
  list(APPEND ROTVIZ_DOC_OUTPUTS ${ROTVIZ_MAN})
  install(FILES ${ROTVIZ_MAN} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "rotviz: help2man not found (tools/setup.sh --tests installs it): no man page")
endif()
add_custom_target(rotviz_docs ALL DEPENDS ${ROTVIZ_DOC_OUTPUTS})

# --- Debian package: cpack -G DEB (tests/package checks it) ---------------------------------
# The binary embeds the presets and shaders (cmake/embed.cmake); the fonts are read from
# Debian's DejaVu packages and libOSMesa, libSDL2 and libcairo are opened at run time (dlopen,
# no DT_NEEDED), so those are declared by hand, each with the version dpkg-shlibdeps gave when
# the binary linked it (libosmesa6's shlibs entry; libsdl2-2.0-0's and libcairo2's symbols
# files: the newest version among the functions rotviz calls); the libraries the binary links
# are computed by dpkg-shlibdeps.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME rotviz)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "figures and animations of 3D rotations, rendered off-screen")
set(CPACK_PACKAGE_CONTACT "rotviz developers <rotviz@invalid>")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(ROTVIZ_OPENED_LIBRARIES "libosmesa6 (>= 10.2~), libcairo2 (>= 1.15.8)")
if(SDL2_FOUND)
  string(APPEND ROTVIZ_OPENED_LIBRARIES ", libsdl2-2.0-0 (>= 2.0.12)")
endif()
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "${ROTVIZ_OPENED_LIBRARIES}, fonts-dejavu-core, fonts-dejavu-extra")
# ffmpeg for videos; NumPy for the Python module (rotviz imports it).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg, python3-numpy")
set(CPACK_STRIP_FILES ON)
include(CPack)

if(ROTVIZ_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # Every program ctest runs, and nothing else (not the man page and completion of rotviz_docs,
  # which only the package tests read): tools/sanitize.sh builds just this. Each test program,
  # stand-in library and corpus replay adds itself.
  add_custom_target(rotviz_test_programs)
  add_dependencies(rotviz_test_programs rotviz)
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
