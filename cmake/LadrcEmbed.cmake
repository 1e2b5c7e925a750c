# Compiles a text file into the binary as a std::string_view, so the default job and the
# hand-picked gains work from any directory, installed or not.
function(ladrc_embed_text target symbol source)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/generated/app/embedded_${symbol}.hpp)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DSOURCE=${source} -DOUTPUT=${out} -DSYMBOL=${symbol}
            -P ${PROJECT_SOURCE_DIR}/cmake/LadrcEmbedScript.cmake
    DEPENDS ${source} ${PROJECT_SOURCE_DIR}/cmake/LadrcEmbedScript.cmake
    COMMENT "Embedding ${source}")
  target_sources(${target} PRIVATE ${out})
endfunction()
