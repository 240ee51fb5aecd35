# version.cpp is regenerated at every build (only rewritten when `git describe` changes).
set(SPOTKICK_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(spotkick_version_file
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${SPOTKICK_VERSION_CPP} -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${SPOTKICK_VERSION_CPP}
  COMMENT "git describe -> version.cpp")

add_library(spotkick_common
  error.cpp
  image_io.cpp
  input_file.cpp
  outcome.cpp
  rng.cpp
  sha256.cpp
  yaml_reader.cpp
  ${SPOTKICK_VERSION_CPP}
)
add_dependencies(spotkick_common spotkick_version_file)
add_library(spotkick::common ALIAS spotkick_common)
target_include_directories(spotkick_common PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/spotkick>)
target_link_libraries(spotkick_common PUBLIC yaml-cpp PRIVATE PkgConfig::CRYPTO PNG::PNG JPEG::JPEG)
