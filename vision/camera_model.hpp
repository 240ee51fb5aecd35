// Camera model shared by the renderer (to build the GL projection and the lens remap) and
// vision (to turn pixels into robot-frame positions): a pinhole with Brown-Conrady lens
// distortion, OpenCV's convention and coefficient order. Camera axes follow OpenCV: x right,
// y down, z forward. Pixel coordinates: pixel (u, v) has its centre at integer (u, v), so the
// image spans [-0.5, width-0.5] x [-0.5, height-0.5]; row 0 is the top row.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <optional>

namespace spotkick::vision {

/// Brown-Conrady distortion of normalised image points (x, y) = (X/Z, Y/Z), as OpenCV's
/// calib3d: with r^2 = x^2 + y^2,
///   x_d = x (1 + k1 r^2 + k2 r^4 + k3 r^6) + 2 p1 x y + p2 (r^2 + 2 x^2)
///   y_d = y (1 + k1 r^2 + k2 r^4 + k3 r^6) + p1 (r^2 + 2 y^2) + 2 p2 x y.
struct LensDistortion {
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;

  bool is_zero() const { return k1 == 0 && k2 == 0 && p1 == 0 && p2 == 0 && k3 == 0; }
  /// OpenCV's order: [k1, k2, p1, p2, k3].
  std::array<double, 5> coefficients() const { return {k1, k2, p1, p2, k3}; }
  /// The distorted normalised point of the ideal one XY.
  Eigen::Vector2d distort(const Eigen::Vector2d& xy) const;
  /// The ideal normalised point whose distortion is XY_D (Newton's method on the forward
  /// model, to 1e-12); nullopt where it does not converge (far outside the lens' field).
  std::optional<Eigen::Vector2d> undistort(const Eigen::Vector2d& xy_d) const;
};

/// Intrinsics of a camera: pinhole focal lengths and principal point, plus the lens.
struct CameraIntrinsics {
  int width = 320;    ///< px
  int height = 240;   ///< px
  double fx = 277.1;  ///< px
  double fy = 277.1;  ///< px
  double cx = 159.5;  ///< px, principal point (image centre is (width-1)/2)
  double cy = 119.5;  ///< px
  LensDistortion distortion;

  /// Square pixels, principal point at the image centre, horizontal field of view HFOV_RAD
  /// of the pinhole (a barrel lens sees somewhat wider), no distortion.
  static CameraIntrinsics from_hfov(int width, int height, double hfov_rad);

  /// Pixel of the ideal normalised point XY (distorted through the lens).
  Eigen::Vector2d pixel_of(const Eigen::Vector2d& xy) const;
  /// Ideal normalised point of PIXEL (undistorted); nullopt where undistortion fails.
  std::optional<Eigen::Vector2d> normalized_of(const Eigen::Vector2d& pixel) const;
};

/// Intrinsics plus the pose of the camera (optical frame) in some parent frame (the robot
/// frame for percepts, the field frame for ground truth).
struct CameraModel {
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d parent_from_camera = Eigen::Isometry3d::Identity();

  /// Pixel of a point given in the parent frame (through the lens); nullopt when it is
  /// behind the camera.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_parent) const;
  /// Unit ray through PIXEL, in the parent frame (the lens undone); nullopt where the
  /// pixel cannot be undistorted.
  std::optional<Eigen::Vector3d> ray(const Eigen::Vector2d& pixel) const;
  /// Where the ray through PIXEL meets the plane z = HEIGHT_M of the parent frame;
  /// nullopt when it does not (ray parallel to, or pointing away from, the plane).
  std::optional<Eigen::Vector3d> intersect_plane_z(const Eigen::Vector2d& pixel,
                                                   double height_m) const;
};

}  // namespace spotkick::vision
