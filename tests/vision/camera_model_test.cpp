#include "vision/camera_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace spotkick::vision {
namespace {

TEST(CameraIntrinsics, FromHfovPutsTheImageEdgesAtHalfTheFieldOfView) {
  const CameraIntrinsics k = CameraIntrinsics::from_hfov(320, 240, 60.0 * M_PI / 180.0);
  EXPECT_DOUBLE_EQ(k.cx, 159.5);
  EXPECT_DOUBLE_EQ(k.cy, 119.5);
  // The left edge of the image (u = -0.5) is 30 degrees off axis.
  EXPECT_NEAR(std::atan((k.cx + 0.5) / k.fx), 30.0 * M_PI / 180.0, 1e-12);
}

TEST(CameraModel, ProjectThenIntersectIsARoundTrip) {
  CameraModel cam;
  cam.intrinsics = CameraIntrinsics::from_hfov(320, 240, 1.0);
  // Camera 0.5 m up, looking along parent x and tilted 30 degrees down.
  const double tilt = 30.0 * M_PI / 180.0;
  Eigen::Matrix3d optical_to_parent;
  optical_to_parent << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // z fwd -> x, x right -> -y, y down -> -z
  cam.parent_from_camera.linear() =
      Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()).toRotationMatrix() * optical_to_parent;
  cam.parent_from_camera.translation() = Eigen::Vector3d(0, 0, 0.5);
  const Eigen::Vector3d p(1.2, 0.3, 0.07);
  const auto px = cam.project(p);
  ASSERT_TRUE(px.has_value());
  const auto back = cam.intersect_plane_z(*px, 0.07);
  ASSERT_TRUE(back.has_value());
  EXPECT_NEAR((*back - p).norm(), 0.0, 1e-9);
  // A point straight ahead on the optical axis projects to the principal point.
  const Eigen::Vector3d on_axis = cam.parent_from_camera * Eigen::Vector3d(0, 0, 2.0);
  EXPECT_NEAR((*cam.project(on_axis) - Eigen::Vector2d(159.5, 119.5)).norm(), 0.0, 1e-9);
  // Behind the camera: no projection.
  EXPECT_FALSE(cam.project(Eigen::Vector3d(-1.0, 0, 0.5)).has_value());
}

}  // namespace
}  // namespace spotkick::vision
