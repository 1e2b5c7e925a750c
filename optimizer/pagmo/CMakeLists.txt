# The pagmo2 peer optimisers (pagmo:pso, pagmo:pso_gen, pagmo:cmaes, pagmo:sade,
# pagmo:de1220). Its own library so that ladrc::optimizer never depends on pagmo2: only the
# app (compare, optimize) and the tests link it, and only when CMake found pagmo2.
add_library(ladrc_optimizer_pagmo STATIC pagmo_adapter.cpp)
add_library(ladrc::optimizer_pagmo ALIAS ladrc_optimizer_pagmo)
target_link_libraries(ladrc_optimizer_pagmo PUBLIC ladrc::optimizer PRIVATE Pagmo::pagmo)
# Whoever links the adapter may use it: the app's dispatch and the tests test for this.
target_compile_definitions(ladrc_optimizer_pagmo PUBLIC LADRC_HAVE_PAGMO=1)
ladrc_target_defaults(ladrc_optimizer_pagmo)
