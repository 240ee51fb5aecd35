// Turns the belief and the referee's signal into one letter of the automaton per tick.
//
// Letters (thresholds in BehaviorParams): w1 ball seen, far; w2 ball lost for lost_frames;
// w3 ball nearer than near_m (hysteresis: until near_exit_m); w4 the target has been chosen
// (q2 looked at the goal) and the robot is near, behind the ball on the target line,
// heading within aligned_rad; w5 ball at the chosen foot's kick spot and
// the robot stopped; w6 / w7 the referee's goal / no-goal after the kick.
// Several letters can hold at once; the one emitted is the first, in the priority order
// w6 w7 w2 w5 w4 w3 w1, that has a transition from the current state, else the first that
// holds (which then leaves the state unchanged).
#pragma once

#include <string>
#include <vector>

#include "behavior/automaton.hpp"
#include "behavior/world_belief.hpp"

namespace spotkick::behavior {

class Symbolizer {
 public:
  Symbolizer(const Automaton& automaton, BehaviorParams params);

  /// Which letters hold now (indexed like the automaton's letters; updates hysteresis).
  std::vector<bool> conditions(const WorldBelief& belief, const BehaviorInput& in);
  /// The letter for this tick in STATE; -1 when no letter holds.
  int letter(int state, const WorldBelief& belief, const BehaviorInput& in);

 private:
  const Automaton& automaton_;
  BehaviorParams params_;
  bool near_ = false;          // hysteresis of w3
  std::vector<int> priority_;  // letter indices, highest first (absent letters skipped)
  int w_[8] = {-1, -1, -1, -1, -1, -1, -1, -1};  // index of w1..w7 (w_[1]..w_[7])
};

}  // namespace spotkick::behavior
