// The lens of a distorting camera, for a renderer that can only draw pinhole images: draw a
// wider pinhole image that covers every ray the lens sees, then remap it through the lens
// model (vision::LensDistortion) into the camera's image. The maps are built once per camera.
#pragma once

#include <opencv2/core.hpp>

#include "vision/camera_model.hpp"

namespace spotkick::sim {

class LensRemap {
 public:
  /// For the camera CAMERA (its distortion may be zero: then the remap is the identity and
  /// source() is CAMERA itself). Throws InputError when some pixel of CAMERA cannot be
  /// undistorted (a lens model folding back inside the image).
  explicit LensRemap(const vision::CameraIntrinsics& camera);

  /// The pinhole to render: the camera's focal lengths (same sampling at the image centre),
  /// a size and principal point that cover the undistorted image plus one pixel.
  const vision::CameraIntrinsics& source() const { return source_; }
  bool identity() const { return identity_; }

  /// The camera's image from a SOURCE-sized render (8-bit, any channel count), bilinear.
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
