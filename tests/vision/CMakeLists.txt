add_executable(vision_tests
  calibrate_test.cpp
  camera_model_test.cpp
  color_cube_cache_test.cpp
  color_cube_test.cpp
  color_spec_test.cpp
  color_table_test.cpp
  hsi_test.cpp
  percepts_test.cpp
  pipeline_test.cpp
  rendered_frames_test.cpp
  seed_fill_test.cpp
)
target_link_libraries(vision_tests PRIVATE spotkick::vision GTest::gtest_main opencv_imgproc
  opencv_calib3d
  opencv_imgcodecs nlohmann_json::nlohmann_json)
gtest_discover_tests(vision_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
