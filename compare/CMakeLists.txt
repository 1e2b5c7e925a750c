# Optimisers against each other on one problem: the peers `compare` and `optimize` offer
# (pagmo2's when it was found), the statistics over seeds and the convergence plot's axis.
ladrc_library(compare
  SOURCES
  bench_optimizers.cpp
  optimizer_comparison.cpp
  convergence_axis.cpp
  LINKS ladrc::optimizer ladrc::config)
if(TARGET ladrc::optimizer_pagmo)
  target_link_libraries(ladrc_compare PRIVATE ladrc::optimizer_pagmo)
endif()
