#include "sim/camera/lens_remap.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "common/error.hpp"

namespace spotkick::sim {

LensRemap::LensRemap(const vision::CameraIntrinsics& camera, double source_scale)
    : camera_(camera), source_(camera) {
  identity_ = camera.distortion.is_zero() && source_scale == 1.0;
  source_.distortion = {};
  if (identity_) return;
  // Every pixel's ideal normalised point, and their bounding box.
  cv::Mat map_x(camera.height, camera.width, CV_32FC1),
      map_y(camera.height, camera.width, CV_32FC1);
  std::vector<Eigen::Vector2d> ideal(static_cast<size_t>(camera.width) * camera.height);
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (int v = 0; v < camera.height; ++v)
    for (int u = 0; u < camera.width; ++u) {
      const auto xy = camera.normalized_of(Eigen::Vector2d(u, v));
      if (!xy)
        throw InputError("camera.distortion: the lens model folds back inside the image (pixel " +
                         std::to_string(u) + ", " + std::to_string(v) +
                         " has no undistorted ray); use smaller coefficients");
      ideal[static_cast<size_t>(v) * camera.width + u] = *xy;
      x0 = std::min(x0, xy->x()), x1 = std::max(x1, xy->x());
      y0 = std::min(y0, xy->y()), y1 = std::max(y1, xy->y());
    }
  // The focal lengths times the scale; a margin of two pixels for the bilinear neighbours.
  source_.fx = camera.fx * source_scale;
  source_.fy = camera.fy * source_scale;
  const int left = static_cast<int>(std::ceil(-x0 * source_.fx)) + 2;
  const int right = static_cast<int>(std::ceil(x1 * source_.fx)) + 2;
  const int top = static_cast<int>(std::ceil(-y0 * source_.fy)) + 2;
  const int bottom = static_cast<int>(std::ceil(y1 * source_.fy)) + 2;
  source_.width = left + right + 1;
  source_.height = top + bottom + 1;
  source_.cx = left;
  source_.cy = top;
  for (int v = 0; v < camera.height; ++v)
    for (int u = 0; u < camera.width; ++u) {
      const Eigen::Vector2d& xy = ideal[static_cast<size_t>(v) * camera.width + u];
      map_x.at<float>(v, u) = static_cast<float>(source_.fx * xy.x() + source_.cx);
      map_y.at<float>(v, u) = static_cast<float>(source_.fy * xy.y() + source_.cy);
    }
  cv::convertMaps(map_x, map_y, map_xy_, map_frac_, CV_16SC2);
  cv::Mat unused;
  cv::convertMaps(map_x, map_y, map_nearest_, unused, CV_16SC2, true);
}

std::vector<int> LensRemap::camera_row_of_source_row() const {
  std::vector<int> rows(static_cast<size_t>(source_.height));
  for (int y = 0; y < source_.height; ++y) {
    const Eigen::Vector2d xy(0.0, (y - source_.cy) / source_.fy);
    const double v = camera_.pixel_of(xy).y();
    rows[static_cast<size_t>(y)] =
        std::clamp(static_cast<int>(std::lround(v)), 0, camera_.height - 1);
  }
  return rows;
}

void LensRemap::apply(const cv::Mat& rendered, cv::Mat& out) const {
  if (identity_) {
    rendered.copyTo(out);
    return;
  }
  cv::remap(rendered, out, map_xy_, map_frac_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
}

void LensRemap::apply_nearest(const cv::Mat& rendered, cv::Mat& out) const {
  if (identity_) {
    rendered.copyTo(out);
    return;
  }
  cv::remap(rendered, out, map_nearest_, cv::noArray(), cv::INTER_NEAREST, cv::BORDER_REPLICATE);
}

}  // namespace spotkick::sim
