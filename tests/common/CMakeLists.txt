add_executable(common_tests
  angles_test.cpp
  image_io_test.cpp
  outcome_test.cpp
  rng_test.cpp
  sha256_test.cpp
  yaml_reader_test.cpp
)
target_link_libraries(common_tests PRIVATE spotkick::common GTest::gtest_main opencv_core
                      opencv_imgproc opencv_imgcodecs)  # OpenCV: the reference codec
gtest_discover_tests(common_tests PROPERTIES LABELS unit)
