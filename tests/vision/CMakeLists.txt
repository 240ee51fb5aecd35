add_executable(vision_tests
  camera_model_test.cpp
)
target_link_libraries(vision_tests PRIVATE spotkick::vision GTest::gtest_main)
gtest_discover_tests(vision_tests PROPERTIES LABELS unit)
