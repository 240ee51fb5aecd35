// One penalty episode: the loop where time advances, with named phases in a fixed order
// (render, perceive, decide on control ticks; move, simulate, referee every physics step).
//
// EpisodeModel is what is built once from assets and shared read-only by any number of
// episodes and threads; everything that changes lives inside run_episode.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "behavior/automaton.hpp"
#include "behavior/behavior_types.hpp"
#include "robot/motion_library.hpp"
#include "robot/robot_model.hpp"
#include "sim/referee.hpp"
#include "sim/render_egl.hpp"
#include "sim/render_scene.hpp"
#include "sim/scenario.hpp"
#include "vision/pipeline.hpp"

namespace spotkick::sim {

/// Immutable inputs of an episode.
struct EpisodeModel {
  std::string scenario_file;  ///< the file the scenario was loaded from
  Scenario scenario;
  robot::RobotModel kicker;
  robot::MotionLibrary motions;  ///< the kicker's keyframe motions, checked against its URDF
  behavior::Automaton automaton;
  vision::Pipeline pipeline;

  /// Loads the scenario and everything it names (BEHAVIOR_TABLE, when not empty, replaces
  /// the scenario's behaviour table); throws InputError.
  static EpisodeModel load(const std::string& scenario_path,
                           const std::string& behavior_table = "");
};

/// Wall time spent per phase, s (not deterministic; never part of a golden result).
struct PhaseProfile {
  double render_s = 0, vision_s = 0, behavior_s = 0, physics_s = 0;
  int frames_rendered = 0;    ///< head-camera frames drawn
  int frames_classified = 0;  ///< of those, run through vision
};

/// What a control tick saw and decided (for recording and tests).
struct FrameInfo {
  double time_s = 0.0;
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();  ///< optical frame
  vision::CameraIntrinsics intrinsics;
  Eigen::Vector3d ball_position = Eigen::Vector3d::Zero();  ///< ground truth, field frame
  Eigen::Vector3d keeper_position = Eigen::Vector3d::Zero();  ///< ground truth, field frame
  const cv::Mat* image = nullptr;  ///< RGB head-camera frame
  const cv::Mat* overview = nullptr;  ///< RGB frame of the overview camera following the play (when asked)
  const vision::VisionResult* vision = nullptr;
  const behavior::TraceEntry* trace = nullptr;
};

struct EpisodeOptions {
  bool keep_trace = false;                          ///< fill EpisodeResult::trace
  std::function<void(const FrameInfo&)> on_frame;   ///< called every control tick
  long long max_ticks = -1;                         ///< stop after this many ticks (-1: no limit)
  int overview_width = 0;   ///< > 0: also render the overview camera at this size per tick
  int overview_height = 0;
};

struct EpisodeResult {
  std::string scenario;
  std::uint64_t seed = 0;
  Outcome outcome = Outcome::timeout;
  double sim_time_s = 0.0;
  ShotRecord shot;
  Eigen::Vector3d ball_end = Eigen::Vector3d::Zero();  ///< ball position when the episode ended, m
  size_t trace_len = 0;
  std::string final_state;  ///< the automaton's state path at the end, e.g. "q5/wait"
  int warnings = 0;          ///< numerical trouble detected (the episode then ends in error)
  std::string error;         ///< why the outcome is `error`
  std::vector<behavior::TraceEntry> trace;
  PhaseProfile profile;
};

/// Runs one episode on CONTEXT (this thread's EGL context) with SEED.
EpisodeResult run_episode(const EpisodeModel& model, std::uint64_t seed, EglContext& context,
                          const EpisodeOptions& options = {});

/// A camera behind and beside the play, looking at the centroid of the kicker (KICKER),
/// the ball (BALL) and the goal mouth (ground positions, field frame).
CameraView overview_camera(const Scenario& scenario, int width, int height,
                           const Eigen::Vector2d& kicker, const Eigen::Vector2d& ball);

/// The head camera's optical frame (OpenCV axes) from the camera link's pose.
Eigen::Isometry3d optical_from_link_pose(const Eigen::Isometry3d& world_from_camera_link);

}  // namespace spotkick::sim
