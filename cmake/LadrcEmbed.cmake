# Compiles a text file into the binary as a std::string_view, so the default job and the
# hand-picked gains work from any directory, installed or not.
function(ladrc_embed_text target symbol source)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/generated/config/embedded_${symbol}.hpp)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DSOURCE=${source} -DOUTPUT=${out} -DSYMBOL=${symbol}
            -P ${PROJECT_SOURCE_DIR}/cmake/LadrcEmbedScript.cmake
    DEPENDS ${source} ${PROJECT_SOURCE_DIR}/cmake/LadrcEmbedScript.cmake
    COMMENT "Embedding ${source}")
  target_sources(${target} PRIVATE ${out})
endfunction()

# Embeds every file matching `pattern` under `base` as a table of {relative path, content}.
function(ladrc_embed_files target symbol base)
  file(GLOB_RECURSE files CONFIGURE_DEPENDS RELATIVE ${base} ${ARGN})
  list(SORT files)
  set(absolute "")
  foreach(f ${files})
    list(APPEND absolute ${base}/${f})
  endforeach()
  set(out ${CMAKE_CURRENT_BINARY_DIR}/generated/config/embedded_${symbol}.hpp)
  string(REPLACE ";" "\\;" files_arg "${files}")
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DBASE=${base} "-DFILES=${files_arg}" -DOUTPUT=${out} -DSYMBOL=${symbol}
            -P ${PROJECT_SOURCE_DIR}/cmake/LadrcEmbedFilesScript.cmake
    DEPENDS ${absolute} ${PROJECT_SOURCE_DIR}/cmake/LadrcEmbedFilesScript.cmake
    COMMENT "Embedding the shipped configs")
  target_sources(${target} PRIVATE ${out})
endfunction()
