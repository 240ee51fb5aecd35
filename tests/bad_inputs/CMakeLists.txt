# The bad-input corpus (issue 8): cases.txt lists malformed files for every loader with the
# message each must produce; bad_inputs_test runs the spotkick CLI on each.
add_executable(bad_inputs_test bad_inputs_test.cpp)
target_link_libraries(bad_inputs_test PRIVATE GTest::gtest_main)
add_dependencies(bad_inputs_test spotkick)
gtest_discover_tests(bad_inputs_test PROPERTIES LABELS bad_inputs DISCOVERY_TIMEOUT 30)
# The test list comes from cases.txt at discovery time: rebuild (and so rediscover) when it
# changes, or an edited corpus would run the old list.
set_property(SOURCE bad_inputs_test.cpp APPEND PROPERTY OBJECT_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/cases.txt)
