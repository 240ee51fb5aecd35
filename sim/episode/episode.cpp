#include "sim/episode/episode.hpp"

#include <chrono>
#include <cmath>
#include <opencv2/core.hpp>

#include "behavior/behavior_params.hpp"
#include "behavior/penalty_behavior.hpp"
#include "common/angles.hpp"
#include "common/error.hpp"
#include "common/rng.hpp"
#include "common/yaml_reader.hpp"
#include "robot/gait_player.hpp"
#include "robot/kinematics.hpp"
#include "sim/episode/keeper_agent.hpp"
#include "sim/episode/kicker_policy.hpp"
#include "sim/episode/oracle_percepts.hpp"
#include "sim/episode/penalty_layout.hpp"
#include "sim/episode/percept_source.hpp"
#include "sim/episode/scene_draw.hpp"
#include "sim/render/render_gl.hpp"
#include "sim/world/world.hpp"

namespace spotkick::sim {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Adds seeded Gaussian noise of SIGMA levels to every channel.
void add_noise(cv::Mat& rgb, double sigma, Rng& rng) {
  for (int y = 0; y < rgb.rows; ++y) {
    unsigned char* row = rgb.ptr<unsigned char>(y);
    for (int i = 0; i < rgb.cols * 3; ++i) {
      const double v = row[i] + sigma * rng.normal();
      row[i] = static_cast<unsigned char>(std::clamp(std::lround(v), 0L, 255L));
    }
  }
}

// The colour classes' names, in the colour file's order (label images number them).
std::vector<std::string> class_names(const EpisodeModel& model) {
  std::vector<std::string> names;
  for (const vision::ColorClass& c : model.pipeline.spec().classes) names.push_back(c.name);
  return names;
}

// Empty when the state is sane, else what is wrong with it.
std::string numerical_trouble(const BallState& ball, const Eigen::Isometry3d& root) {
  if (!ball.position.allFinite() || !ball.velocity.allFinite()) return "ball state is not finite";
  if (ball.velocity.norm() > 50.0) return "ball speed exploded (> 50 m/s)";
  if (ball.position.norm() > 1000.0) return "ball left the world (> 1 km)";
  if (!root.matrix().allFinite()) return "kicker pose is not finite";
  return "";
}

// The colour classes the episode's percepts come from: ball and goal always (the kicker
// aims from the posts), keeper when there is one. A missing class would make that percept
// silently never seen.
void require_percept_classes(const vision::ColorSpec& colors, const Scenario& s) {
  std::vector<std::string> needed = {"ball", "goal"};
  if (s.keeper.script != KeeperScript::none) needed.push_back("keeper");
  for (const std::string& name : needed)
    if (colors.index_of(name) < 0) {
      const YamlDocument doc = YamlDocument::load(s.colors_file);
      throw_input_error(s.colors_file, doc.root_map().at("classes").line(), "classes",
                        "no class named '" + name + "': the " + name + " percept of " + s.name +
                            " (" + s.file + ") needs one");
    }
}

}  // namespace

Eigen::Isometry3d optical_from_link_pose(const Eigen::Isometry3d& world_from_camera_link) {
  Eigen::Matrix3d link_from_optical;
  link_from_optical << 0, 0, 1,  //
      -1, 0, 0,                  //
      0, -1, 0;
  Eigen::Isometry3d t = world_from_camera_link;
  t.linear() = world_from_camera_link.linear() * link_from_optical;
  return t;
}

CameraView overview_camera(const Scenario& s, int width, int height, const Eigen::Vector2d& kicker,
                           const Eigen::Vector2d& ball) {
  // Looks at the centroid of kicker, ball and goal mouth from behind and beside it, so the
  // walk, the kick and the keeper stay in view as the play moves.
  const Eigen::Vector2d play = (kicker + ball + Eigen::Vector2d(s.goal_line_x(), 0.0)) / 3.0;
  const Eigen::Vector3d at(play.x() + 0.3, 0.5 * play.y(), 0.2);
  const Eigen::Vector3d eye = at + Eigen::Vector3d(-3.1, -2.6, 2.0);
  const Eigen::Vector3d z = (at - eye).normalized();                         // optical axis
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();  // image right
  const Eigen::Vector3d y = z.cross(x);                                      // image down
  CameraView view;
  view.intrinsics = vision::CameraIntrinsics::from_hfov(width, height, 60.0 * M_PI / 180.0);
  view.world_from_camera.linear().col(0) = x;
  view.world_from_camera.linear().col(1) = y;
  view.world_from_camera.linear().col(2) = z;
  view.world_from_camera.translation() = eye;
  return view;
}

namespace {

// Height of the camera link standing (pelvis at HIP_HEIGHT_M, every joint at zero).
double standing_camera_height(const robot::RobotModel& kicker, double hip_height_m) {
  Eigen::Isometry3d world_from_root = Eigen::Isometry3d::Identity();
  world_from_root.translation().z() = hip_height_m;
  const robot::JointAngles zero(kicker.joints().size(), 0.0);
  return robot::forward_kinematics(kicker, zero, world_from_root)[kicker.link_index("camera")]
      .translation()
      .z();
}

}  // namespace

EpisodeModel EpisodeModel::load(const std::string& scenario_path,
                                const ScenarioOverrides& overrides) {
  Scenario scenario = load_scenario(scenario_path, overrides);
  robot::RobotModel kicker = robot::RobotModel::load(scenario.kicker.urdf);
  for (const char* link : {"camera", "head"})
    if (kicker.link_index(link) < 0)
      throw InputError(scenario.kicker.urdf + ": the kicker needs a link named '" + link + "'");
  robot::MotionLibrary motions = robot::MotionLibrary::load(scenario.kicker.motions_dir, kicker);
  check_penalty_layout(scenario, kicker, motions);
  behavior::Automaton automaton = behavior::Automaton::load(scenario.behavior_file);
  behavior::BehaviorParams params = behavior::load_behavior_params(scenario.kicker.params_file);
  params.foot_y_m = robot::LegGeometry::from_model(kicker, 'l').hip_in_root.y();
  params.camera_height_m = standing_camera_height(kicker, scenario.kicker.gait.hip_height_m);
  const robot::KickZone& zone = params.kick_zone = scenario.kicker.profile.kick_zone;
  // The error-aware planner knows its body's execution error.
  params.shot.direction_sd_rad = scenario.kicker.gait.kick_direction_sd_rad;
  params.shot.speed_rel_sd = scenario.kicker.gait.kick_speed_rel_sd;
  params.shot.zone_yaw_rad = zone.stop_fraction * zone.tol_yaw_rad;
  // Every state needs its option: found now, not as an error outcome of every episode.
  const behavior::PenaltyBehavior check(automaton, field_info_of(scenario), params);
  vision::SceneGeometry geometry;
  geometry.ball_radius_m = scenario.ball.radius_m;
  vision::ColorSpec colors = vision::load_color_spec(scenario.colors_file);
  if (!scenario.perception.oracle) require_percept_classes(colors, scenario);
  vision::Pipeline pipeline(std::move(colors), geometry);
  std::shared_ptr<const LensRemap> lens;
  if (scenario.camera.realistic) {
    try {
      lens = std::make_shared<const LensRemap>(scenario.camera.intrinsics(),
                                               scenario.camera.render_scale);
    } catch (const InputError& e) {
      throw_input_error(scenario.file, scenario.section_line("camera"), "camera.distortion",
                        e.what());
    }
  }
  return EpisodeModel{scenario_path,       std::move(scenario),  std::move(kicker),
                      std::move(motions),  std::move(automaton), params,
                      std::move(pipeline), std::move(lens)};
}

// ---------------------------------------------------------------------------------------
// Episode: construction

Episode::Episode(const EpisodeModel& model, std::uint64_t seed, EglContext* context,
                 EpisodeOptions options)
    : model_(model),
      options_(std::move(options)),
      referee_(model.scenario),
      noise_rng_(Rng::split(seed, "camera_noise")),
      drop_rng_(Rng::split(seed, "frame_drops")) {
  const Scenario& s = model.scenario;
  const robot::RobotModel& kicker = model.kicker;
  // Checked when the model was loaded; looked up once, not every tick.
  camera_link_ = kicker.link_index("camera");
  head_link_ = kicker.link_index("head");
  result_.scenario = s.name;
  result_.seed = seed;
  result_.robot_profile = s.kicker.profile.name;
  // The factories were checked when the model was loaded.
  source_ = find_percept_source(s.perception.source)(model, seed);
  policy_ = options_.policy
                ? options_.policy
                : std::shared_ptr<KickerPolicy>(find_kicker_policy(s.kicker.policy)(model, seed));
  gait_ = std::make_unique<robot::GaitPlayer>(kicker, s.kicker.gait, s.kicker.start,
                                              Rng::split(seed, "gait_slip"), &model.motions);
  gait_->set_kick_rng(Rng::split(seed, "kick_error"));
  gait_->set_fall_rng(Rng::split(seed, "falls"));
  keeper_ = std::make_unique<KeeperAgent>(s, kicker, model.motions, Rng::split(seed, "keeper"));
  links_ = robot::forward_kinematics(kicker, gait_->joint_angles(), gait_->world_from_root());
  world_ = std::make_unique<World>(s.field, s.goal, s.ball, kicker, links_, keeper_->links());

  view_.intrinsics = s.camera.intrinsics();
  render_view_.intrinsics = view_.intrinsics;
  // Frames are drawn only when someone needs them: the source, a watcher or the overview.
  render_ = source_->needs_image() || static_cast<bool>(options_.on_frame);
  if (render_ || options_.overview_width > 0) {
    if (!context) {
      own_context_ = EglContext::create();
      context = own_context_.get();
    }
    context->make_current();
    if (render_ && model.lens) {
      render_view_.intrinsics = model.lens->source();
      sensor_ = std::make_unique<Sensor>(s.camera.sensor, s.camera.width, s.camera.height);
      const std::shared_ptr<const LensRemap> lens = model.lens;
      sensor_->set_optics(lens->source().width, lens->source().height,
                          lens->camera_row_of_source_row(),
                          [lens](const cv::Mat& in, cv::Mat& out) { lens->apply(in, out); });
      subframe_times_ = sensor_->begin_frame(0.0).times_s;
    }
    // The realistic camera's sensor takes linear light, unclipped.
    renderer_ = std::make_unique<Renderer>(*context, render_view_.intrinsics.width,
                                           render_view_.intrinsics.height, RenderMode::fast,
                                           sensor_ ? PixelFormat::linear_float : PixelFormat::rgb8);
    if (options_.overview_width > 0)
      overview_ =
          std::make_unique<Renderer>(*context, options_.overview_width, options_.overview_height);
    scene_colors_ = scene_colors(s);
    field_items_ = static_scene(s, scene_colors_);
    if (options_.labels) {
      label_colors_ = label_colors(class_names(model));
      label_items_ = static_scene(s, label_colors_);
    }
  }
  dt_ = 1.0 / s.physics_rate_hz;
  max_steps_ = static_cast<long long>(std::ceil((s.time_limit_s + 1.0) / dt_));
}

Episode::~Episode() = default;

double Episode::time_s() const { return n_ * dt_; }

long long Episode::tick_of(long long n) const {
  return static_cast<long long>(std::floor(n * dt_ * model_.scenario.camera.rate_hz + 1e-9));
}

EpisodeTruth Episode::truth() const {
  EpisodeTruth t;
  t.ball_position = world_->ball().position;
  t.ball_velocity = world_->ball().velocity;
  t.kicker_root = gait_->world_from_root();
  t.keeper_pose = keeper_->pose();
  t.keeper_present = keeper_->present();
  return t;
}

// ---------------------------------------------------------------------------------------
// Episode: the control tick's phases

DynamicScene Episode::dynamic_scene(int skip_link) const {
  DynamicScene dyn;
  dyn.ball_position = world_->ball().position;
  dyn.model = &model_.kicker;
  dyn.kicker_links = &links_;
  dyn.skip_link = skip_link;
  dyn.keeper_links = &keeper_->links();
  return dyn;
}

DrawList Episode::head_draw_list() const {
  return build_draw_list(model_.scenario, field_items_, dynamic_scene(head_link_), scene_colors_);
}

void Episode::render_subframe(int i) {
  Clock::time_point t0 = Clock::now();
  CameraView view = render_view_;
  view.world_from_camera = optical_from_link_pose(links_[camera_link_]);
  renderer_->render(head_draw_list(), view, wide_);
  ++result_.profile.subframes_rendered;
  result_.profile.render_s += seconds_since(t0);
  t0 = Clock::now();
  sensor_->add_subframe(i, wide_,
                        model_.scenario.lighting.level_at(subframe_times_[static_cast<size_t>(i)]));
  if (options_.labels) label_subframe(i);
  result_.profile.camera_s += seconds_since(t0);
}

void Episode::render_phase(double) {
  view_.world_from_camera = optical_from_link_pose(links_[camera_link_]);
  if (!render_) return;
  if (sensor_) {
    // The sub-frames not yet taken during the physics steps (the last is due now).
    while (next_subframe_ < subframe_times_.size())
      render_subframe(static_cast<int>(next_subframe_++));
    const Clock::time_point t0 = Clock::now();
    if (result_.profile.frames_rendered == 0) sensor_->settle();  // the camera was on before
    const double period_s = 1.0 / model_.scenario.camera.rate_hz;
    sensor_->develop(noise_rng_, period_s, image_);
    subframe_times_ = sensor_->begin_frame((last_tick_ + 1) * period_s).times_s;
    next_subframe_ = 0;
    ++result_.profile.frames_rendered;
    result_.profile.camera_s += seconds_since(t0);
    return;
  }
  const Clock::time_point t0 = Clock::now();
  renderer_->render(head_draw_list(), view_, image_);
  ++result_.profile.frames_rendered;
  ++result_.profile.subframes_rendered;
  const double sigma = model_.scenario.camera.noise_sigma;
  if (sigma > 0) add_noise(image_, sigma, noise_rng_);
  result_.profile.render_s += seconds_since(t0);
}

void Episode::deliver() {
  const CameraDef& c = model_.scenario.camera;
  // Nominal frame times (tick k at k / rate), so a latency of one frame is exactly one tick
  // although ticks fall on the physics step grid.
  const double nominal = last_tick_ / c.rate_hz;
  if (c.drop_rate > 0 && drop_rng_.uniform() < c.drop_rate)
    ++result_.profile.frames_dropped;
  else
    in_flight_.push_back({nominal + c.latency_s, captured_});
  seen_ = vision::VisionResult{};
  while (!in_flight_.empty() && in_flight_.front().arrives_s <= nominal + 1e-9) {
    seen_ = std::move(in_flight_.front().result);
    in_flight_.pop_front();
  }
}

void Episode::vision_phase(double t) {
  const Clock::time_point t0 = Clock::now();
  const robot::RobotModel& kicker = model_.kicker;
  PerceptInput in;
  in.time_s = t;
  in.image = source_->needs_image() ? &image_ : nullptr;
  // The camera pose the robot knows (its own kinematics, robot frame) and the true one.
  const std::vector<Eigen::Isometry3d> own =
      robot::forward_kinematics(kicker, gait_->joint_angles(), gait_->robot_from_root());
  in.camera_in_robot.intrinsics = view_.intrinsics;
  in.camera_in_robot.parent_from_camera = optical_from_link_pose(own[camera_link_]);
  in.camera_in_world.intrinsics = view_.intrinsics;
  in.camera_in_world.parent_from_camera = view_.world_from_camera;
  in.world_from_robot = gait_->pose().to_isometry();
  in.truth.ball = world_->ball().position;
  in.truth.keeper = keeper_->pose().translation();
  in.truth.keeper_present = keeper_->present();
  in.truth.keeper_half_width_m = keeper_->half_width_m();
  in.truth.keeper_height_m = keeper_->height_m();
  // Down on the carpet the robot knows it (its IMU) and discards what its camera sees: the
  // pose its kinematics give the camera is an upright one.
  if (gait_->fallen()) {
    captured_ = vision::VisionResult{};
  } else {
    captured_ = source_->perceive(in);
    if (in.image) ++result_.profile.frames_classified;
  }
  deliver();
  result_.profile.vision_s += seconds_since(t0);
}

void Episode::behavior_phase(double t) {
  const Clock::time_point t0 = Clock::now();
  behavior::BehaviorInput in;
  in.time_s = t;
  in.percepts = seen_.percepts;
  in.odometry = gait_->odometry();
  in.kicking = gait_->kicking();
  in.kicks_done = gait_->kicks_done();
  in.velocity = gait_->velocity();
  in.fallen = gait_->fallen();
  if (referee_.outcome())
    in.signal = *referee_.outcome() == Outcome::goal ? behavior::RefereeSignal::goal
                                                     : behavior::RefereeSignal::no_goal;
  const behavior::BehaviorOutput out = policy_->tick(in);
  request_ = out.motion;
  head_ = out.head;
  if (out.aim_y_m) aim_y_ = out.aim_y_m;
  trace_ = out.trace;
  trace_.fallen = in.fallen;
  ++result_.trace_len;
  result_.final_state = out.trace.state_path;
  if (options_.keep_trace) result_.trace.push_back(trace_);
  result_.profile.behavior_s += seconds_since(t0);
}

void Episode::render_labels(cv::Mat& out) {
  DrawList list =
      build_draw_list(model_.scenario, label_items_, dynamic_scene(head_link_), label_colors_);
  list.light = flat_lighting();
  list.background_rgb = Eigen::Vector3f::Zero();
  CameraView view = render_view_;
  view.world_from_camera = optical_from_link_pose(links_[camera_link_]);
  renderer_->render(list, view, wide_);
  cv::Mat red;
  cv::extractChannel(wide_, red, 0);
  if (red.depth() != CV_8U) red.convertTo(red, CV_8U, 255.0);  // rounds to the label
  if (model_.lens)
    model_.lens->apply_nearest(red, out);
  else
    out = red;
}

void Episode::label_subframe(int i) {
  // A pixel keeps its label only when every sub-frame of the exposure shows the same class:
  // where blur or the rolling shutter mixes two objects, it belongs to neither.
  if (i == 0) {
    render_labels(labels_);
    return;
  }
  render_labels(sub_labels_);
  labels_.setTo(0, sub_labels_ != labels_);
}

void Episode::notify_frame(double t) {
  if (!options_.on_frame) return;
  FrameInfo frame;
  frame.time_s = t;
  frame.world_from_camera = view_.world_from_camera;
  frame.intrinsics = view_.intrinsics;
  frame.ball_position = world_->ball().position;
  frame.keeper_position = keeper_->pose().translation();
  frame.image = &image_;
  if (options_.labels) {
    if (!sensor_) render_labels(labels_);
    frame.labels = &labels_;
  }
  if (overview_) {
    const DynamicScene dyn = dynamic_scene(-1);  // the overview shows the kicker's head
    const CameraView view = overview_camera(
        model_.scenario, options_.overview_width, options_.overview_height,
        gait_->world_from_root().translation().head<2>(), dyn.ball_position.head<2>());
    overview_->render(build_draw_list(model_.scenario, field_items_, dyn, scene_colors_), view,
                      overview_image_);
    frame.overview = &overview_image_;
  }
  frame.vision = &captured_;
  frame.trace = &trace_;
  options_.on_frame(frame);
}

// ---------------------------------------------------------------------------------------
// Episode: one physics step (gait, keeper, physics, referee)

bool Episode::physics_step(double t) {
  const Scenario& s = model_.scenario;
  Clock::time_point t0 = Clock::now();
  gait_->step(dt_, request_, head_);
  links_ =
      robot::forward_kinematics(model_.kicker, gait_->joint_angles(), gait_->world_from_root());
  world_->set_kicker_links(links_);
  result_.profile.gait_s += seconds_since(t0);
  result_.falls = gait_->falls();
  watch_kick();

  t0 = Clock::now();
  const BallState before = world_->ball();
  keeper_->step(t, dt_, before.position, before.velocity,
                gait_->world_from_root().translation().head<2>());
  world_->set_keeper_links(keeper_->links());
  result_.profile.keeper_s += seconds_since(t0);

  t0 = Clock::now();
  world_->step(dt_);
  if (s.fault_corrupt_ball_at_s >= 0 && t < s.fault_corrupt_ball_at_s &&
      t + dt_ >= s.fault_corrupt_ball_at_s)
    world_->set_ball(Eigen::Vector3d::Constant(NAN), Eigen::Vector3d::Constant(NAN));
  result_.profile.physics_s += seconds_since(t0);

  t0 = Clock::now();
  const BallState ball = world_->ball();
  // Numerical trouble ends the episode with its reason instead of poisoning the result.
  const std::string trouble = numerical_trouble(ball, gait_->world_from_root());
  if (!trouble.empty()) {
    ++result_.warnings;
    result_.error = trouble + " at t=" + std::to_string(t + dt_) + " s";
    result_.outcome = Outcome::error;
    result_.ball_end = ball.position;
    result_.sim_time_s = t + dt_;
    result_.shot = referee_.record();
    return false;
  }
  BallObservation obs;
  obs.time_s = t + dt_;
  obs.position = ball.position;
  obs.velocity = ball.velocity;
  obs.keeper_contact = world_->ball_touched_keeper();
  if (keeper_->present()) obs.keeper_xy = keeper_->pose().translation().head<2>();
  referee_.observe(obs);
  result_.profile.referee_s += seconds_since(t0);
  // The realistic camera's sub-frames due by now, from the state the step left.
  if (sensor_)
    while (next_subframe_ < subframe_times_.size() &&
           subframe_times_[next_subframe_] <= t + dt_ + 1e-9)
      render_subframe(static_cast<int>(next_subframe_++));
  return true;
}

void Episode::watch_kick() {
  // Every physics step: return before reading the ball unless there is something to record.
  if (kicked_from_ ? result_.kick_direction_error_deg || !result_.aim : !gait_->kicking()) return;
  const Eigen::Vector2d ball = world_->ball().position.head<2>();
  if (!kicked_from_) {
    kicked_from_ = ball;
    if (aim_y_) result_.aim = Eigen::Vector2d(*aim_y_, model_.scenario.ball.radius_m);
    return;
  }
  const Eigen::Vector2d moved = ball - *kicked_from_;
  if (moved.norm() < kKickHeadingM) return;
  const Eigen::Vector2d to_aim =
      Eigen::Vector2d(model_.scenario.goal_line_x(), result_.aim->x()) - *kicked_from_;
  const double error = std::atan2(moved.y(), moved.x()) - std::atan2(to_aim.y(), to_aim.x());
  result_.kick_direction_error_deg = wrap_angle(error) * 180.0 / M_PI;
}

// ---------------------------------------------------------------------------------------
// Episode: step, finish

void Episode::step() {
  if (done_) return;
  if (n_ >= max_steps_) return finish();
  // A control tick at step n_.
  const double t = n_ * dt_;
  last_tick_ = tick_of(n_);
  render_phase(t);
  vision_phase(t);
  const bool signalled = referee_.outcome().has_value();  // this tick shows the decision
  behavior_phase(t);
  notify_frame(t);
  if (signalled) return finish();
  if (options_.max_ticks >= 0 && static_cast<long long>(result_.trace_len) >= options_.max_ticks) {
    // Stopped by the caller: its own outcome at the time it stopped, not a timeout.
    result_.outcome = referee_.outcome().value_or(Outcome::stopped);
    result_.ball_end = world_->ball().position;
    result_.sim_time_s = referee_.decided_at().value_or(t);
    result_.shot = referee_.record();
    done_ = true;
    return;
  }
  // The physics steps up to the next tick; once decided, time runs on to the next tick
  // without physics so the behaviour is shown the decision.
  do {
    if (!referee_.outcome() && !physics_step(n_ * dt_)) {
      done_ = true;
      return;
    }
    ++n_;
  } while (n_ < max_steps_ && tick_of(n_) == last_tick_);
  if (n_ >= max_steps_) finish();
}

void Episode::finish() {
  const Scenario& s = model_.scenario;
  result_.outcome = referee_.outcome().value_or(Outcome::timeout);
  result_.ball_end = world_->ball().position;
  result_.sim_time_s = referee_.decided_at().value_or(s.time_limit_s);
  result_.shot = referee_.record();
  done_ = true;
}

EpisodeResult run_episode(const EpisodeModel& model, std::uint64_t seed, EglContext& context,
                          const EpisodeOptions& options) {
  Episode episode(model, seed, &context, options);
  while (!episode.done()) episode.step();
  return episode.result();
}

}  // namespace spotkick::sim
