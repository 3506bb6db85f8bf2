add_library(trestle_solvers SHARED cholmod_factor.cpp equation_subset.cpp excited_equations.cpp generalized_alpha.cpp modal_solver.cpp sparse_system.cpp
  response_guard.cpp static_solver.cpp transient.cpp)
add_library(trestle::solvers ALIAS trestle_solvers)
target_link_libraries(trestle_solvers PUBLIC trestle::core PRIVATE CHOLMOD::CHOLMOD Spectra::Spectra trestle_warnings)
