// The lens of a distorting camera, for a renderer that can only draw pinhole images: draw a
// wider pinhole image that covers every ray the lens sees, then remap it through the lens
// model (vision::LensDistortion) into the camera's image. The maps are built once per camera.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "vision/camera_model.hpp"

namespace spotkick::sim {

class LensRemap {
 public:
  /// For the camera CAMERA (with zero distortion and a source scale of 1 the remap is the
  /// identity and source() is CAMERA itself). Throws InputError when some pixel of CAMERA
  /// cannot be undistorted (a lens model folding back inside the image).
  /// SOURCE_SCALE < 1 renders the wider pinhole with that fraction of the camera's focal
  /// length (fewer pixels to draw; the image centre a little softer).
  explicit LensRemap(const vision::CameraIntrinsics& camera, double source_scale = 1.0);

  /// The pinhole to render: the camera's focal lengths times the source scale, a size and
  /// principal point that cover the undistorted image plus two pixels.
  const vision::CameraIntrinsics& source() const { return source_; }
  bool identity() const { return identity_; }
  /// For each source row, the camera row its centre column lands on (rounded, clamped): when
  /// that row is read out (the rolling shutter's timing of a source row).
  std::vector<int> camera_row_of_source_row() const;

  /// The camera's image from a SOURCE-sized render (8-bit or float, any channel count), bilinear.
  void apply(const cv::Mat& rendered, cv::Mat& out) const;
  /// The same with the nearest source pixel (label images: no mixed values).
  void apply_nearest(const cv::Mat& rendered, cv::Mat& out) const;

 private:
  vision::CameraIntrinsics camera_, source_;
  bool identity_ = true;
  cv::Mat map_xy_, map_frac_,
      map_nearest_;  // fixed-point maps (cv::convertMaps): deterministic, fast
};

}  // namespace spotkick::sim
