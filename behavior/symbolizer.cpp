#include "behavior/symbolizer.hpp"
#include "common/angles.hpp"

#include <cmath>

#include "behavior/approach_planner.hpp"

namespace spotkick::behavior {

Symbolizer::Symbolizer(const Automaton& automaton, BehaviorParams params)
    : automaton_(automaton), params_(params) {
  for (int i = 1; i <= 7; ++i) w_[i] = automaton.letter_index("w" + std::to_string(i));
  for (int i : {6, 7, 2, 5, 4, 3, 1})
    if (w_[i] >= 0) priority_.push_back(w_[i]);
}

std::vector<bool> Symbolizer::conditions(const WorldBelief& b, const BehaviorInput& in) {
  std::vector<bool> holds(automaton_.letters().size(), false);
  const auto set = [&](int w, bool v) {
    if (w_[w] >= 0) holds[w_[w]] = v;
  };
  set(6, in.signal == RefereeSignal::goal);
  set(7, in.signal == RefereeSignal::no_goal);
  const bool lost = !b.ball || b.frames_since_ball >= params_.lost_frames;
  set(2, lost);
  if (lost) {
    near_ = false;
    return holds;
  }
  const Eigen::Vector2d rel = b.to_robot(*b.ball);
  const double d = rel.norm();
  near_ = near_ ? d < params_.near_exit_m : d < params_.near_m;
  set(1, !near_);
  set(3, near_);

  // The shooting line from the ball to the target. A target on the ball gives no line: then
  // there is nothing to align with, so w4 (aligned) cannot hold.
  const Eigen::Vector2d to_target = b.target - *b.ball;
  const bool has_line = to_target.norm() > 1e-3;
  const Eigen::Vector2d u =
      has_line ? Eigen::Vector2d(to_target / to_target.norm()) : Eigen::Vector2d(1.0, 0.0);
  const double line_yaw = std::atan2(u.y(), u.x());
  const double yaw_err = std::abs(wrap_angle(b.robot.yaw - line_yaw));
  const Eigen::Vector2d from_ball = Eigen::Vector2d(b.robot.x, b.robot.y) - *b.ball;
  const double offset = std::abs(from_ball.dot(Eigen::Vector2d(-u.y(), u.x())));
  const bool behind = from_ball.dot(u) < 0;
  set(4, has_line && b.target_chosen && near_ && behind && yaw_err < params_.aligned_rad &&
             offset < params_.aligned_offset_m);

  const double foot_y = b.foot == robot::Foot::left ? params_.foot_y_m : -params_.foot_y_m;
  const robot::KickZone& zone = params_.kick_zone;
  const bool at_spot = std::abs(rel.x() - params_.kick_spot_x_m) < zone.tol_x_m &&
                       std::abs(rel.y() - foot_y) < zone.tol_y_m && yaw_err < zone.tol_yaw_rad;
  const bool stopped = in.velocity.head<2>().norm() < 0.01 && std::abs(in.velocity.z()) < 0.05;
  set(5, at_spot && stopped && !in.kicking);
  return holds;
}

int Symbolizer::letter(int state, const WorldBelief& belief, const BehaviorInput& in) {
  return automaton_.choose_letter(state, priority_, conditions(belief, in));
}

}  // namespace spotkick::behavior
