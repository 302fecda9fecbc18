add_library(nvh_core STATIC
  content_store.cpp  # on-disk cache of modal bases (and other derived data)
  error.cpp
  file_read.cpp
  hash.cpp  # XXH3 (libxxhash stays inside hash.cpp)
  paths.cpp
  png.cpp  # PNG codec for Image (libpng stays inside png.cpp)
  results.cpp
)
target_include_directories(nvh_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(nvh_core PRIVATE NVH_VERSION="${PROJECT_VERSION}")
target_link_libraries(nvh_core PRIVATE nvh_warnings PNG::PNG PkgConfig::XXHASH)
