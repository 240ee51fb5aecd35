// Image -> percepts: classify through the look-up table, seed-fill regions, filter by
// lambda, then project the kept regions through the camera model into the robot frame.
// Two classifiers give the same regions: the exact path (ColorTable per pixel, a 32-bit
// mask image, seed_fill) and the fast path (ColorCube straight into run-length rows,
// seed_fill_fast), which process() uses whenever the cube could be built.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "vision/camera_model.hpp"
#include "vision/color_cube.hpp"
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

/// Which classifier a Pipeline is built with.
enum class ClassifierPath {
  exact,  ///< ColorTable per pixel only (no 16 MiB cube)
  fast,   ///< ColorCube when the spec has at most 256 distinct masks, else exact
};

/// Read-only after construction: one Pipeline may serve many episodes and threads; copies
/// share the cube.
class Pipeline {
 public:
  /// PATH fast compiles a 16 MiB ColorCube (about 0.1 s on one core), or maps it from the
  /// cache folder (ColorCube::default_cache_dir) where an earlier process left it.
  Pipeline(ColorSpec spec, SceneGeometry geometry, ClassifierPath path = ClassifierPath::fast);

  /// RGB is 8-bit, 3 channels, row 0 on top; CAMERA is in the robot frame. Fast path when
  /// there is a cube, exact otherwise; both give the same result.
  VisionResult process(const cv::Mat& rgb, const CameraModel& camera, double time_s) const;
  /// The same through the exact path, whatever the pipeline was built with.
  VisionResult process_exact(const cv::Mat& rgb, const CameraModel& camera, double time_s) const;

  const ColorSpec& spec() const { return spec_; }
  const ColorTable& table() const { return table_; }
  /// The fast path's cube, or null when process() runs the exact path.
  const ColorCube* cube() const { return cube_.get(); }

 private:
  template <class LooseAt>
  Percepts percepts(const std::vector<Region>& regions, const LooseAt& loose_at,
                    const cv::Size& image, const CameraModel& camera, double time_s) const;

  ColorSpec spec_;
  SceneGeometry geometry_;
  ColorTable table_;
  std::shared_ptr<const ColorCube> cube_;
  int ball_class_ = -1;
  int goal_class_ = -1;
  int keeper_class_ = -1;
};

}  // namespace spotkick::vision
