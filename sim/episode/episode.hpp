// One penalty episode: the one place where time advances, with named phases in a fixed order.
// Each control tick (the camera rate) runs render, vision and behaviour; each physics step
// after it (until the next tick) runs gait, keeper, physics (one Bullet substep) and referee.
//
// EpisodeModel is what is built once from assets and shared read-only by any number of
// episodes and threads; Episode owns everything that changes in one episode, and step()
// advances it by one control tick, so a caller can look at it between ticks:
//   spotkick::sim::Episode ep(model, seed);   // renders only when its percept source needs it
//   while (!ep.done()) ep.step();
//   EpisodeResult r = ep.result();
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "behavior/automaton.hpp"
#include "behavior/behavior_types.hpp"
#include "common/rng.hpp"
#include "robot/gait_player.hpp"
#include "robot/motion_library.hpp"
#include "robot/robot_model.hpp"
#include "sim/camera/lens_remap.hpp"
#include "sim/camera/sensor.hpp"
#include "sim/episode/referee.hpp"
#include "sim/episode/scenario.hpp"
#include "sim/episode/scene_draw.hpp"
#include "sim/render/render_egl.hpp"
#include "sim/render/render_scene.hpp"
#include "vision/pipeline.hpp"

namespace spotkick::sim {

/// Immutable inputs of an episode.
struct EpisodeModel {
  std::string scenario_file;  ///< the file the scenario was loaded from
  Scenario scenario;
  robot::RobotModel kicker;
  robot::MotionLibrary motions;  ///< the kicker's keyframe motions, checked against its URDF
  behavior::Automaton automaton;
  /// The behaviour's thresholds (kicker.params) and the kicker's foot offset (from the model).
  behavior::BehaviorParams behavior_params;
  vision::Pipeline pipeline;
  /// The realistic camera's lens remap (built once: it undistorts every pixel); null for
  /// the ideal camera.
  std::shared_ptr<const LensRemap> lens;
  /// The agent keeper's vision (its colour file); null unless keeper.policy is `agent`.
  std::shared_ptr<const vision::Pipeline> keeper_pipeline;

  /// Loads the scenario (with OVERRIDES) and everything it names; throws InputError.
  static EpisodeModel load(const std::string& scenario_path,
                           const ScenarioOverrides& overrides = {});
  /// Loads everything SCENARIO (read from SCENARIO_PATH, or composed from it, as a match's
  /// trial is) names; throws InputError.
  static EpisodeModel from_scenario(Scenario scenario, const std::string& scenario_path);
};

/// Wall time spent per phase, s (not deterministic; never part of a golden result).
struct PhaseProfile {
  double render_s = 0, camera_s = 0, vision_s = 0, behavior_s = 0, gait_s = 0, keeper_s = 0,
         physics_s = 0, referee_s = 0;
  double total_s() const {
    return render_s + camera_s + vision_s + behavior_s + gait_s + keeper_s + physics_s + referee_s;
  }
  int frames_rendered = 0;     ///< head-camera frames delivered
  int subframes_rendered = 0;  ///< GL renders behind them (the realistic camera's sub-frames)
  int frames_dropped = 0;      ///< realistic camera: frames lost before the behaviour
  int frames_classified = 0;   ///< of those, run through vision
};

/// What a control tick saw and decided (for recording and tests).
struct FrameInfo {
  double time_s = 0.0;
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();  ///< optical frame
  vision::CameraIntrinsics intrinsics;
  Eigen::Vector3d ball_position = Eigen::Vector3d::Zero();    ///< ground truth, field frame
  Eigen::Vector3d keeper_position = Eigen::Vector3d::Zero();  ///< ground truth, field frame
  const cv::Mat* image = nullptr;                             ///< RGB head-camera frame
  /// When EpisodeOptions::labels: CV_8UC1, 1 + the colour class index of what each pixel
  /// shows at the frame's readout (0: none), through the same lens.
  const cv::Mat* labels = nullptr;
  const cv::Mat* overview =
      nullptr;  ///< RGB frame of the overview camera following the play (when asked)
  const vision::VisionResult* vision = nullptr;
  const behavior::TraceEntry* trace = nullptr;
  /// The agent keeper's last frame (RGB) and, with EpisodeOptions::labels, its labels.
  const cv::Mat* keeper_image = nullptr;
  const cv::Mat* keeper_labels = nullptr;
};

class KickerPolicy;
class KeeperPolicy;

struct EpisodeOptions {
  bool keep_trace = false;                         ///< fill EpisodeResult::trace
  std::function<void(const FrameInfo&)> on_frame;  ///< called every control tick
  long long max_ticks = -1;                        ///< stop after this many ticks (-1: no limit)
  int overview_width = 0;  ///< > 0: also render the overview camera at this size per tick
  int overview_height = 0;
  /// When set, drives the kicker instead of the scenario's kicker.policy (a program's own
  /// policy object, e.g. a measurement harness); one episode at a time.
  std::shared_ptr<KickerPolicy> policy;
  /// The same for the keeper instead of the scenario's keeper.policy; the scenario must
  /// have a keeper (InputError otherwise).
  std::shared_ptr<KeeperPolicy> keeper_policy;
  bool labels = false;  ///< also render each frame's label image (FrameInfo::labels)
  /// A test's probe: the keeper policy is handed NaN for the true ball and kicker (an agent
  /// keeper must decide the same; a scripted one cannot).
  bool keeper_truth_garbage = false;
};

/// What the keeper did (run --json `keeper`).
struct KeeperRecord {
  std::string policy;  ///< its policy's name ("none" without a keeper)
  /// From the ball coming into play to the keeper's first move toward it: a dive, or a
  /// side-step faster than kKeeperMoveMps toward where the ball's straight line crosses
  /// the goal line at that moment (measured on the true states); empty if it never moved.
  std::optional<double> reaction_s;
  bool dived = false;
  std::string dive_side;  ///< "left" (toward field +y, the kicker's left) or "right"; "" if none
};
inline constexpr double kKeeperMoveMps = 0.05;

/// The kick's realised direction is read over this much of the ball's travel: past the
/// contact, short of a keeper on its line (a penalty is kicked from 1.5 m).
inline constexpr double kKickHeadingM = 0.5;

struct EpisodeResult {
  std::string scenario;
  std::uint64_t seed = 0;
  Outcome outcome = Outcome::timeout;
  double sim_time_s = 0.0;
  ShotRecord shot;
  Eigen::Vector3d ball_end = Eigen::Vector3d::Zero();  ///< ball position when the episode ended, m
  size_t trace_len = 0;
  std::string final_state;    ///< the automaton's state path at the end, e.g. "q5/wait"
  std::string robot_profile;  ///< the kicker's robot profile (its name)
  /// The shot planner's aim on the goal line, (y, z) in the field frame: the offset it chose
  /// from the goal's mid point as the robot saw the goal, at the ball centre's height; empty
  /// when no kick was played or the policy has no planner.
  std::optional<Eigen::Vector2d> aim;
  /// Heading of the ball's first kKickHeadingM of travel after the kick minus the heading
  /// from where it was kicked to the aim, degrees (+ counter-clockwise, toward the left post).
  std::optional<double> kick_direction_error_deg;
  int falls = 0;      ///< times the kicker fell (and got up again)
  int warnings = 0;   ///< numerical trouble detected (the episode then ends in error)
  std::string error;  ///< why the outcome is `error`
  std::vector<behavior::TraceEntry> trace;
  KeeperRecord keeper;
  /// The agent keeper's behaviour, one entry per its camera tick (when keep_trace).
  std::vector<behavior::TraceEntry> keeper_trace;
  PhaseProfile profile;
  PhaseProfile keeper_profile;  ///< the agent keeper's camera, vision and behaviour
};

class PerceptSource;
class World;
class KeeperAgent;
class Renderer;
class HeadCamera;
struct BallState;
class PerceptDelivery;

/// The ground truth of the world between two ticks (for callers and tests, never for
/// policies).
struct EpisodeTruth {
  Eigen::Vector3d ball_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d ball_velocity = Eigen::Vector3d::Zero();
  Eigen::Isometry3d kicker_root =
      Eigen::Isometry3d::Identity();  ///< world from the kicker's root link
  Eigen::Isometry3d keeper_pose = Eigen::Isometry3d::Identity();  ///< keeper ground pose
  bool keeper_present = false;
};

class Episode {
 public:
  /// An episode of MODEL (which must outlive it) with SEED. CONTEXT is the EGL context to
  /// render on (this thread's); when it is null and something needs frames (the percept
  /// source, OPTIONS.on_frame or the overview), the episode creates its own.
  Episode(const EpisodeModel& model, std::uint64_t seed, EglContext* context = nullptr,
          EpisodeOptions options = {});
  ~Episode();
  Episode(const Episode&) = delete;
  Episode& operator=(const Episode&) = delete;

  /// Advances one control tick: render, vision, behaviour, then the physics steps up to the
  /// next tick (gait, keeper, physics, referee each). Does nothing once done(). A policy's
  /// PolicyError (sim/episode/policy_error.hpp) ends the episode with outcome `error`.
  void step();
  bool done() const { return done_; }
  /// The result so far; final once done().
  const EpisodeResult& result() const { return result_; }

  double time_s() const;                ///< simulated time of the next step
  const cv::Mat& camera_frame() const;  ///< last head-camera frame (RGB; empty if none)
  /// The agent keeper's last camera frame (RGB; empty if none).
  const cv::Mat& keeper_camera_frame() const;
  /// Last tick's vision result on the frame just taken (what the behaviour gets later,
  /// after the camera's latency, unless the frame drops).
  const vision::VisionResult& percepts() const { return captured_; }
  /// What the behaviour was given last tick (an empty result when nothing arrived).
  const vision::VisionResult& delivered_percepts() const { return seen_; }
  const behavior::TraceEntry& last_trace() const {
    return trace_;
  }  ///< state path, letter, requests
  const Referee& referee() const { return referee_; }
  EpisodeTruth truth() const;

 private:
  void render_phase(double t);
  // What moves, now (-1: draw every link; KEEPER_SKIP: a keeper link not to draw).
  DynamicScene dynamic_scene(int skip_link, int keeper_skip = -1) const;
  DrawList head_draw_list() const;
  DrawList keeper_draw_list() const;
  // The agent keeper's camera tick K at step time T: capture, vision, delivery.
  const vision::Percepts& keeper_sense(double t, long long k);
  void watch_keeper(double t, const BallState& before);  // the keeper's reaction and dive
  void vision_phase(double t);
  void behavior_phase(double t);
  void notify_frame(double t);
  bool physics_step(double t);  // gait, keeper, physics, referee; false: numerical trouble
  void finish();
  void advance();                               // step()'s body
  void fail(double t, const std::string& why);  // ends the episode in `error`
  void watch_kick();  // records the kick's start, aim and realised direction
  long long tick_of(long long n) const;

  const EpisodeModel& model_;
  EpisodeOptions options_;
  EpisodeResult result_;
  std::unique_ptr<EglContext> own_context_;
  std::unique_ptr<HeadCamera> camera_;  // the kicker's (when something needs frames)
  std::unique_ptr<PerceptDelivery> delivery_;
  std::unique_ptr<Renderer> overview_;
  std::unique_ptr<PerceptSource> source_;
  std::shared_ptr<KickerPolicy> policy_;
  std::unique_ptr<World> world_;
  std::unique_ptr<KeeperAgent> keeper_;
  std::unique_ptr<robot::GaitPlayer> gait_;
  // The agent keeper's senses (policy `agent`).
  std::unique_ptr<HeadCamera> keeper_camera_;
  std::unique_ptr<PerceptDelivery> keeper_delivery_;
  long long keeper_tick_ = -1;
  vision::Percepts keeper_seen_;
  std::optional<double> in_play_since_;  // when the ball came into play
  double keeper_last_y_ = 0.0;
  cv::Mat label_wide_;  // the label render (float RGBA under the realistic camera)
  vision::VisionResult captured_;
  Referee referee_;
  bool render_ = false;
  SceneColors scene_colors_;  // the scenario's albedos (white goals or yellow)
  std::vector<DrawItem> field_items_;
  CameraView view_;  // the delivered image's camera (lens included)
  std::vector<Eigen::Isometry3d> links_;
  cv::Mat overview_image_, labels_, sub_labels_;
  SceneColors label_colors_;           // each object's label as its colour
  std::vector<DrawItem> label_items_;  // the static scene in label colours
  // The scene as it is now, by class, through the kicker's camera or the keeper's.
  void render_labels(bool keeper_view, cv::Mat& out);
  void label_subframe(bool keeper_view, int i);  // realistic: labels agreed over sub-frames
  cv::Mat keeper_labels_, keeper_sub_labels_, keeper_frame_labels_;
  SceneColors keeper_label_colors_;  // numbered by the keeper's colour file
  std::vector<DrawItem> keeper_label_items_;
  vision::VisionResult seen_;
  behavior::TraceEntry trace_;
  robot::MotionRequest request_;
  robot::HeadRequest head_;
  int camera_link_ = -1, head_link_ = -1;
  double dt_ = 0.002;
  long long n_ = 0, max_steps_ = 0, last_tick_ = -1;
  bool done_ = false;
  std::optional<double> aim_y_;   // the policy's latest aim
  bool kicker_finished_ = false;  // the policy has ended its play
  int kicks_seen_ = 0;            // the gait's kicks so far
  bool shot_in_flight_ = false;   // a kick began; the ball has not lain still since
  bool shot_failed_ = false;      // the ball lay still after the last kick (w7), until the next
  std::optional<Eigen::Vector2d> kicked_from_;  // ball (x, y) when the kick began
};

/// Runs one episode on CONTEXT (this thread's EGL context) with SEED: a loop over Episode.
EpisodeResult run_episode(const EpisodeModel& model, std::uint64_t seed, EglContext& context,
                          const EpisodeOptions& options = {});

/// A camera behind and beside the play, looking at the centroid of the kicker (KICKER),
/// the ball (BALL) and the goal mouth (ground positions, field frame).
CameraView overview_camera(const Scenario& scenario, int width, int height,
                           const Eigen::Vector2d& kicker, const Eigen::Vector2d& ball);

/// The head camera's optical frame (OpenCV axes) from the camera link's pose.
Eigen::Isometry3d optical_from_link_pose(const Eigen::Isometry3d& world_from_camera_link);

}  // namespace spotkick::sim
