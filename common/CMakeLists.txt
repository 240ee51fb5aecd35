add_library(spotkick_common
  error.cpp
  rng.cpp
  yaml_reader.cpp
)
add_library(spotkick::common ALIAS spotkick_common)
target_include_directories(spotkick_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spotkick_common PUBLIC yaml-cpp)
