# spotkick_source_paths: the source tree's and the program's absolute paths, in one generated
# object (see source_paths.hpp for why not compile definitions).
set(SPOTKICK_SOURCE_ROOT ${PROJECT_SOURCE_DIR})
configure_file(source_paths.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/source_paths.configured.cpp.in @ONLY)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/source_paths.cpp
     INPUT ${CMAKE_CURRENT_BINARY_DIR}/source_paths.configured.cpp.in)
add_library(spotkick_source_paths STATIC ${CMAKE_CURRENT_BINARY_DIR}/source_paths.cpp)
target_include_directories(spotkick_source_paths PUBLIC ${PROJECT_SOURCE_DIR})
