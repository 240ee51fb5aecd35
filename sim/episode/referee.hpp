// The referee of a penalty trial, by the rules the Humanoid League's simulation referee
// tests for a penalty shoot-out: the ball is in play once it has moved in_play_m from its
// spot; the kicker may touch it twice or more as long as it is outside the goal area; the
// trial ends with `goal` when the ball's centre passes the goal line between the posts and
// under the bar and then the whole ball is over it; `miss` when it crosses the goal line
// elsewhere or stops entirely inside the goal area; `out` when it leaves over a touch line
// or the far goal line; `timeout` at the time limit (60 s). `save` instead of miss or out
// when the keeper touched the ball. A ball that lies still outside the goal area stays in
// play (ball_dead(): the kicker is told the shot failed and may play it again); the trial
// ends there as a miss only once the kicker has ended its play (a final state: nothing can
// change any more, a bench shortcut instead of waiting for the 60 s). `referee: {one_touch:
// true}` keeps the first version's rule: any ball at rest ends the trial.
// Recorded on the way: the kicker's touches (contacts kTouchGapS apart) and a keeper that
// leaves its line (more than kKeeperOffLineM forward of where it stood) before the ball is
// in play: `keeper_penalty`, recorded, not enforced.
// Pure logic over observations, so tests can drive it with scripted ball trajectories.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "common/outcome.hpp"
#include "sim/episode/scenario.hpp"

namespace spotkick::sim {

using spotkick::Outcome;  // common/outcome.hpp
using spotkick::to_string;

/// The ball is in play once it has moved this far from its spot (HL laws: "kicked and
/// clearly moves"); the referee and every keeper policy that waits for the kick use it.
inline constexpr double kBallInPlayM = 0.05;
inline bool ball_in_play(const Eigen::Vector2d& ball_xy, const Eigen::Vector2d& spot) {
  return (ball_xy - spot).norm() > kBallInPlayM;
}

/// Kicker-ball contacts closer than this in time are one touch (a kick's contact spans a
/// few physics steps and can bounce).
inline constexpr double kTouchGapS = 0.2;
/// A keeper further forward of its starting line than this before the ball is in play has
/// left its line (a KidSize foot is about 0.1 m long).
inline constexpr double kKeeperOffLineM = 0.10;

struct RefereeParams {
  double in_play_m = kBallInPlayM;   ///< ball displacement that puts it in play
  double stop_speed_mps = 0.03;      ///< below this the ball counts as stopped...
  double stop_time_s = 1.0;          ///< ...for this long
  double shot_speed_window_s = 0.3;  ///< shot speed = peak speed in this window after in play
};

/// One physics step's worth of what the referee sees.
struct BallObservation {
  double time_s = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  bool keeper_contact = false;               ///< ball touched the keeper during the step
  bool kicker_contact = false;               ///< ball touched the kicker during the step
  bool kicker_finished = false;              ///< the kicker has ended its play
  std::optional<Eigen::Vector2d> keeper_xy;  ///< keeper (x, y); none without a keeper
};

/// What the referee records about the trial.
struct ShotRecord {
  std::optional<double> time_to_shot_s;  ///< when the ball came into play
  double shot_speed_mps = 0.0;
  std::optional<Eigen::Vector2d> crossing;        ///< (y, z) where the centre crossed the goal line
  std::optional<Eigen::Vector2d> keeper_at_shot;  ///< keeper (x, y) when the ball came into play
  bool keeper_touched = false;
  int touches = 0;              ///< the kicker's touches of the ball
  bool keeper_penalty = false;  ///< the keeper left its line before the ball was in play
};

class Referee {
 public:
  Referee(const Scenario& scenario, RefereeParams params = {});

  /// Folds in one observation; once decided, further observations change nothing.
  void observe(const BallObservation& obs);

  const std::optional<Outcome>& outcome() const { return outcome_; }
  const ShotRecord& record() const { return record_; }
  std::optional<double> decided_at() const { return decided_at_; }
  /// The ball lies still outside the goal area, in play, the trial undecided: the shot
  /// failed and the kicker may play it again.
  bool ball_dead() const { return !outcome_ && dead_; }

 private:
  void decide(Outcome o, double t);

  // Whether the whole ball at P is inside the goal area.
  bool in_goal_area(const Eigen::Vector3d& p) const;

  double goal_x_, goal_half_width_, goal_height_, touch_y_, ball_r_, time_limit_;
  double area_depth_, area_half_width_;
  bool one_touch_;
  Eigen::Vector2d spot_;
  RefereeParams params_;
  std::optional<BallObservation> last_;
  double stopped_since_ = -1.0;
  bool crossed_inside_ = false;  // centre passed the line inside the goal mouth
  bool dead_ = false;            // at rest for stop_time_s
  double last_kicker_contact_ = -1e9;
  std::optional<double> keeper_line_x_;  // where the keeper stood at the first observation
  std::optional<Outcome> outcome_;
  std::optional<double> decided_at_;
  ShotRecord record_;
};

}  // namespace spotkick::sim
