# End-to-end tests: the spotkick program run as a user runs it.
add_executable(integration_tests
  cli_test.cpp
  batch_test.cpp
  episode_test.cpp
  golden_test.cpp
  hostile_input_test.cpp
  keeper_agent_test.cpp
  match_test.cpp
  perception_test.cpp
  provenance_test.cpp
)
target_link_libraries(integration_tests PRIVATE spotkick::sim GTest::gtest_main nlohmann_json::nlohmann_json
                      opencv_core opencv_imgcodecs Eigen3::Eigen)
target_include_directories(integration_tests PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(integration_tests spotkick)
gtest_discover_tests(integration_tests PROPERTIES LABELS integration DISCOVERY_TIMEOUT 30)

# The statistics gate over the shipped scenarios (bounds in assets/expectations.yaml).
add_test(NAME stats_gate
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/stats_gate.sh $<TARGET_FILE:spotkick>
                 60 ${CMAKE_BINARY_DIR}/stats-gate)
set_tests_properties(stats_gate PROPERTIES LABELS stats TIMEOUT 2400 RUN_SERIAL TRUE)
