cmake_minimum_required(VERSION 3.25)
project(spotkick VERSION 0.1.0 LANGUAGES CXX)

# Tests and benchmarks are on only when spotkick is the top-level project (not when a parent
# project adds it with add_subdirectory or FetchContent).
option(SPOTKICK_WERROR "Treat warnings as errors" OFF)
option(SPOTKICK_SANITIZE "Build with AddressSanitizer + UBSan" OFF)
option(SPOTKICK_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(SPOTKICK_BUILD_BENCH "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(SPOTKICK_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; see scripts/fuzz.sh)" OFF)
option(SPOTKICK_PYTHON "Build the Python module (python/; pybind11 and numpy)" ${PROJECT_IS_TOP_LEVEL})

# A compiler cache when one is installed (scripts/setup.sh installs ccache). Paths under the
# tree are rewritten relative to it and the working directory is not hashed, so a fresh
# clone of the same commit (what CI builds) is served from the cache; objects are the same
# bytes either way. -DSPOTKICK_CCACHE=OFF compiles without it.
option(SPOTKICK_CCACHE "Compile through ccache when it is installed" ON)
find_program(SPOTKICK_CCACHE_PROGRAM ccache)
if(SPOTKICK_CCACHE AND SPOTKICK_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
      CCACHE_NOHASHDIR=true ${SPOTKICK_CCACHE_PROGRAM})
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Position-independent code everywhere: the Python module is a shared object that links the
# same static libraries. gcc then assumes exported functions may be interposed and stops
# inlining them; -fno-semantic-interposition gives that back (clang does so by default).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-fno-semantic-interposition)
endif()
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Determinism: no fused multiply-add contraction, so results do not depend on
# what the compiler decides to fuse (Box2D does the same).
add_compile_options(-ffp-contract=off -Wall -Wextra -Wpedantic)
if(SPOTKICK_WERROR)
  add_compile_options(-Werror)
endif()
if(SPOTKICK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
  if(SPOTKICK_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # Coverage hooks in every object, so the same libraries serve the unit tests (the
    # sanitizer runtime has no-op hooks) and guide the libFuzzer targets in fuzz/.
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
endif()

include(GNUInstallDirs)  # before the modules: their install interfaces name these folders
find_package(PkgConfig REQUIRED)
# Debian's BulletConfig.cmake is broken; pkg-config is not.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(GLES REQUIRED IMPORTED_TARGET glesv2)
pkg_check_modules(CRYPTO REQUIRED IMPORTED_TARGET libcrypto)  # SHA-256 of input files
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)   # image files without OpenCV imgcodecs (common/image_io.cpp)
find_package(JPEG REQUIRED)

# Modules; the dependency direction is common -> vision, robot -> behavior -> sim -> app
# (sim/CMakeLists.txt splits sim into render, world, analysis, episode and batch),
# enforced by each module's target_link_libraries.
add_subdirectory(common)
add_subdirectory(vision)
add_subdirectory(robot)
add_subdirectory(behavior)
add_subdirectory(sim)
add_subdirectory(app)
if(SPOTKICK_BUILD_TESTS OR SPOTKICK_BUILD_BENCH OR SPOTKICK_FUZZ)
  add_subdirectory(tests/support)  # the tree's paths for tests, benchmarks and fuzzers
endif()

# ---- The installable library: `cmake --install` puts headers under include/spotkick/, the
# static libraries, the assets under share/spotkick/assets, the program, and the CMake
# package (find_package(spotkick) gives spotkick::spotkick and one target per module).
include(CMakePackageConfigHelpers)
add_library(spotkick_all INTERFACE)
target_link_libraries(spotkick_all INTERFACE spotkick_sim)
target_include_directories(spotkick_all INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(spotkick_all PROPERTIES EXPORT_NAME spotkick)
add_library(spotkick::spotkick ALIAS spotkick_all)
set(spotkick_libraries common vision robot behavior render camera world analysis episode batch match sim)
foreach(module ${spotkick_libraries})
  set_target_properties(spotkick_${module} PROPERTIES EXPORT_NAME ${module})
  list(APPEND spotkick_library_targets spotkick_${module})
endforeach()
foreach(folder common vision robot behavior sim)
  install(DIRECTORY ${folder}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/spotkick/${folder}
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(TARGETS ${spotkick_library_targets} spotkick_all
        EXPORT spotkickTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS spotkick RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS spotkick_video LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/spotkick)
install(FILES include/spotkick/spotkick.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/spotkick)
install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/spotkick/assets)
install(EXPORT spotkickTargets NAMESPACE spotkick:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/spotkick)
configure_package_config_file(cmake/spotkickConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/spotkickConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/spotkick)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/spotkickConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/spotkickConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/spotkickConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/spotkick)

if(SPOTKICK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(SPOTKICK_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(SPOTKICK_FUZZ)
  add_subdirectory(fuzz)
endif()
if(SPOTKICK_PYTHON)
  add_subdirectory(python)
endif()
