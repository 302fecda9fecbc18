add_library(nvh_core STATIC
  error.cpp
  file_read.cpp
  paths.cpp
  png.cpp  # PNG codec for Image (libpng stays inside png.cpp)
  results.cpp
)
target_include_directories(nvh_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(nvh_core PRIVATE NVH_VERSION="${PROJECT_VERSION}")
target_link_libraries(nvh_core PRIVATE nvh_warnings PNG::PNG)
