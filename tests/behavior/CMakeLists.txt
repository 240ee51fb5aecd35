add_executable(behavior_tests
  approach_planner_test.cpp
  automaton_test.cpp
  behavior_params_test.cpp
  keeper/ball_tracker_test.cpp
  keeper/keeper_behavior_test.cpp
  options_test.cpp
  penalty_behavior_test.cpp
  shot_planner_test.cpp
  symbolizer_test.cpp
  world_belief_test.cpp
)
target_link_libraries(behavior_tests PRIVATE spotkick::behavior GTest::gtest_main)
gtest_discover_tests(behavior_tests PROPERTIES LABELS unit)
