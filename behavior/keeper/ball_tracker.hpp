// The keeper's ball filter: a constant-velocity Kalman filter on the ground plane (field
// frame) whose prediction also applies the ball's known rolling deceleration along its
// velocity. Why this one: a rolling ball between touches moves on a straight line and slows
// at a nearly constant rate (the calibrated ball of the robot profiles), so a four-state
// linear filter with that deceleration as a known input predicts it well; the
// deceleration's Jacobian is left out of the covariance (a few percent of the velocity's
// own uncertainty over the second a shot takes).
// A kick is a jump in velocity no process noise covers: a measurement more than
// gate_sigma from the prediction is held back, and when the next one is also outside the
// gate but agrees with it (a ball speed up to max_speed_mps) the filter restarts from the
// two (position from the newer, velocity from their difference); a lone outlier (a false
// ball) is dropped.
// Percepts come with their capture time: update() first predicts to it, so the camera's
// latency is accounted for; crossing() predicts from the estimate to the goal line.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace spotkick::behavior {

struct BallTrackerParams {
  double decel_mps2 = 0.57;       ///< rolling deceleration the keeper expects
  double accel_noise_mps2 = 1.0;  ///< process noise: white acceleration, std-dev
  /// Sighting std-dev: 1 cm plus 1.5 % of the distance (the vision's median errors on a
  /// moving head or a JPEG frame are 0.9-1.2 % of the distance, docs/perception.md; rounded
  /// up for a ball in motion).
  double meas_sd_m = 0.01;
  double meas_sd_per_m = 0.015;
  double gate_sigma = 4.0;            ///< innovation gate, in standard deviations
  double max_speed_mps = 8.0;         ///< two gated sightings this far apart in time restart it
  double initial_speed_sd_mps = 0.5;  ///< velocity std-dev of a new track (the ball lies still)
};

/// Where and when the ball reaches the goal line x = LINE_X, with one-sigma uncertainties.
struct CrossingPrediction {
  bool reaches = false;  ///< false: the ball stops short of the line (or moves away)
  double y_m = 0.0;      ///< where it crosses (reaches) or where it stops (not)
  double time_s = 0.0;   ///< when it crosses, absolute (reaches only)
  double sd_y_m = 0.0;
  double sd_time_s = 0.0;
};

class BallTracker {
 public:
  explicit BallTracker(BallTrackerParams params = {}) : params_(params) {}

  /// A ball seen at Z (field frame) at capture time T_S, DISTANCE_M from the camera.
  /// Returns whether the sighting was used (false: held back or dropped by the gate).
  bool update(double t_s, const Eigen::Vector2d& z, double distance_m);
  /// The estimate moved forward to T_S (no measurement); nothing without a track.
  void predict_to(double t_s);

  bool tracking() const { return tracking_; }
  double last_update_s() const { return last_update_s_; }
  double time_s() const { return t_; }
  Eigen::Vector2d position() const { return x_.head<2>(); }
  Eigen::Vector2d velocity() const { return x_.tail<2>(); }
  const Eigen::Matrix4d& covariance() const { return p_; }
  /// The prediction from the current estimate; empty without a track.
  std::optional<CrossingPrediction> crossing(double line_x) const;
  /// How many times a kick (two agreeing gated sightings) restarted the track.
  int restarts() const { return restarts_; }

  /// The mean prediction from STATE (x, y, vx, vy) at time T_S with deceleration DECEL.
  static CrossingPrediction crossing_of(const Eigen::Vector4d& state, double t_s, double line_x,
                                        double decel_mps2);
  /// STATE moved DT seconds forward under deceleration DECEL along its velocity (the ball
  /// stops when its speed runs out).
  static Eigen::Vector4d propagate(const Eigen::Vector4d& state, double dt, double decel_mps2);

 private:
  void start(double t_s, const Eigen::Vector2d& z, const Eigen::Vector2d& v, double pos_sd,
             double vel_sd);
  BallTrackerParams params_;
  bool tracking_ = false;
  double t_ = 0.0, last_update_s_ = 0.0;
  Eigen::Vector4d x_ = Eigen::Vector4d::Zero();
  Eigen::Matrix4d p_ = Eigen::Matrix4d::Identity();
  struct Held {
    double t_s;
    Eigen::Vector2d z;
    double distance_m;
  };
  std::optional<Held> held_;  // a gated sighting waiting for a second one
  int restarts_ = 0;
};

}  // namespace spotkick::behavior
