# privmap::foundation — what every layer shares and nothing robot- or privacy-specific: one-line
# input errors, content hashes, checked binary files, YAML with located errors, atomic files
# and output folders, number formatting and number lists, statistics, progress callbacks, thread limits.
privmap_add_library(foundation
  src/input_error.cpp
  src/content_hash.cpp
  src/binary_io.cpp
  src/yaml_input.cpp
  src/utf8_text.cpp
  src/number_range.cpp
  src/atomic_file.cpp
  src/output_folder.cpp
  src/statistics.cpp
  src/setting_check.cpp
  src/folder_lock.cpp
  src/output_path.cpp
  src/number_list.cpp
)
# xxHash (libxxhash-dev) lives in /usr/include and has no CMake config.
find_path(PRIVMAP_XXHASH_INCLUDE_DIR xxhash.h REQUIRED)
find_library(PRIVMAP_XXHASH_LIBRARY xxhash REQUIRED)
target_link_libraries(privmap_foundation
  PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json TBB::tbb
  PRIVATE privmap::xxhash)  # cmake/privmap_dependencies.cmake
