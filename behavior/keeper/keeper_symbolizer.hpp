// Turns the keeper's belief into one letter of its automaton (assets/behavior/keeper.yaml)
// per camera tick. Letters:
//   k1 ball seen (the filter used a sighting within lost_s)      k2 ball lost
//   k3 ball moving toward the goal faster than moving_mps
//   k4 the predicted crossing is on target and within standing reach: the body's reach plus
//      step_share of what side-stepping covers in the time left
//   k5 on target, outside standing reach, and the ball arrives within the time a dive takes
//      to get there (the tip-over; where the feet can slide, the slide that puts the falling
//      body's middle on the crossing if longer) plus one frame period (it decides once a frame)
//      plus dive_margin_s when the crossing's sd is at most dive_sd_max_m, else within the
//      dive's time alone (the last moment): dive now
//   k6 the dive is over (lying)      k7 standing again      k8 the referee decided the play
// The letter emitted is the first, in the order k8 k6 k7 k5 k4 k3 k2 k1, that has a
// transition from the current state, else the first that holds (the kicker's rule).
#pragma once

#include <vector>

#include "behavior/automaton.hpp"
#include "behavior/keeper/keeper_belief.hpp"

namespace spotkick::behavior {

class KeeperSymbolizer {
 public:
  KeeperSymbolizer(const Automaton& automaton, KeeperParams params, FieldInfo field);

  /// Which letters hold now, indexed k1..k8 (entry 0 unused).
  std::vector<bool> conditions(const KeeperBelief& belief, const KeeperInput& in) const;
  /// The letter (automaton index) for this tick in STATE; -1 when none holds.
  int letter(int state, const KeeperBelief& belief, const KeeperInput& in) const;

  /// How many letters it knows (k1..kN).
  static constexpr int kLetters = 8;

 private:
  const Automaton& automaton_;
  KeeperParams params_;
  FieldInfo field_;
  std::vector<int> index_;     // automaton letter index of k1..k8 (-1: not in the table)
  std::vector<int> priority_;  // letter indices in the order k8 k6 k7 k5 k4 k3 k2 k1
};

}  // namespace spotkick::behavior
