#include "vision/camera_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <vector>

#include "common/rng.hpp"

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

// A strong barrel lens with decentring, the shipped realistic camera's order of magnitude.
CameraIntrinsics wide_lens() {
  CameraIntrinsics k = CameraIntrinsics::from_hfov(320, 240, 60.0 * M_PI / 180.0);
  k.distortion = {-0.30, 0.10, 0.0005, -0.0003, 0.01};
  return k;
}

cv::Mat camera_matrix(const CameraIntrinsics& k) {
  return (cv::Mat_<double>(3, 3) << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
}

cv::Mat dist_coeffs(const CameraIntrinsics& k) {
  const auto c = k.distortion.coefficients();
  return (cv::Mat_<double>(1, 5) << c[0], c[1], c[2], c[3], c[4]);
}

TEST(LensDistortion, DistortsAsOpenCvProjectPoints) {
  const CameraIntrinsics k = wide_lens();
  Rng rng(7);
  std::vector<cv::Point3d> points;
  std::vector<Eigen::Vector2d> ours;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector2d xy(rng.uniform(-0.7, 0.7), rng.uniform(-0.55, 0.55));
    points.emplace_back(xy.x(), xy.y(), 1.0);
    ours.push_back(k.pixel_of(xy));
  }
  std::vector<cv::Point2d> theirs;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera_matrix(k),
                    dist_coeffs(k), theirs);
  for (size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR(ours[i].x(), theirs[i].x, 1e-9);
    EXPECT_NEAR(ours[i].y(), theirs[i].y, 1e-9);
  }
}

TEST(LensDistortion, UndistortsEveryPixelAsOpenCvIterated) {
  const CameraIntrinsics k = wide_lens();
  std::vector<cv::Point2d> pixels;
  for (int v = 0; v < k.height; v += 7)
    for (int u = 0; u < k.width; u += 7) pixels.emplace_back(u, v);
  pixels.emplace_back(-0.5, -0.5);  // the image's outer corner
  std::vector<cv::Point2d> theirs;
  cv::undistortPoints(
      pixels, theirs, camera_matrix(k), dist_coeffs(k), cv::noArray(), cv::noArray(),
      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-14));
  for (size_t i = 0; i < pixels.size(); ++i) {
    const auto ours = k.normalized_of(Eigen::Vector2d(pixels[i].x, pixels[i].y));
    ASSERT_TRUE(ours.has_value()) << pixels[i];
    // OpenCV's fixed-point iteration stops at its own tolerance: 1e-7 of a focal length is
    // 3e-5 px.
    EXPECT_NEAR(ours->x(), theirs[i].x, 1e-7) << pixels[i];
    EXPECT_NEAR(ours->y(), theirs[i].y, 1e-7) << pixels[i];
    // And ours inverts the forward model to the last bits.
    EXPECT_NEAR((k.pixel_of(*ours) - Eigen::Vector2d(pixels[i].x, pixels[i].y)).norm(), 0.0, 1e-8);
  }
  // The barrel lens sees wider than its pinhole: the left edge is more than 30 degrees off.
  const auto edge = k.normalized_of(Eigen::Vector2d(-0.5, k.cy));
  ASSERT_TRUE(edge.has_value());
  EXPECT_GT(std::atan(-edge->x()), 32.0 * M_PI / 180.0);
}

TEST(LensDistortion, RefusesPointsPastTheFoldOfTheModel) {
  // 1 - 0.5 r^2 folds back at r = 0.82: no ideal ray distorts to r_d = 0.6 beyond its peak.
  LensDistortion d;
  d.k1 = -0.5;
  EXPECT_FALSE(d.undistort(Eigen::Vector2d(0.6, 0.0)).has_value());
  EXPECT_TRUE(d.undistort(Eigen::Vector2d(0.5, 0.0)).has_value());
}

TEST(CameraModel, ProjectThenIntersectIsARoundTripThroughTheLens) {
  CameraModel cam;
  cam.intrinsics = wide_lens();
  Eigen::Matrix3d optical_to_parent;
  optical_to_parent << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  cam.parent_from_camera.linear() =
      Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()).toRotationMatrix() * optical_to_parent;
  cam.parent_from_camera.translation() = Eigen::Vector3d(0, 0, 0.45);
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0.6, 0.35, 0.0), Eigen::Vector3d(2.0, -0.9, 0.07),
        Eigen::Vector3d(4.0, 1.5, 0.07)}) {
    const auto px = cam.project(p);
    ASSERT_TRUE(px.has_value());
    const auto back = cam.intersect_plane_z(*px, p.z());
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR((*back - p).norm(), 0.0, 1e-9);
  }
}

}  // namespace
}  // namespace spotkick::vision
