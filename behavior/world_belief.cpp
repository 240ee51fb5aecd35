#include "behavior/world_belief.hpp"

#include <algorithm>
#include <cmath>

namespace spotkick::behavior {

void WorldBelief::configure(const BeliefParams& p) {
  keeper_window_s = p.keeper_window_s;
  keeper_velocity_window_s = p.keeper_velocity_window_s;
  keeper_lead_s = p.keeper_lead_s;
  ball_jump_m = p.ball_jump_m;
  lost_ball_jump_m = p.lost_ball_jump_m;
  post_match_m = p.post_match_m;
}

void WorldBelief::update(const BehaviorInput& in, bool head_on_ball) {
  robot = in.odometry;
  // While the head looks elsewhere (at the goal), a "ball" far from the believed one is a
  // false detection (camera noise on the far field), not the ball having jumped; once the
  // ball is lost the believed one is stale (bumped by a fall), and the search takes a
  // sighting from farther away.
  const double jump_m = frames_since_ball >= lost_frames ? lost_ball_jump_m : ball_jump_m;
  const bool plausible =
      head_on_ball || !ball || (to_field(in.percepts.ball.position_m) - *ball).norm() < jump_m;
  if (in.percepts.ball.status == vision::SeenStatus::seen && plausible) {
    ball = to_field(in.percepts.ball.position_m);
    frames_since_ball = 0;
  } else if (head_on_ball && frames_since_ball < (1 << 20)) {
    ++frames_since_ball;
  }
  if (in.percepts.keeper.status == vision::SeenStatus::seen) {
    keeper = to_field(in.percepts.keeper.position_m);
    keeper_half_width_m = in.percepts.keeper.half_width_m;
    keeper_track.push_back({in.time_s, *keeper});
  }
  if (collect_posts) {
    const vision::GoalPercept& g = in.percepts.goal;
    // Percepts give the post's foot; the belief keeps its axis. The viewer is the robot
    // origin: the camera is within 5 cm of it, which moves the axis by < 0.1 mm at 2 m.
    const auto add = [&](int side, const Eigen::Vector2d& foot) {
      const Eigen::Vector2d p =
          to_field(vision::post_axis_from_foot(foot, post_radius_m, Eigen::Vector2d::Zero()));
      const Eigen::Vector2d& believed = side == 0 ? left_post : right_post;
      if ((p - believed).norm() > post_match_m) return;  // not the post we expect: false
      post_sum[side] += p;
      ++post_count[side];
    };
    if (g.left_post == vision::SeenStatus::seen) add(0, g.left_post_m);
    if (g.right_post == vision::SeenStatus::seen) add(1, g.right_post_m);
    if (g.unknown_post == vision::SeenStatus::seen) {
      // A lone post is the believed post nearest to it.
      const Eigen::Vector2d p = to_field(
          vision::post_axis_from_foot(g.unknown_post_m, post_radius_m, Eigen::Vector2d::Zero()));
      add((p - left_post).norm() <= (p - right_post).norm() ? 0 : 1, g.unknown_post_m);
    }
  }
  while (!keeper_track.empty() && keeper_track.front().first < in.time_s - keeper_window_s)
    keeper_track.pop_front();
}

void WorldBelief::adopt_seen_posts() {
  const bool l = post_count[0] > 0, r = post_count[1] > 0;
  const Eigen::Vector2d seen_l = l ? Eigen::Vector2d(post_sum[0] / post_count[0]) : left_post;
  const Eigen::Vector2d seen_r = r ? Eigen::Vector2d(post_sum[1] / post_count[1]) : right_post;
  if (l && r) {
    left_post = seen_l;
    right_post = seen_r;
  } else if (l || r) {
    const Eigen::Vector2d shift =
        l ? Eigen::Vector2d(seen_l - left_post) : Eigen::Vector2d(seen_r - right_post);
    left_post += shift;
    right_post += shift;
  }
  post_sum[0] = post_sum[1] = Eigen::Vector2d::Zero();
  post_count[0] = post_count[1] = 0;
}

std::optional<std::pair<double, double>> WorldBelief::keeper_swept() const {
  if (keeper_track.empty()) return std::nullopt;
  const Eigen::Vector2d mid = goal_mid(), axis = goal_axis();
  double lo = 1e9, hi = -1e9;
  // Least-squares slope of the recent sightings (offset along the goal line over time).
  const double t_last = keeper_track.back().first;
  double n = 0, st = 0, ss = 0, stt = 0, sts = 0;
  for (const auto& [t, p] : keeper_track) {
    const double s = (p - mid).dot(axis);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
    if (t < t_last - keeper_velocity_window_s) continue;
    n += 1;
    st += t;
    ss += s;
    stt += t * t;
    sts += t * s;
  }
  const double denom = n * stt - st * st;
  if (n >= 3 && denom > 1e-9) {
    const double velocity = (n * sts - st * ss) / denom;
    const double s_last = (keeper_track.back().second - mid).dot(axis);
    const double s_lead = s_last + velocity * keeper_lead_s;
    lo = std::min(lo, s_lead);
    hi = std::max(hi, s_lead);
  }
  return std::make_pair(lo - keeper_half_width_m, hi + keeper_half_width_m);
}

Eigen::Vector2d WorldBelief::to_robot(const Eigen::Vector2d& field) const {
  const double c = std::cos(robot.yaw), s = std::sin(robot.yaw);
  const Eigen::Vector2d d = field - Eigen::Vector2d(robot.x, robot.y);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

Eigen::Vector2d WorldBelief::to_field(const Eigen::Vector2d& r) const {
  const double c = std::cos(robot.yaw), s = std::sin(robot.yaw);
  return {robot.x + c * r.x() - s * r.y(), robot.y + s * r.x() + c * r.y()};
}

}  // namespace spotkick::behavior
