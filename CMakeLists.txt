cmake_minimum_required(VERSION 3.25)
project(spotkick VERSION 0.1.0 LANGUAGES CXX)

# Options only matter when spotkick is the top-level project.
option(SPOTKICK_WERROR "Treat warnings as errors" OFF)
option(SPOTKICK_SANITIZE "Build with AddressSanitizer + UBSan" OFF)
option(SPOTKICK_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SPOTKICK_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(SPOTKICK_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; see scripts/fuzz.sh)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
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

# Modules; the dependency direction is common -> vision, robot -> behavior -> sim -> app,
# enforced by each module's target_link_libraries.
add_subdirectory(common)
add_subdirectory(vision)
add_subdirectory(robot)
add_subdirectory(behavior)
add_subdirectory(sim)
add_subdirectory(app)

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
