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
#include "sim/episode/head_camera.hpp"
#include "sim/episode/keeper_agent.hpp"
#include "sim/episode/keeper_agent_policy.hpp"
#include "sim/episode/kicker_policy.hpp"
#include "sim/episode/oracle_percepts.hpp"
#include "sim/episode/penalty_layout.hpp"
#include "sim/episode/percept_source.hpp"
#include "sim/episode/policy_error.hpp"
#include "sim/episode/scene_draw.hpp"
#include "sim/render/render_gl.hpp"
#include "sim/world/world.hpp"

namespace spotkick::sim {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The colour classes' names, in the colour file's order (label images number them).
std::vector<std::string> class_names(const vision::Pipeline& pipeline) {
  std::vector<std::string> names;
  for (const vision::ColorClass& c : pipeline.spec().classes) names.push_back(c.name);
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
void require_classes(const vision::ColorSpec& colors, const std::string& file,
                     const std::vector<std::string>& needed, const Scenario& s) {
  for (const std::string& name : needed)
    if (colors.index_of(name) < 0) {
      const YamlDocument doc = YamlDocument::load(file);
      throw_input_error(file, doc.root_map().at("classes").line(), "classes",
                        "no class named '" + name + "': the " + name + " percept of " + s.name +
                            " (" + s.file + ") needs one");
    }
}

void require_percept_classes(const vision::ColorSpec& colors, const Scenario& s) {
  std::vector<std::string> needed = {"ball", "goal"};
  if (s.keeper.script != KeeperScript::none) needed.push_back("keeper");
  require_classes(colors, s.colors_file, needed, s);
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
  return from_scenario(load_scenario(scenario_path, overrides), scenario_path);
}

EpisodeModel EpisodeModel::from_scenario(Scenario scenario, const std::string& scenario_path) {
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
  std::shared_ptr<const vision::Pipeline> keeper_pipeline;
  if (scenario.keeper.script == KeeperScript::agent) {
    check_agent_keeper_files(scenario.keeper);
    if (scenario.keeper.colors_file == scenario.colors_file) {
      keeper_pipeline = std::make_shared<const vision::Pipeline>(pipeline);  // shares the cube
    } else {
      vision::ColorSpec keeper_colors = vision::load_color_spec(scenario.keeper.colors_file);
      require_classes(keeper_colors, scenario.keeper.colors_file, {"ball"}, scenario);
      keeper_pipeline =
          std::make_shared<const vision::Pipeline>(std::move(keeper_colors), geometry);
    }
  }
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
                      std::move(pipeline), std::move(lens),      std::move(keeper_pipeline)};
}

// ---------------------------------------------------------------------------------------
// Episode: construction

Episode::Episode(const EpisodeModel& model, std::uint64_t seed, EglContext* context,
                 EpisodeOptions options)
    : model_(model), options_(std::move(options)), referee_(model.scenario) {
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
  if (options_.keeper_policy && s.keeper.script == KeeperScript::none)
    throw InputError(s.file + ": key 'keeper': the scenario has no keeper (policy: none), so " +
                     "a keeper policy has no body to drive");
  keeper_ = std::make_unique<KeeperAgent>(s, kicker, model.motions, Rng::split(seed, "keeper"),
                                          options_.keeper_policy);
  result_.keeper.policy = keeper_->present() ? s.keeper.policy : "none";
  keeper_last_y_ = keeper_->pose().translation().y();
  links_ = robot::forward_kinematics(kicker, gait_->joint_angles(), gait_->world_from_root());
  world_ = std::make_unique<World>(s.field, s.goal, s.ball, kicker, links_, keeper_->links());

  view_.intrinsics = s.camera.intrinsics();
  delivery_ = std::make_unique<PerceptDelivery>(s.camera, Rng::split(seed, "frame_drops"));
  // Frames are drawn only when someone needs them: the source, a watcher, the overview or
  // the agent keeper.
  render_ = source_->needs_image() || static_cast<bool>(options_.on_frame);
  const KeeperPolicy* keeper_policy = keeper_->policy();
  const bool keeper_sees = keeper_policy && keeper_policy->needs_camera();
  if (render_ || options_.overview_width > 0 || keeper_sees) {
    if (!context) {
      own_context_ = EglContext::create();
      context = own_context_.get();
    }
    context->make_current();
    if (render_) {
      camera_ = std::make_unique<HeadCamera>(
          s.camera, s.lighting, model.lens, *context, Rng::split(seed, "camera_noise"),
          result_.profile, [this] { return head_draw_list(); },
          [this] { return optical_from_link_pose(links_[camera_link_]); });
      if (options_.labels) camera_->set_after_subframe([this](int i) { label_subframe(false, i); });
    }
    if (keeper_sees) {
      // Its own camera: the scenario's model at its own rate, with its own streams.
      CameraDef def = s.camera;
      def.rate_hz = s.keeper.camera_rate_hz;
      if (def.realistic) def.latency_s = 1.0 / def.rate_hz;  // one of its frames
      keeper_camera_ = std::make_unique<HeadCamera>(
          def, s.lighting, model.lens, *context, Rng::split(seed, "keeper_camera_noise"),
          result_.keeper_profile, [this] { return keeper_draw_list(); },
          [this] { return optical_from_link_pose(keeper_->links()[camera_link_]); });
      keeper_delivery_ =
          std::make_unique<PerceptDelivery>(def, Rng::split(seed, "keeper_frame_drops"));
      if (options_.labels)
        keeper_camera_->set_after_subframe([this](int i) { label_subframe(true, i); });
    }
    if (options_.overview_width > 0)
      overview_ =
          std::make_unique<Renderer>(*context, options_.overview_width, options_.overview_height);
    scene_colors_ = scene_colors(s);
    field_items_ = static_scene(s, scene_colors_);
    if (options_.labels) {
      label_colors_ = label_colors(class_names(model.pipeline));
      label_items_ = static_scene(s, label_colors_);
      if (keeper_camera_) {  // numbered by the keeper's own colour file
        keeper_label_colors_ = label_colors(class_names(*model.keeper_pipeline));
        keeper_label_items_ = static_scene(s, keeper_label_colors_);
      }
    }
  }
  dt_ = 1.0 / s.physics_rate_hz;
  max_steps_ = static_cast<long long>(std::ceil((s.time_limit_s + 1.0) / dt_));
}

Episode::~Episode() = default;

double Episode::time_s() const { return n_ * dt_; }

const cv::Mat& Episode::camera_frame() const {
  static const cv::Mat none;
  return camera_ ? camera_->image() : none;
}

const cv::Mat& Episode::keeper_camera_frame() const {
  static const cv::Mat none;
  return keeper_camera_ ? keeper_camera_->image() : none;
}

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

DynamicScene Episode::dynamic_scene(int skip_link, int keeper_skip) const {
  DynamicScene dyn;
  dyn.ball_position = world_->ball().position;
  dyn.model = &model_.kicker;
  dyn.kicker_links = &links_;
  dyn.skip_link = skip_link;
  dyn.keeper_links = &keeper_->links();
  dyn.keeper_skip_link = keeper_skip;
  return dyn;
}

DrawList Episode::head_draw_list() const {
  return build_draw_list(model_.scenario, field_items_, dynamic_scene(head_link_), scene_colors_);
}

DrawList Episode::keeper_draw_list() const {
  // The keeper's model is the kicker's: the same link index is its head.
  return build_draw_list(model_.scenario, field_items_, dynamic_scene(-1, head_link_),
                         scene_colors_);
}

void Episode::render_phase(double) {
  view_.world_from_camera = optical_from_link_pose(links_[camera_link_]);
  if (camera_) camera_->capture(last_tick_);
}

void Episode::vision_phase(double t) {
  const Clock::time_point t0 = Clock::now();
  const robot::RobotModel& kicker = model_.kicker;
  PerceptInput in;
  in.time_s = t;
  in.image = source_->needs_image() ? &camera_->image() : nullptr;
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
  seen_ = delivery_->deliver(last_tick_, captured_, result_.profile);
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
  // w7 ("failed for shooting") is the referee's word on the robot's last shot: the ball lies
  // still after a kick of its own. A ball bumped into play by a fall is played, not a
  // failed shot, and a kick asked for but not yet begun is a new shot.
  if (in.kicks_done > kicks_seen_) {
    kicks_seen_ = in.kicks_done;
    shot_in_flight_ = true;
  }
  if (shot_in_flight_ && !gait_->kicking() && referee_.ball_dead()) {
    shot_in_flight_ = false;
    shot_failed_ = true;
  }
  if (referee_.outcome())
    in.signal = *referee_.outcome() == Outcome::goal ? behavior::RefereeSignal::goal
                                                     : behavior::RefereeSignal::no_goal;
  else if (referee_.ball_dead() && shot_failed_)
    in.signal = behavior::RefereeSignal::no_goal;  // the shot failed; the ball is in play
  const behavior::BehaviorOutput out = policy_->tick(in);
  if (out.motion.kind == robot::MotionRequest::Kind::kick) shot_failed_ = false;
  kicker_finished_ = out.finished;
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

void Episode::render_labels(bool keeper_view, cv::Mat& out) {
  HeadCamera& camera = keeper_view ? *keeper_camera_ : *camera_;
  const DynamicScene dyn = keeper_view ? dynamic_scene(-1, head_link_) : dynamic_scene(head_link_);
  DrawList list =
      keeper_view ? build_draw_list(model_.scenario, keeper_label_items_, dyn, keeper_label_colors_)
                  : build_draw_list(model_.scenario, label_items_, dyn, label_colors_);
  list.light = flat_lighting();
  list.background_rgb = Eigen::Vector3f::Zero();
  CameraView view = camera.render_view();
  view.world_from_camera =
      optical_from_link_pose((keeper_view ? keeper_->links() : links_)[camera_link_]);
  camera.renderer().render(list, view, label_wide_);
  cv::Mat red;
  cv::extractChannel(label_wide_, red, 0);
  if (red.depth() != CV_8U) red.convertTo(red, CV_8U, 255.0);  // rounds to the label
  if (model_.lens)
    model_.lens->apply_nearest(red, out);
  else
    out = red;
}

void Episode::label_subframe(bool keeper_view, int i) {
  // A pixel keeps its label only when every sub-frame of the exposure shows the same class:
  // where blur or the rolling shutter mixes two objects, it belongs to neither.
  cv::Mat& labels = keeper_view ? keeper_labels_ : labels_;
  cv::Mat& sub = keeper_view ? keeper_sub_labels_ : sub_labels_;
  if (i == 0) {
    render_labels(keeper_view, labels);
    return;
  }
  render_labels(keeper_view, sub);
  labels.setTo(0, sub != labels);
}

void Episode::notify_frame(double t) {
  if (!options_.on_frame) return;
  FrameInfo frame;
  frame.time_s = t;
  frame.world_from_camera = view_.world_from_camera;
  frame.intrinsics = view_.intrinsics;
  frame.ball_position = world_->ball().position;
  frame.keeper_position = keeper_->pose().translation();
  frame.image = &camera_->image();
  if (options_.labels) {
    if (!camera_->realistic()) render_labels(false, labels_);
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
  if (keeper_camera_) {
    frame.keeper_image = &keeper_camera_->image();
    if (options_.labels) frame.keeper_labels = &keeper_frame_labels_;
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

  const BallState before = world_->ball();
  const vision::Percepts* keeper_frame = nullptr;
  if (keeper_camera_) {
    const long long k = static_cast<long long>(std::floor(t * s.keeper.camera_rate_hz + 1e-9));
    if (k != keeper_tick_) keeper_frame = &keeper_sense(t, k);
  }
  t0 = Clock::now();
  Eigen::Vector3d ball_p = before.position, ball_v = before.velocity;
  Eigen::Vector2d kicker_xy = gait_->world_from_root().translation().head<2>();
  if (options_.keeper_truth_garbage) {
    ball_p = ball_v = Eigen::Vector3d::Constant(NAN);
    kicker_xy = Eigen::Vector2d::Constant(NAN);
  }
  keeper_->step(t, dt_, ball_p, ball_v, kicker_xy, keeper_frame, referee_.outcome().has_value());
  world_->set_keeper_links(keeper_->links());
  result_.profile.keeper_s += seconds_since(t0);
  watch_keeper(t, before);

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
    fail(t + dt_, trouble);
    return false;
  }
  BallObservation obs;
  obs.time_s = t + dt_;
  obs.position = ball.position;
  obs.velocity = ball.velocity;
  obs.keeper_contact = world_->ball_touched_keeper();
  obs.kicker_contact = world_->ball_touched_kicker();
  obs.kicker_finished = kicker_finished_;
  if (keeper_->present()) obs.keeper_xy = keeper_->pose().translation().head<2>();
  referee_.observe(obs);
  result_.profile.referee_s += seconds_since(t0);
  // The realistic cameras' sub-frames due by now, from the state the step left.
  if (camera_) camera_->expose_until(t + dt_);
  if (keeper_camera_) keeper_camera_->expose_until(t + dt_);
  return true;
}

const vision::Percepts& Episode::keeper_sense(double t, long long k) {
  keeper_tick_ = k;
  keeper_camera_->capture(k);
  if (options_.labels) {
    // The labels of the frame just developed (the next exposure starts its own).
    if (keeper_camera_->realistic())
      keeper_labels_.copyTo(keeper_frame_labels_);
    else
      render_labels(true, keeper_frame_labels_);
  }
  const Clock::time_point t0 = Clock::now();
  vision::VisionResult captured;
  // Down on the carpet its kinematics no longer give its camera's pose: nothing is seen.
  if (!keeper_->diving()) {
    vision::CameraModel camera;
    camera.intrinsics = view_.intrinsics;
    camera.parent_from_camera = keeper_->camera_in_robot();
    captured = model_.keeper_pipeline->process(keeper_camera_->image(), camera, t);
    ++result_.keeper_profile.frames_classified;
  }
  keeper_seen_ = keeper_delivery_->deliver(k, captured, result_.keeper_profile).percepts;
  result_.keeper_profile.vision_s += seconds_since(t0);
  return keeper_seen_;
}

void Episode::watch_keeper(double t, const BallState& before) {
  if (!keeper_->present()) return;
  const double y = keeper_->pose().translation().y();
  KeeperRecord& k = result_.keeper;
  if (!in_play_since_ && ball_in_play(before.position.head<2>(), model_.scenario.ball.spot))
    in_play_since_ = t;
  if (keeper_->diving() && !k.dived) {
    k.dived = true;
    k.dive_side = keeper_->dive_toward_plus_y() ? "left" : "right";
  }
  if (in_play_since_ && !k.reaction_s) {
    // Toward the ball: toward where its straight line crosses the goal line now.
    const Eigen::Vector3d& p = before.position;
    const Eigen::Vector3d& v = before.velocity;
    const double line = model_.scenario.goal_line_x();
    const double cross = v.x() > 1e-6 ? p.y() + v.y() / v.x() * (line - p.x()) : p.y();
    const double vy = (y - keeper_last_y_) / dt_;
    if (k.dived || (std::abs(vy) > kKeeperMoveMps && vy * (cross - keeper_last_y_) > 0))
      k.reaction_s = t + dt_ - *in_play_since_;
  }
  keeper_last_y_ = y;
  if (options_.keep_trace && keeper_->policy()) {
    const behavior::TraceEntry* e = keeper_->policy()->last_trace();
    if (e && (result_.keeper_trace.empty() || result_.keeper_trace.back().time_s != e->time_s))
      result_.keeper_trace.push_back(*e);
  }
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
  try {
    advance();
  } catch (const PolicyError& e) {
    fail(n_ * dt_, std::string("policy error: ") + e.what());
  }
}

void Episode::fail(double t, const std::string& why) {
  result_.error = why + " at t=" + std::to_string(t) + " s";
  result_.outcome = Outcome::error;
  result_.ball_end = world_->ball().position;
  result_.sim_time_s = t;
  result_.shot = referee_.record();
  done_ = true;
}

void Episode::advance() {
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
