# Writes a header with a table of {relative path, content} for every file in FILES
# (a ;-separated list of paths relative to BASE).
set(body "#pragma once\n// Generated from ${BASE}; do not edit.\n#include <string_view>\nnamespace ladrc::config::embedded {\nstruct EmbeddedFile { std::string_view path; std::string_view content; };\ninline constexpr EmbeddedFile ${SYMBOL}[] = {\n")
foreach(relative ${FILES})
  file(READ ${BASE}/${relative} content)
  string(FIND "${content}" ")ladrc_embed\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${relative} contains the raw-string delimiter")
  endif()
  string(APPEND body "  {\"${relative}\", R\"ladrc_embed(${content})ladrc_embed\"},\n")
endforeach()
string(APPEND body "};\n}\n")
file(WRITE ${OUTPUT} "${body}")
