# Benchmarks (nvhreport-bench): above app, outside the product. They read meshes/ and tests/data/
# from the source tree (NVH_SOURCE_DIR, defined for these targets only) and may launch CalculiX;
# nvhreport itself reads nothing from the source tree. A static library so the tests can drive
# the render benchmark; main.cpp is thin.
add_library(nvh_bench STATIC
  compare_bench.cpp
  fe_bench.cpp
  nightly_bench.cpp
  render_bench.cpp
  structure_borne_noise_bench.cpp
)
target_link_libraries(nvh_bench PUBLIC nvh_app PRIVATE nvh_warnings)
target_compile_definitions(nvh_bench PRIVATE NVH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(nvhreport-bench main.cpp)
target_link_libraries(nvhreport-bench PRIVATE nvh_bench CLI11::CLI11 nvh_warnings)
set_target_properties(nvhreport-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_dependencies(nvhreport-bench nvh_resources)
