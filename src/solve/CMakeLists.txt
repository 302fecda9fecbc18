# Solvers: eigenmodes (Spectra + CHOLMOD), direct (UMFPACK) and reduced harmonic response.
# Third-party solver types stay in the .cpp files; Eigen is the public vocabulary.
add_library(nvh_solve STATIC
  dof_partition.cpp
  sparse_factor.cpp
  modes.cpp
  modes_finish.cpp
  modal_cache.cpp  # modes kept between runs (core/content_store.h)
  frequency_response.cpp
  direct_response.cpp
  reduced_basis.cpp
  reduced_model.cpp
  enforced_motion.cpp
  lumped_modes.cpp
  damped_modes.cpp
  random_response.cpp
  lumped_time_model.cpp
  time_integration.cpp
  modal_time_model.cpp
  guyan.cpp
)
target_link_libraries(nvh_solve
  PUBLIC nvh_core nvh_model Eigen3::Eigen
  PRIVATE nvh_warnings SuiteSparse::CHOLMOD SuiteSparse::UMFPACK Spectra::Spectra BLAS::BLAS)
nvh_precompile(nvh_solve)
