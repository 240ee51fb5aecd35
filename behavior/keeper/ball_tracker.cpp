#include "behavior/keeper/ball_tracker.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace spotkick::behavior {

Eigen::Vector4d BallTracker::propagate(const Eigen::Vector4d& s, double dt, double decel) {
  const Eigen::Vector2d p = s.head<2>(), v = s.tail<2>();
  const double speed = v.norm();
  Eigen::Vector4d out;
  if (speed <= 0.0 || decel <= 0.0) {
    out << p + v * dt, v;
    return out;
  }
  const Eigen::Vector2d u = v / speed;
  const double stop_s = speed / decel;
  if (dt >= stop_s) {  // rolls out within DT
    out << p + u * (0.5 * speed * stop_s), Eigen::Vector2d::Zero();
    return out;
  }
  out << p + v * dt - 0.5 * decel * dt * dt * u, v - decel * dt * u;
  return out;
}

CrossingPrediction BallTracker::crossing_of(const Eigen::Vector4d& s, double t_s, double line_x,
                                            double decel) {
  CrossingPrediction c;
  const Eigen::Vector2d p = s.head<2>(), v = s.tail<2>();
  const double speed = v.norm();
  const double ahead = line_x - p.x();
  if (speed < 1e-6 || v.x() <= 0.0 || ahead <= 0.0) {
    // Still, moving away or past the line: where it comes to rest.
    c.y_m = propagate(s, 1e3, decel).y();
    c.reaches = ahead <= 0.0;
    c.time_s = t_s;
    return c;
  }
  const Eigen::Vector2d u = v / speed;
  const double path = ahead / u.x();  // distance along the path to the line
  const double y = p.y() + u.y() * path;
  if (decel <= 0.0) {
    c = {true, y, t_s + path / speed, 0.0, 0.0};
    return c;
  }
  const double disc = speed * speed - 2.0 * decel * path;
  if (disc < 0.0) {  // stops short
    c.y_m = p.y() + u.y() * speed * speed / (2.0 * decel);
    return c;
  }
  c = {true, y, t_s + (speed - std::sqrt(disc)) / decel, 0.0, 0.0};
  return c;
}

void BallTracker::start(double t_s, const Eigen::Vector2d& z, const Eigen::Vector2d& v,
                        double pos_sd, double vel_sd) {
  tracking_ = true;
  t_ = last_update_s_ = t_s;
  x_ << z, v;
  p_.setZero();
  p_.diagonal() << pos_sd * pos_sd, pos_sd * pos_sd, vel_sd * vel_sd, vel_sd * vel_sd;
  held_.reset();
}

void BallTracker::predict_to(double t_s) {
  if (!tracking_ || t_s <= t_) return;
  const double dt = t_s - t_;
  x_ = propagate(x_, dt, params_.decel_mps2);
  Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
  f(0, 2) = f(1, 3) = dt;
  const double q = params_.accel_noise_mps2 * params_.accel_noise_mps2;
  Eigen::Matrix4d noise = Eigen::Matrix4d::Zero();
  for (int i = 0; i < 2; ++i) {
    noise(i, i) = q * std::pow(dt, 4) / 4.0;
    noise(i, i + 2) = noise(i + 2, i) = q * std::pow(dt, 3) / 2.0;
    noise(i + 2, i + 2) = q * dt * dt;
  }
  p_ = f * p_ * f.transpose() + noise;
  t_ = t_s;
}

bool BallTracker::update(double t_s, const Eigen::Vector2d& z, double distance_m) {
  const double sd = params_.meas_sd_m + params_.meas_sd_per_m * distance_m;
  if (!tracking_) {
    start(t_s, z, Eigen::Vector2d::Zero(), sd, params_.initial_speed_sd_mps);
    return true;
  }
  predict_to(t_s);
  const Eigen::Vector2d innovation = z - x_.head<2>();
  const Eigen::Matrix2d s = p_.topLeftCorner<2, 2>() + Eigen::Matrix2d::Identity() * sd * sd;
  const double nis = innovation.dot(s.ldlt().solve(innovation));
  if (nis > params_.gate_sigma * params_.gate_sigma) {
    // Outside the gate: a kick when the next gated sighting agrees with this one.
    if (held_ && t_s > held_->t_s &&
        (z - held_->z).norm() <= params_.max_speed_mps * (t_s - held_->t_s)) {
      const Eigen::Vector2d v = (z - held_->z) / (t_s - held_->t_s);
      const double held_sd = params_.meas_sd_m + params_.meas_sd_per_m * held_->distance_m;
      const double vel_sd = std::hypot(sd, held_sd) / (t_s - held_->t_s);
      start(t_s, z, v, sd, vel_sd);
      ++restarts_;
      return true;
    }
    held_ = Held{t_s, z, distance_m};
    return false;
  }
  held_.reset();
  Eigen::Matrix<double, 4, 2> h_t = Eigen::Matrix<double, 4, 2>::Zero();
  h_t.topLeftCorner<2, 2>().setIdentity();
  const Eigen::Matrix<double, 4, 2> gain = p_ * h_t * s.inverse();
  x_ += gain * innovation;
  p_ = (Eigen::Matrix4d::Identity() - gain * h_t.transpose()) * p_;
  p_ = 0.5 * (p_ + p_.transpose());
  last_update_s_ = t_s;
  return true;
}

std::optional<CrossingPrediction> BallTracker::crossing(double line_x) const {
  if (!tracking_) return std::nullopt;
  CrossingPrediction c = crossing_of(x_, t_, line_x, params_.decel_mps2);
  if (!c.reaches) return c;
  // First-order uncertainty: the prediction's Jacobian by central differences on the state.
  Eigen::Matrix<double, 2, 4> j;
  for (int i = 0; i < 4; ++i) {
    const double h = 1e-4;
    Eigen::Vector4d plus = x_, minus = x_;
    plus(i) += h;
    minus(i) -= h;
    const CrossingPrediction a = crossing_of(plus, t_, line_x, params_.decel_mps2);
    const CrossingPrediction b = crossing_of(minus, t_, line_x, params_.decel_mps2);
    j(0, i) = (a.y_m - b.y_m) / (2 * h);
    j(1, i) = (a.time_s - b.time_s) / (2 * h);
  }
  const Eigen::Matrix2d cov = j * p_ * j.transpose();
  c.sd_y_m = std::sqrt(std::max(0.0, cov(0, 0)));
  c.sd_time_s = std::sqrt(std::max(0.0, cov(1, 1)));
  return c;
}

}  // namespace spotkick::behavior
