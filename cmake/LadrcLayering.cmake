# The layout's one-way dependencies, checked on the targets' link closure at configure time
# (README "Layout"): a folder that links what it must not fails the configure step, naming
# the path. scripts/layering_check.py checks the same rule on the sources' includes.

# Every ladrc_* target `target` reaches through LINK_LIBRARIES, into `out`.
function(_ladrc_link_closure target out)
  set(seen "")
  set(queue ${target})
  while(queue)
    list(POP_FRONT queue t)
    if(TARGET ${t})
      get_target_property(aliased ${t} ALIASED_TARGET)
      if(aliased)
        set(t ${aliased})
      endif()
    endif()
    if(t IN_LIST seen OR NOT TARGET ${t})
      continue()
    endif()
    list(APPEND seen ${t})
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(links ${t} INTERFACE_LINK_LIBRARIES)
    else()
      get_target_property(links ${t} LINK_LIBRARIES)
    endif()
    if(links)
      foreach(l IN LISTS links)
        string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" l "${l}")
        list(APPEND queue ${l})
      endforeach()
    endif()
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

# Fails the configure step when `target` reaches any of the targets after it.
function(ladrc_forbid_links target)
  _ladrc_link_closure(${target} closure)
  foreach(forbidden IN LISTS ARGN)
    if(forbidden IN_LIST closure)
      message(FATAL_ERROR "layout: ${target} links ${forbidden}, which the layout forbids (README \"Layout\")")
    endif()
  endforeach()
endfunction()

set(_ladrc_quadrotor ladrc_control ladrc_plant ladrc_simulation ladrc_objectives ladrc_config ladrc_output
    ladrc_tuning ladrc_cluster ladrc_report ladrc_compare)
# parallel/ is the bottom layer, which every folder may link (the installed runtime, control/,
# needs nothing but the standard library and links nothing): it links no folder of its own.
ladrc_forbid_links(ladrc_parallel ${_ladrc_quadrotor} ladrc_optimizer ladrc_distributed)
ladrc_forbid_links(ladrc_control ladrc_parallel)
ladrc_forbid_links(ladrc_optimizer ${_ladrc_quadrotor} ladrc_distributed)
ladrc_forbid_links(ladrc_simulation ladrc_objectives ladrc_config ladrc_output ladrc_tuning ladrc_report)
ladrc_forbid_links(ladrc_objectives ladrc_config ladrc_output ladrc_tuning ladrc_report ladrc_distributed)
ladrc_forbid_links(ladrc_config ladrc_distributed ladrc_output ladrc_tuning ladrc_cluster ladrc_report)
ladrc_forbid_links(ladrc_report ladrc_distributed ladrc_tuning ladrc_cluster)
ladrc_forbid_links(ladrc_compare ladrc_distributed ladrc_tuning ladrc_report)
