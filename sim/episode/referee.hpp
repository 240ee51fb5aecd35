// The referee of a penalty trial (HL rules, simplified where noted): the ball is in play
// once it has moved in_play_m from its spot; `goal` when the ball's centre passes the goal
// line between the posts and under the bar and then the whole ball is over it; `save`
// when the keeper touched the ball and it did not go in; `miss` when it crosses the goal
// line elsewhere or stops short; `out` when it leaves over a touch line or the far goal
// line; `timeout` at the time limit. Pure logic over observations, so tests can drive it
// with scripted ball trajectories.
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
  std::optional<Eigen::Vector2d> keeper_xy;  ///< keeper (x, y); none without a keeper
};

/// What the referee records about the trial.
struct ShotRecord {
  std::optional<double> time_to_shot_s;  ///< when the ball came into play
  double shot_speed_mps = 0.0;
  std::optional<Eigen::Vector2d> crossing;        ///< (y, z) where the centre crossed the goal line
  std::optional<Eigen::Vector2d> keeper_at_shot;  ///< keeper (x, y) when the ball came into play
  bool keeper_touched = false;
};

class Referee {
 public:
  Referee(const Scenario& scenario, RefereeParams params = {});

  /// Folds in one observation; once decided, further observations change nothing.
  void observe(const BallObservation& obs);

  const std::optional<Outcome>& outcome() const { return outcome_; }
  const ShotRecord& record() const { return record_; }
  std::optional<double> decided_at() const { return decided_at_; }

 private:
  void decide(Outcome o, double t);

  double goal_x_, goal_half_width_, goal_height_, touch_y_, ball_r_, time_limit_;
  Eigen::Vector2d spot_;
  RefereeParams params_;
  std::optional<BallObservation> last_;
  double stopped_since_ = -1.0;
  bool crossed_inside_ = false;  // centre passed the line inside the goal mouth
  std::optional<Outcome> outcome_;
  std::optional<double> decided_at_;
  ShotRecord record_;
};

}  // namespace spotkick::sim
