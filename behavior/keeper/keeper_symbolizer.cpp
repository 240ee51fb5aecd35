#include "behavior/keeper/keeper_symbolizer.hpp"

#include <cmath>
#include <string>

namespace spotkick::behavior {

KeeperSymbolizer::KeeperSymbolizer(const Automaton& automaton, KeeperParams params, FieldInfo field)
    : automaton_(automaton), params_(params), field_(field), index_(kLetters + 1, -1) {
  for (int k = 1; k <= kLetters; ++k) index_[k] = automaton.letter_index("k" + std::to_string(k));
  for (int k : {8, 6, 7, 5, 4, 3, 2, 1})
    if (index_[k] >= 0) priority_.push_back(index_[k]);
}

std::vector<bool> KeeperSymbolizer::conditions(const KeeperBelief& b, const KeeperInput& in) const {
  std::vector<bool> holds(kLetters + 1, false);
  holds[1] = b.seen_recently;
  holds[2] = !b.seen_recently;
  holds[3] = b.seen_recently && b.tracker.velocity().x() > params_.moving_mps;
  if (holds[3] && b.crossing && b.crossing->reaches) {
    const double on_target = field_.goal_half_width_m + params_.on_target_margin_m;
    const double dy = std::abs(b.crossing->y_m - b.pose.y);
    const double left_s = std::max(0.0, b.crossing->time_s - b.time_s);
    if (std::abs(b.crossing->y_m) <= on_target) {
      const double standing =
          params_.body_reach_m + params_.step_share * params_.side_speed_mps * left_s;
      holds[4] = dy <= standing;
      // Where the feet can slide (dive_speed_mps > 0) they go to put the middle of the
      // lying body on the crossing while it rolls; a body that falls where it stands takes
      // the roll, and reaches what it reaches.
      const double slide = std::abs(dy - 0.5 * (params_.dive_inner_m + params_.dive_cover_m));
      const double dive_s = params_.dive_speed_mps > 0.0
                                ? std::max(slide / params_.dive_speed_mps, params_.dive_tip_s)
                                : params_.dive_tip_s;
      // A dive cannot be steered once begun: early only on a confident prediction, else at
      // the last moment it still gets there.
      const bool confident = b.crossing->sd_y_m <= params_.dive_sd_max_m;
      const double last_frame = dive_s + params_.frame_period_s;
      holds[5] = !holds[4] &&
                 (confident ? left_s <= last_frame + params_.dive_margin_s : left_s <= dive_s);
    }
  }
  holds[6] = in.lying;
  holds[7] = !in.down;
  holds[8] = in.signal != RefereeSignal::none;
  return holds;
}

int KeeperSymbolizer::letter(int state, const KeeperBelief& b, const KeeperInput& in) const {
  const std::vector<bool> by_k = conditions(b, in);
  std::vector<bool> holds(automaton_.letters().size(), false);
  for (int k = 1; k <= kLetters; ++k)
    if (index_[k] >= 0) holds[index_[k]] = by_k[k];
  return automaton_.choose_letter(state, priority_, holds);
}

}  // namespace spotkick::behavior
