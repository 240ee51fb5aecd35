#include "sim/episode/oracle_percepts.hpp"

#include <cmath>

namespace spotkick::sim {

namespace {

bool in_image(const vision::CameraModel& cam, const Eigen::Vector3d& p_world) {
  const auto px = cam.project(p_world);
  return px && px->x() >= 0 && px->y() >= 0 && px->x() <= cam.intrinsics.width - 1 &&
         px->y() <= cam.intrinsics.height - 1;
}

// Robot-frame ground position of P_WORLD with noise proportional to its distance.
Eigen::Vector2d noisy_robot_xy(const Eigen::Isometry3d& robot_from_world,
                               const Eigen::Vector3d& p_world, const OracleParams& params,
                               Rng& rng) {
  const Eigen::Vector2d p = (robot_from_world * p_world).head<2>();
  const double sigma = params.noise_rel * p.norm();
  return p + Eigen::Vector2d(sigma * rng.normal(), sigma * rng.normal());
}

}  // namespace

vision::Percepts oracle_percepts(const Scenario& s, const OracleTruth& truth,
                                 const vision::CameraModel& cam,
                                 const Eigen::Isometry3d& world_from_robot,
                                 const OracleParams& params, Rng& rng, double time_s) {
  vision::Percepts out;
  out.time_s = time_s;
  const Eigen::Isometry3d robot_from_world = world_from_robot.inverse();
  // Draw in a fixed order so the stream does not depend on what is visible.
  const bool miss_ball = rng.uniform() < params.miss_rate;
  const bool miss_keeper = rng.uniform() < params.miss_rate;
  const bool miss_left = rng.uniform() < params.miss_rate;
  const bool miss_right = rng.uniform() < params.miss_rate;

  if (!miss_ball && in_image(cam, truth.ball)) {
    out.ball.status = vision::SeenStatus::seen;
    out.ball.position_m = noisy_robot_xy(robot_from_world, truth.ball, params, rng);
    const auto px = cam.project(truth.ball);
    out.ball.image_center_px = *px;
    const double d = (cam.parent_from_camera.inverse() * truth.ball).z();
    out.ball.image_radius_px = cam.intrinsics.fx * s.ball.radius_m / d;
    out.ball.confidence = 1.0;
  }
  if (truth.keeper_present && !miss_keeper &&
      in_image(cam, truth.keeper + Eigen::Vector3d(0, 0, 0.5 * truth.keeper_height_m))) {
    out.keeper.status = vision::SeenStatus::seen;
    out.keeper.position_m = noisy_robot_xy(robot_from_world, truth.keeper, params, rng);
    out.keeper.half_width_m = truth.keeper_half_width_m;
  }
  // A post is reported by its foot, as the vision sees it (vision/percepts.hpp).
  const Eigen::Vector2d camera_xy = cam.parent_from_camera.translation().head<2>();
  const auto foot = [&](int side) {
    const Eigen::Vector2d f = vision::post_foot_from_axis(post_axis_xy(s.field, s.goal, side),
                                                          0.5 * s.goal.post_diameter_m, camera_xy);
    return Eigen::Vector3d(f.x(), f.y(), 0.0);
  };
  const Eigen::Vector3d left = foot(1), right = foot(-1);
  const Eigen::Vector3d up(0, 0, 0.3);  // a post counts as seen when its lower part is in view
  if (!miss_left && in_image(cam, left + up)) {
    out.goal.left_post = vision::SeenStatus::seen;
    out.goal.left_post_m = noisy_robot_xy(robot_from_world, left, params, rng);
  }
  if (!miss_right && in_image(cam, right + up)) {
    out.goal.right_post = vision::SeenStatus::seen;
    out.goal.right_post_m = noisy_robot_xy(robot_from_world, right, params, rng);
  }
  return out;
}

}  // namespace spotkick::sim
