#include "vision/camera_model.hpp"

#include <cmath>

namespace spotkick::vision {

CameraIntrinsics CameraIntrinsics::from_hfov(int width, int height, double hfov_rad) {
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = 0.5 * width / std::tan(0.5 * hfov_rad);
  k.fy = k.fx;
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  return k;
}

std::optional<Eigen::Vector2d> CameraModel::project(const Eigen::Vector3d& p_parent) const {
  const Eigen::Vector3d p = parent_from_camera.inverse() * p_parent;
  if (p.z() <= 1e-9) return std::nullopt;
  return Eigen::Vector2d(intrinsics.fx * p.x() / p.z() + intrinsics.cx,
                         intrinsics.fy * p.y() / p.z() + intrinsics.cy);
}

Eigen::Vector3d CameraModel::ray(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector3d d((pixel.x() - intrinsics.cx) / intrinsics.fx,
                          (pixel.y() - intrinsics.cy) / intrinsics.fy, 1.0);
  return (parent_from_camera.linear() * d).normalized();
}

std::optional<Eigen::Vector3d> CameraModel::intersect_plane_z(const Eigen::Vector2d& pixel,
                                                              double height_m) const {
  const Eigen::Vector3d origin = parent_from_camera.translation();
  const Eigen::Vector3d d = ray(pixel);
  if (std::abs(d.z()) < 1e-9) return std::nullopt;
  const double t = (height_m - origin.z()) / d.z();
  if (t <= 0) return std::nullopt;
  return origin + t * d;
}

}  // namespace spotkick::vision
