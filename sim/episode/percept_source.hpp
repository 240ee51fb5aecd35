// The seam between the world and the kicker's behaviour: a PerceptSource turns one control
// tick's sensor data into percepts in the robot frame. Shipped sources, by name:
//   "vision"  the paper's vision core on the rendered head-camera frame (needs an image);
//   "oracle"  ground truth inside the camera's view, with seeded noise and misses (no image).
// A scenario picks one with `perception: {source: NAME}`; other sources are registered by
// name (register_percept_source) before the model is loaded.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "sim/episode/oracle_percepts.hpp"
#include "vision/camera_model.hpp"
#include "vision/pipeline.hpp"

namespace spotkick::sim {

struct EpisodeModel;

/// What a source may use in one tick. The truth is the sensor model's input (what the
/// camera could see); a behaviour never gets it.
struct PerceptInput {
  double time_s = 0.0;
  const cv::Mat* image = nullptr;       ///< RGB head-camera frame; null unless needs_image()
  vision::CameraModel camera_in_robot;  ///< as the robot knows it (own kinematics)
  vision::CameraModel camera_in_world;  ///< the true camera
  Eigen::Isometry3d world_from_robot = Eigen::Isometry3d::Identity();  ///< the true robot frame
  OracleTruth truth;
};

class PerceptSource {
 public:
  virtual ~PerceptSource() = default;
  /// Whether perceive() needs the rendered head-camera frame.
  virtual bool needs_image() const = 0;
  virtual vision::VisionResult perceive(const PerceptInput& in) = 0;
};

/// Makes a source for one episode of MODEL with SEED (a source draws its noise from streams
/// split off that seed).
using PerceptSourceFactory =
    std::function<std::unique_ptr<PerceptSource>(const EpisodeModel& model, std::uint64_t seed)>;

/// Registers FACTORY under NAME (replacing one of that name); thread-safe.
void register_percept_source(const std::string& name, PerceptSourceFactory factory);
/// The factory of NAME, or an empty function.
PerceptSourceFactory find_percept_source(const std::string& name);
/// Registered names, sorted.
std::vector<std::string> percept_source_names();

}  // namespace spotkick::sim
