// The penalty kicker: the automaton (top level, assets/behavior/*.yaml) fed one letter per
// tick by the symboliser, and one option (child machine) per top state.
#pragma once

#include <map>
#include <memory>
#include <vector>

#include "behavior/automaton.hpp"
#include "behavior/option.hpp"
#include "behavior/symbolizer.hpp"

namespace spotkick::behavior {

class PenaltyBehavior {
 public:
  /// AUTOMATON must outlive the behaviour. Each state runs the option its `option:` names
  /// (find_ball, approach_ball, adjust_direction, adjust_foot, shoot, done); a state without
  /// one runs the paper's option for its id (q0..q5). Throws InputError for any other.
  PenaltyBehavior(const Automaton& automaton, FieldInfo field, BehaviorParams params = {});

  /// One control tick.
  BehaviorOutput tick(const BehaviorInput& in);
  /// Aims at AIM_Y_M along the goal line from its mid point (+ toward the left post) instead
  /// of the shot planner's choice, from now on (a target already chosen moves there);
  /// empty: the planner chooses again at the next look at the goal.
  void set_aim(std::optional<double> aim_y_m);

  int state() const { return state_; }
  const WorldBelief& belief() const { return belief_; }

 private:
  const Automaton& automaton_;
  FieldInfo field_;
  BehaviorParams params_;
  Symbolizer symbolizer_;
  WorldBelief belief_;
  std::vector<std::unique_ptr<Option>> options_;  // indexed by automaton state
  int state_;
  bool started_ = false;
  bool looked_at_ball_ = true;  // the last tick's head request aimed at the ball
};

}  // namespace spotkick::behavior
