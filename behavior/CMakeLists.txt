# behavior: the automaton engine, symboliser, planners and options. Uses vision percepts
# and robot motion requests; knows nothing of Bullet or GL.
add_library(spotkick_behavior
  approach_planner.cpp
  automaton.cpp
  behavior_params.cpp
  keeper/ball_tracker.cpp
  keeper/keeper_behavior.cpp
  keeper/keeper_belief.cpp
  keeper/keeper_option.cpp
  keeper/keeper_params.cpp
  keeper/keeper_symbolizer.cpp
  keeper/options/dive.cpp
  keeper/options/position.cpp
  keeper/options/recover.cpp
  keeper/options/track.cpp
  option.cpp
  options/adjust_direction.cpp
  options/adjust_foot.cpp
  options/approach_ball.cpp
  options/find_ball.cpp
  options/shoot.cpp
  penalty_behavior.cpp
  shot_planner.cpp
  symbolizer.cpp
  world_belief.cpp
)
add_library(spotkick::behavior ALIAS spotkick_behavior)
target_link_libraries(spotkick_behavior PUBLIC spotkick::vision spotkick::robot spotkick::common)
