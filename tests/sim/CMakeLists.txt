add_executable(sim_tests
  baseline_gate_test.cpp
  episode_test.cpp
  keeper_agent_test.cpp
  kick_world_test.cpp
  oracle_percepts_test.cpp
  penalty_layout_test.cpp
  referee_test.cpp
  render_egl_test.cpp
  render_gl_test.cpp
  scenario_test.cpp
  shot_map_test.cpp
  stats_test.cpp
  world_test.cpp
)
target_link_libraries(sim_tests PRIVATE spotkick::sim GTest::gtest_main)
gtest_discover_tests(sim_tests PROPERTIES LABELS unit)
