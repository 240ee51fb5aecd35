#include "vision/camera_model.hpp"

#include <cmath>

namespace spotkick::vision {

Eigen::Vector2d LensDistortion::distort(const Eigen::Vector2d& xy) const {
  const double x = xy.x(), y = xy.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  return Eigen::Vector2d(x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
                         y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y);
}

std::optional<Eigen::Vector2d> LensDistortion::undistort(const Eigen::Vector2d& xy_d) const {
  if (is_zero()) return xy_d;
  Eigen::Vector2d xy = xy_d;
  for (int iter = 0; iter < 30; ++iter) {
    const double x = xy.x(), y = xy.y();
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double d_radial = k1 + r2 * (2.0 * k2 + 3.0 * k3 * r2);  // d radial / d r2
    Eigen::Matrix2d j;
    j(0, 0) = radial + 2.0 * x * x * d_radial + 2.0 * p1 * y + 6.0 * p2 * x;
    j(0, 1) = 2.0 * x * y * d_radial + 2.0 * p1 * x + 2.0 * p2 * y;
    j(1, 0) = 2.0 * x * y * d_radial + 2.0 * p1 * x + 2.0 * p2 * y;
    j(1, 1) = radial + 2.0 * y * y * d_radial + 6.0 * p1 * y + 2.0 * p2 * x;
    // A fold of the lens model (past its widest ray) has no inverse on this branch.
    if (!(j.determinant() > 1e-9)) return std::nullopt;
    const Eigen::Vector2d step = j.inverse() * (distort(xy) - xy_d);
    xy -= step;
    if (!xy.allFinite()) return std::nullopt;
    if (step.norm() < 1e-13) break;
  }
  if (!((distort(xy) - xy_d).norm() < 1e-10)) return std::nullopt;
  return xy;
}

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

Eigen::Vector2d CameraIntrinsics::pixel_of(const Eigen::Vector2d& xy) const {
  const Eigen::Vector2d d = distortion.is_zero() ? xy : distortion.distort(xy);
  return Eigen::Vector2d(fx * d.x() + cx, fy * d.y() + cy);
}

std::optional<Eigen::Vector2d> CameraIntrinsics::normalized_of(const Eigen::Vector2d& pixel) const {
  return distortion.undistort(Eigen::Vector2d((pixel.x() - cx) / fx, (pixel.y() - cy) / fy));
}

std::optional<Eigen::Vector2d> CameraModel::project(const Eigen::Vector3d& p_parent) const {
  const Eigen::Vector3d p = parent_from_camera.inverse() * p_parent;
  if (p.z() <= 1e-9) return std::nullopt;
  return intrinsics.pixel_of(Eigen::Vector2d(p.x() / p.z(), p.y() / p.z()));
}

std::optional<Eigen::Vector3d> CameraModel::ray(const Eigen::Vector2d& pixel) const {
  const auto xy = intrinsics.normalized_of(pixel);
  if (!xy) return std::nullopt;
  return (parent_from_camera.linear() * Eigen::Vector3d(xy->x(), xy->y(), 1.0)).normalized();
}

std::optional<Eigen::Vector3d> CameraModel::intersect_plane_z(const Eigen::Vector2d& pixel,
                                                              double height_m) const {
  const Eigen::Vector3d origin = parent_from_camera.translation();
  const auto d = ray(pixel);
  if (!d || std::abs(d->z()) < 1e-9) return std::nullopt;
  const double t = (height_m - origin.z()) / d->z();
  if (t <= 0) return std::nullopt;
  return origin + t * *d;
}

}  // namespace spotkick::vision
