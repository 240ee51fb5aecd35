#include "sim/episode/oracle_percepts.hpp"

#include <gtest/gtest.h>

namespace spotkick::sim {
namespace {

// A camera 0.45 m up at the robot origin (field (2, 0)), looking along +x, tilted down 20 deg.
vision::CameraModel camera() {
  vision::CameraModel cam;
  cam.intrinsics = vision::CameraIntrinsics::from_hfov(320, 240, 60.0 * M_PI / 180.0);
  Eigen::Matrix3d optical;
  optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  cam.parent_from_camera.linear() =
      Eigen::AngleAxisd(20.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix() * optical;
  cam.parent_from_camera.translation() = Eigen::Vector3d(2.0, 0.0, 0.45);
  return cam;
}

Eigen::Isometry3d robot_at(double x, double y) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, 0);
  return t;
}

TEST(OraclePercepts, VisibleBallIsReportedInTheRobotFrameExactlyWithoutNoise) {
  const Scenario s = parse_scenario("name: t\n", "t.yaml", ".");
  OracleTruth truth;
  truth.ball = Eigen::Vector3d(3.0, 0.2, 0.07);
  truth.keeper = Eigen::Vector3d(4.425, 0.0, 0.0);
  OracleParams p;
  p.noise_rel = 0.0;
  Rng rng(1);
  const vision::Percepts out = oracle_percepts(s, truth, camera(), robot_at(2.0, 0.0), p, rng, 0.5);
  ASSERT_EQ(out.ball.status, vision::SeenStatus::seen);
  EXPECT_NEAR((out.ball.position_m - Eigen::Vector2d(1.0, 0.2)).norm(), 0.0, 1e-12);
  EXPECT_EQ(out.keeper.status, vision::SeenStatus::seen);
  EXPECT_NEAR(out.keeper.position_m.x(), 2.425, 1e-12);
  EXPECT_TRUE(out.verify());
  // Posts at y = +-1.35, 2.55 m ahead: 28 degrees off axis, inside the 30-degree half view.
  EXPECT_EQ(out.goal.left_post, vision::SeenStatus::seen);
}

TEST(OraclePercepts, BehindOrOutsideTheImageIsNotSeenAndNoiseScalesWithDistance) {
  const Scenario s = parse_scenario("name: t\n", "t.yaml", ".");
  OracleTruth truth;
  truth.ball = Eigen::Vector3d(1.0, 0.0, 0.07);  // behind the camera
  Rng rng(2);
  EXPECT_EQ(oracle_percepts(s, truth, camera(), robot_at(2, 0), {}, rng, 0).ball.status,
            vision::SeenStatus::not_seen);
  truth.ball = Eigen::Vector3d(4.0, 0.0, 0.07);  // 2 m ahead
  OracleParams p;
  p.noise_rel = 0.05;
  double sum2 = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const vision::Percepts o = oracle_percepts(s, truth, camera(), robot_at(2, 0), p, rng, 0);
    sum2 += (o.ball.position_m - Eigen::Vector2d(2.0, 0.0)).squaredNorm();
  }
  // Two axes of std-dev 0.05 * 2 m: E|e|^2 = 2 * 0.01.
  EXPECT_NEAR(sum2 / n, 0.02, 0.002);
  p.miss_rate = 1.0;
  EXPECT_EQ(oracle_percepts(s, truth, camera(), robot_at(2, 0), p, rng, 0).ball.status,
            vision::SeenStatus::not_seen);
}

// Posts are reported by their foot, the base point nearest the camera, as the vision
// reports them (vision/percepts.hpp): one radius from the axis, toward the camera.
TEST(OraclePercepts, PostsAreReportedByTheFootTheCameraSees) {
  const Scenario s = parse_scenario("name: t\n", "t.yaml", ".");
  OracleParams p;
  p.noise_rel = 0.0;
  Rng rng(3);
  const vision::Percepts out =
      oracle_percepts(s, OracleTruth{}, camera(), robot_at(2.0, 0.0), p, rng, 0.0);
  ASSERT_EQ(out.goal.left_post, vision::SeenStatus::seen);
  ASSERT_EQ(out.goal.right_post, vision::SeenStatus::seen);
  const double r = 0.5 * s.goal.post_diameter_m;
  for (const int side : {1, -1}) {
    const Eigen::Vector2d axis(s.goal_line_x() + r, side * (0.5 * s.goal.width_m + r));
    const Eigen::Vector2d seen =
        (side > 0 ? out.goal.left_post_m : out.goal.right_post_m) + Eigen::Vector2d(2.0, 0.0);
    EXPECT_NEAR((seen - axis).norm(), r, 1e-12) << side;
    // On the segment from the axis to the camera at (2, 0).
    const Eigen::Vector2d to_cam = Eigen::Vector2d(2.0, 0.0) - axis;
    EXPECT_NEAR(to_cam.x() * (seen - axis).y() - to_cam.y() * (seen - axis).x(), 0.0, 1e-12);
    EXPECT_GT(to_cam.dot(seen - axis), 0.0);
    // Seen at an angle, the nearest point lies between the goal line and the axis.
    EXPECT_GT(seen.x(), s.goal_line_x());
    EXPECT_LT(seen.x(), axis.x());
  }
}

}  // namespace
}  // namespace spotkick::sim
