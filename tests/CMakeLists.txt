# One test executable per module (tests mirror sources file for file inside it); ctest
# sees every GoogleTest case through gtest_discover_tests.
include(GoogleTest)

# Tests find assets, testdata and the program through tests/support/source_paths.hpp.
link_libraries(spotkick_source_paths)

add_subdirectory(common)
add_subdirectory(vision)
add_subdirectory(robot)
add_subdirectory(behavior)
add_subdirectory(sim)
add_subdirectory(integration)
add_subdirectory(bad_inputs)
