# Tests of the solve layer: append sources (relative to tests/) and the libraries they need.
list(APPEND NVH_TEST_SOURCES
  solve/modes_test.cpp
  solve/response_test.cpp
  solve/enforced_motion_test.cpp
  solve/viscous_test.cpp
  solve/lumped_modes_test.cpp
  solve/damped_modes_test.cpp
  solve/random_response_test.cpp
  solve/random_response_time_test.cpp
  solve/time_integration_test.cpp
  solve/lumped_time_model_test.cpp
  solve/modal_time_model_test.cpp
  solve/guyan_test.cpp
)
list(APPEND NVH_TEST_LIBS nvh_solve)
# The modal-basis cache; SharedModes comes from the analysis layer.
list(APPEND NVH_TEST_SOURCES solve/modal_cache_test.cpp)
list(APPEND NVH_TEST_LIBS nvh_analysis)
# Bogie validation (issue 3): loads the coarse bogie mesh and builds the FE model.
list(APPEND NVH_TEST_SOURCES solve/bogie_frf_test.cpp)
# Exact constraints (rigid links, spiders, oriented spring frames) through every solver; uses the
# model layer's builder and its dense second method (tests/model/model_test_support).
list(APPEND NVH_TEST_SOURCES solve/constraint_solve_test.cpp)
list(APPEND NVH_TEST_LIBS nvh_mesh nvh_model)
# CalculiX S6 reference eigenfrequencies of the shipped meshes (issue 3; tools/ccx/).
list(APPEND NVH_TEST_SOURCES solve/ccx_reference_test.cpp)
