// A scenario: everything one episode is built from, read from a YAML file (keys documented
// in assets/scenarios/README.md). Immutable once loaded; SI units inside (degrees in the
// file are converted at load). Defaults follow the RoboCup Humanoid KidSize laws (2025).
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>

#include "robot/gait_params.hpp"
#include "robot/pose2.hpp"
#include "robot/robot_profile.hpp"
#include "sim/camera/sensor.hpp"
#include "sim/world/pitch.hpp"
#include "vision/camera_model.hpp"

namespace spotkick::sim {

struct KickerDef {
  std::string urdf;         ///< path, resolved against the scenario's folder
  std::string motions_dir;  ///< keyframe motion files (assets/motions by default)
  std::string params_file;  ///< behaviour thresholds (assets/behavior/params.yaml)
  robot::Pose2 start{2.0, 0.0, 0.0};
  /// The robot profile (kicker.profile, default kidsize) with the scenario's `profile:`
  /// overrides applied; `gait` is its gait.
  robot::RobotProfile profile;
  robot::GaitParams gait;
  std::string policy = "automaton";  ///< a registered KickerPolicy (sim/episode/kicker_policy.hpp)
};

/// A file named per camera model (`colors:`, `keeper.colors`); empty where none is named.
struct PerCameraFiles {
  std::string realistic, ideal;
  const std::string& of(bool realistic_camera) const {
    return realistic_camera ? realistic : ideal;
  }
};

/// The shipped keeper policies, and `custom` for one registered by a program.
enum class KeeperScript { none, static_pose, sway, random_walk, track_ball, dive, agent, custom };

struct KeeperDef {
  KeeperScript script = KeeperScript::static_pose;
  std::string policy =
      "static";      ///< a registered KeeperPolicy (sim/episode/keeper_policy.hpp) or "none"
  double y_m = 0.0;  ///< static position / sway centre on the goal line
  double amplitude_m = 0.6;        ///< sway
  double period_s = 4.0;           ///< sway
  double phase_rad = 0.0;          ///< sway
  double speed_mps = 0.2;          ///< random_walk
  double reaction_delay_s = 0.3;   ///< track_ball, dive
  double max_speed_mps = 0.3;      ///< track_ball
  double noise_m = 0.05;           ///< track_ball: std-dev of the seen ball y
  double dive_speed_mps = 1.5;     ///< dive
  double reaction_jitter_s = 0.0;  ///< dive: std-dev of the seeded per-episode reaction delay
  // The agent keeper (policy `agent`): its camera is the scenario's camera model at its own
  // rate; its vision, automaton and thresholds are its own files (resolved paths).
  double camera_rate_hz = 30.0;
  std::string colors_file;          ///< keeper.colors for this camera; default: the scenario's
  PerCameraFiles colors_by_camera;  ///< keeper.colors per camera model, as given
  std::string behavior_file;        ///< keeper.behavior; default assets/behavior/keeper.yaml
  std::string params_file;          ///< keeper.params; default assets/behavior/keeper_params.yaml
};

/// The kicker's head camera. `model: realistic` (the default) is a lens with distortion,
/// a rolling-shutter sensor with motion blur, shot and read noise, auto exposure and white
/// balance, latency and dropped frames (sim/camera/); `model: ideal` is the first version's
/// flat pinhole: every frame exact, delivered in the tick it was taken. Defaults and their
/// sources: assets/scenarios/README.md, docs/perception.md.
struct CameraDef {
  bool realistic = true;                 ///< model: realistic | ideal
  int width = 320;                       ///< px
  int height = 240;                      ///< px
  double hfov_rad = 1.0471975511965976;  ///< 60 degrees, of the pinhole (fx = 277 px at 320)
  double rate_hz = 30.0;
  double noise_sigma = 0.0;  ///< ideal camera only: Gaussian pixel noise, 8-bit levels
  /// Brown-Conrady coefficients; zero for the ideal camera.
  vision::LensDistortion distortion{-0.30, 0.10, 0.0005, -0.0003, 0.0};
  SensorParams sensor;
  double latency_s = -1.0;  ///< capture to behaviour; negative: one frame period
  double drop_rate = 0.01;  ///< share of frames lost on the way
  /// The renderer draws the lens' wider pinhole at this fraction of the focal length
  /// (sim/camera/lens_remap.hpp): a speed setting, not a property of the camera.
  double render_scale = 0.8;

  /// The delivered image's intrinsics (the lens included).
  vision::CameraIntrinsics intrinsics() const;
};

/// Where percepts come from: a registered PerceptSource by name (sim/episode/percept_source.hpp):
/// "vision" (the rendered camera through the paper's vision) or "oracle" (ground truth).
struct PerceptionDef {
  std::string source = "vision";
  bool oracle = false;             ///< source == "oracle"
  double oracle_noise_rel = 0.02;  ///< position std-dev / distance
  double oracle_miss_rate = 0.0;
};

/// A cloud passing over a hall's skylights (or a lamp dimming): the light level falls to
/// 1 - depth and back, as 1 - depth sin^2(pi (t - at) / duration), over [at, at + duration].
struct CloudDef {
  double at_s = -1.0;  ///< negative: no cloud
  double duration_s = 4.0;
  double depth = 0.5;
};

struct LightingDef {
  std::string profile = "uniform";  ///< uniform, bright, dim, spot
  double color_temperature_k = 6500.0;
  CloudDef cloud;
  /// The light level at T_S relative to the profile's (1 without a cloud).
  double level_at(double t_s) const;
};

/// How the world looks (the scenario's `scene:` section). The realistic look draws textured
/// turf with mowing stripes, worn lines, soft shadows under the robots and the ball, and a
/// venue around the field (boards, walls, spectators, an orange cone that is not a ball); the
/// plain look the flat colours of the first version. The look follows the camera model
/// unless `look:` is given (realistic camera: realistic look; ideal camera: plain). Every
/// figure below is an estimate, not a measurement (docs/realism.md says so and
/// docs/perception.md measures what each does to the vision).
struct SceneDef {
  bool realistic = true;       ///< look: realistic | plain
  bool white_goals = false;    ///< goals: yellow (the paper's) | white (Humanoid League since 2015)
  double turf_grain = 0.10;    ///< albedo contrast of the turf's 1.7 cm grain
  double turf_patches = 0.06;  ///< ... of its 0.4 m patches (wear, pile direction)
  double stripe_contrast = 0.05;  ///< ... of the mowing stripes
  double stripe_width_m = 0.5;    ///< a football pitch's 18 stripes scaled to the field
  double line_wear = 0.5;         ///< the most turf shows through the paint
  double shadow_depth = 0.7;      ///< share of the direct light a shadow removes
  bool venue = true;              ///< boards, walls, spectators and the cone around the field
};

/// The referee's rules (the scenario's `referee:` section; sim/episode/referee.hpp).
struct RefereeDef {
  /// The first version's rule: the trial ends as soon as the ball is at rest anywhere
  /// (no second touch).
  bool one_touch = false;
};

struct Scenario {
  std::string name;  ///< file stem unless the file says otherwise
  std::string file;  ///< where it was read from
  FieldDef field;
  GoalDef goal;
  BallDef ball;
  KickerDef kicker;
  KeeperDef keeper;
  CameraDef camera;
  LightingDef lighting;
  SceneDef scene;
  PerceptionDef perception;
  RefereeDef referee;
  double physics_rate_hz = 500.0;
  double time_limit_s = 60.0;
  /// Fault injection for testing error handling: the ball's state becomes NaN at this time
  /// (key fault.corrupt_ball_at_s; negative: never).
  double fault_corrupt_ball_at_s = -1.0;
  /// Line of each top-level section in the file (for errors found after loading).
  std::map<std::string, int> section_lines;
  int section_line(const std::string& section) const {
    const auto it = section_lines.find(section);
    return it == section_lines.end() ? 0 : it->second;
  }
  std::string colors_file;  ///< resolved path: `colors:` (one file, or one per camera model)
  PerCameraFiles colors_by_camera;  ///< `colors:` as given (resolved; empty where not named)
  std::string behavior_file;        ///< resolved path

  double goal_line_x() const { return sim::goal_line_x(field); }
};

/// What a command line may replace in every scenario it runs (compare variants without
/// editing files). Paths are the caller's (relative to the working directory).
struct ScenarioOverrides {
  std::string behavior_table;  ///< the automaton table (behavior:)
  std::string params_file;     ///< the behaviour's thresholds (kicker.params)
  std::string robot_profile;   ///< a shipped profile's name or a .yaml path (kicker.profile);
                               ///< the scenario's own profile: overrides still apply on top
  std::string camera_model;    ///< "realistic" or "ideal" (camera.model): the scenario's
                               ///< other camera keys must suit it
};

/// Whether KEEPER stays inside a goal GOAL_WIDTH_M wide: |y_m|, plus the amplitude of a
/// sway or a random walk, within half the width (no keeper always fits).
bool keeper_fits_goal(const KeeperDef& keeper, double goal_width_m);

/// Reads and validates PATH; throws InputError naming file, line and key.
Scenario load_scenario(const std::string& path, const ScenarioOverrides& overrides = {});
/// Same from text; relative asset paths resolve against BASE_DIR.
Scenario parse_scenario(const std::string& yaml_text, const std::string& file_name,
                        const std::string& base_dir, const ScenarioOverrides& overrides = {});

}  // namespace spotkick::sim
