# rotviz_embed(TARGET NAME FILES...): compiles FILES into TARGET as a table of
# {name, bytes} so the binary runs from any directory. NAME is the C++ function
# returning the table: `const std::vector<rotviz::EmbeddedFile>& NAME();`.
function(rotviz_embed target fn_name)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${fn_name}.cpp)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out} -DFN=${fn_name} "-DFILES=${ARGN}"
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    DEPENDS ${ARGN} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    COMMENT "Embedding ${fn_name}"
    VERBATIM)
  target_sources(${target} PRIVATE ${out})
endfunction()
