// Pinhole camera model shared by the renderer (to build the GL projection) and vision (to
// turn pixels into robot-frame positions). Camera axes follow OpenCV: x right, y down,
// z forward. Pixel coordinates: pixel (u, v) has its centre at integer (u, v), so the
// image spans [-0.5, width-0.5] x [-0.5, height-0.5]; row 0 is the top row.
#pragma once

#include <Eigen/Geometry>
#include <optional>

namespace spotkick::vision {

/// Intrinsics of an undistorted pinhole camera.
struct CameraIntrinsics {
  int width = 320;    ///< px
  int height = 240;   ///< px
  double fx = 277.1;  ///< px
  double fy = 277.1;  ///< px
  double cx = 159.5;  ///< px, principal point (image centre is (width-1)/2)
  double cy = 119.5;  ///< px

  /// Square pixels, principal point at the image centre, horizontal field of view HFOV_RAD.
  static CameraIntrinsics from_hfov(int width, int height, double hfov_rad);
};

/// Intrinsics plus the pose of the camera (optical frame) in some parent frame (the robot
/// frame for percepts, the field frame for ground truth).
struct CameraModel {
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d parent_from_camera = Eigen::Isometry3d::Identity();

  /// Pixel of a point given in the parent frame; nullopt when it is behind the camera.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_parent) const;
  /// Unit ray through PIXEL, in the parent frame.
  Eigen::Vector3d ray(const Eigen::Vector2d& pixel) const;
  /// Where the ray through PIXEL meets the plane z = HEIGHT_M of the parent frame;
  /// nullopt when it does not (ray parallel to, or pointing away from, the plane).
  std::optional<Eigen::Vector3d> intersect_plane_z(const Eigen::Vector2d& pixel,
                                                   double height_m) const;
};

}  // namespace spotkick::vision
