# Fuzz targets (docs/hardening.md): one LLVMFuzzerTestOneInput per reader of untrusted input.
#   -DROTVIZ_FUZZ=ON (clang-14): fuzz_NAME is a libFuzzer executable, with the whole project
#     instrumented for coverage, ASan and UBSan (tools/fuzz.sh builds and runs them).
#   otherwise: fuzz_NAME is the same target with replay_main.cpp; ctest's fuzz.NAME replays the
#     committed corpus fuzz/corpus/NAME/ and the crashers found, fuzz/regressions/NAME/.
function(rotviz_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  if(ROTVIZ_FUZZ)
    add_executable(fuzz_${name} ${name}.cpp ${ARG_SOURCES})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${name} ${name}.cpp replay_main.cpp ${ARG_SOURCES})
    add_dependencies(rotviz_test_programs fuzz_${name})
    # Crashers found by fuzzing stay in regressions/NAME/, outside the minimized corpus.
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    endif()
    add_test(NAME fuzz.${name} COMMAND fuzz_${name} ${inputs})
    set_tests_properties(fuzz.${name} PROPERTIES TIMEOUT 300)
  endif()
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_LIBS})
endfunction()

rotviz_fuzz_target(scene_json LIBS rotviz_scene)
rotviz_fuzz_target(set_assignment LIBS rotviz_scene)
rotviz_fuzz_target(convert_line
  SOURCES ${PROJECT_SOURCE_DIR}/src/app/convert/convert_line.cpp
          ${PROJECT_SOURCE_DIR}/src/app/convert/convert_json.cpp
          ${PROJECT_SOURCE_DIR}/src/app/convert/convert_rotation.cpp
  LIBS rotviz_scene)
rotviz_fuzz_target(png_reader LIBS rotviz_output)
rotviz_fuzz_target(view_script SOURCES ${PROJECT_SOURCE_DIR}/src/app/viewer/ui_script.cpp
  LIBS rotviz_scene)
rotviz_fuzz_target(png_record LIBS rotviz_figure)
rotviz_fuzz_target(manifest
  SOURCES ${PROJECT_SOURCE_DIR}/src/app/test/manifest.cpp
          ${PROJECT_SOURCE_DIR}/src/app/commands/json_location.cpp
  LIBS rotviz_figure)
rotviz_fuzz_target(log_reader LIBS rotviz_scene)
