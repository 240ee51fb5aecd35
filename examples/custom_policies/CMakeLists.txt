# An out-of-tree consumer of an installed spotkick: registers its own kicker policy and runs
# episodes through the library.
#   cmake -S examples/custom_policies -B build/example -DCMAKE_PREFIX_PATH=<spotkick prefix>
#   cmake --build build/example && build/example/custom_policies [EPISODES]
cmake_minimum_required(VERSION 3.25)
project(custom_policies LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(spotkick 0.1 REQUIRED)
add_executable(custom_policies main.cpp)
target_link_libraries(custom_policies PRIVATE spotkick::spotkick)
