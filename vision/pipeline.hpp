// Image -> percepts: classify through the look-up table, seed-fill regions, filter by
// lambda, then project the kept regions through the camera model into the robot frame.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "vision/camera_model.hpp"
#include "vision/color_spec.hpp"
#include "vision/color_table.hpp"
#include "vision/percepts.hpp"
#include "vision/seed_fill.hpp"

namespace spotkick::vision {

/// What the scene's objects measure; the pipeline needs sizes to turn pixels into metres.
struct SceneGeometry {
  double ball_radius_m = 0.07;
};

struct VisionResult {
  std::vector<Region> regions;  ///< every region, kept or not
  Percepts percepts;
};

/// Read-only after construction: one Pipeline may serve many episodes and threads.
class Pipeline {
 public:
  Pipeline(ColorSpec spec, SceneGeometry geometry);

  /// RGB is 8-bit, 3 channels, row 0 on top; CAMERA is in the robot frame.
  VisionResult process(const cv::Mat& rgb, const CameraModel& camera, double time_s) const;

  const ColorSpec& spec() const { return spec_; }

 private:
  ColorSpec spec_;
  SceneGeometry geometry_;
  ColorTable table_;
  int ball_class_ = -1;
  int goal_class_ = -1;
  int keeper_class_ = -1;
};

}  // namespace spotkick::vision
