#include "sim/episode.hpp"

#include <chrono>
#include <cmath>

#include "behavior/penalty_behavior.hpp"
#include "common/error.hpp"
#include "common/rng.hpp"
#include "common/yaml_reader.hpp"
#include "robot/gait_player.hpp"
#include "robot/kinematics.hpp"
#include "sim/keeper_agent.hpp"
#include "sim/oracle_percepts.hpp"
#include "sim/penalty_layout.hpp"
#include "sim/render_gl.hpp"
#include "sim/scene_draw.hpp"
#include "sim/world.hpp"

namespace spotkick::sim {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

behavior::FieldInfo field_info(const Scenario& s) {
  behavior::FieldInfo f;
  f.goal_line_x_m = s.goal_line_x();
  f.goal_half_width_m = 0.5 * s.goal.width_m;
  f.post_radius_m = 0.5 * s.goal.post_diameter_m;
  f.ball_radius_m = s.ball.radius_m;
  return f;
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
  const Eigen::Vector3d z = (at - eye).normalized();            // optical axis
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();  // image right
  const Eigen::Vector3d y = z.cross(x);                         // image down
  CameraView view;
  view.intrinsics = vision::CameraIntrinsics::from_hfov(width, height, 60.0 * M_PI / 180.0);
  view.world_from_camera.linear().col(0) = x;
  view.world_from_camera.linear().col(1) = y;
  view.world_from_camera.linear().col(2) = z;
  view.world_from_camera.translation() = eye;
  return view;
}

EpisodeModel EpisodeModel::load(const std::string& scenario_path,
                                const std::string& behavior_table) {
  Scenario scenario = load_scenario(scenario_path);
  if (!behavior_table.empty()) scenario.behavior_file = behavior_table;
  robot::RobotModel kicker = robot::RobotModel::load(scenario.kicker.urdf);
  for (const char* link : {"camera", "head"})
    if (kicker.link_index(link) < 0)
      throw InputError(scenario.kicker.urdf + ": the kicker needs a link named '" + link + "'");
  robot::MotionLibrary motions = robot::MotionLibrary::load(scenario.kicker.motions_dir, kicker);
  check_penalty_layout(scenario, kicker, motions);
  behavior::Automaton automaton = behavior::Automaton::load(scenario.behavior_file);
  // Every state needs its option: found now, not as an error outcome of every episode.
  const behavior::PenaltyBehavior check(automaton, field_info(scenario));
  vision::SceneGeometry geometry;
  geometry.ball_radius_m = scenario.ball.radius_m;
  vision::ColorSpec colors = vision::load_color_spec(scenario.colors_file);
  if (!scenario.perception.oracle) require_percept_classes(colors, scenario);
  vision::Pipeline pipeline(std::move(colors), geometry);
  return EpisodeModel{scenario_path, std::move(scenario), std::move(kicker), std::move(motions),
                      std::move(automaton), std::move(pipeline)};
}

EpisodeResult run_episode(const EpisodeModel& model, std::uint64_t seed, EglContext& context,
                          const EpisodeOptions& options) {
  const Scenario& s = model.scenario;
  const robot::RobotModel& kicker = model.kicker;
  EpisodeResult result;
  result.scenario = s.name;
  result.seed = seed;

  Rng noise_rng = Rng::split(seed, "camera_noise");
  Rng oracle_rng = Rng::split(seed, "oracle");
  OracleParams oracle;
  oracle.noise_rel = s.perception.oracle_noise_rel;
  oracle.miss_rate = s.perception.oracle_miss_rate;
  // Oracle episodes skip rendering unless someone watches the frames.
  const bool render = !s.perception.oracle || static_cast<bool>(options.on_frame);
  robot::GaitPlayer gait(kicker, s.kicker.gait, s.kicker.start, Rng::split(seed, "gait_slip"),
                         &model.motions);
  KeeperAgent keeper(s, kicker, model.motions, Rng::split(seed, "keeper"));
  Referee referee(s);
  behavior::PenaltyBehavior behavior(model.automaton, field_info(s));

  std::vector<Eigen::Isometry3d> links =
      robot::forward_kinematics(kicker, gait.joint_angles(), gait.world_from_root());
  World world(s, kicker, links, keeper.links());

  context.make_current();
  Renderer renderer(context, s.camera.width, s.camera.height);
  const std::vector<DrawItem> field_items = static_scene(s);
  CameraView view;
  view.intrinsics = vision::CameraIntrinsics::from_hfov(s.camera.width, s.camera.height,
                                                        s.camera.hfov_rad);
  vision::CameraModel camera_in_robot;
  camera_in_robot.intrinsics = view.intrinsics;
  const int camera_link = kicker.link_index("camera");
  const int head_link = kicker.link_index("head");
  cv::Mat image, overview_image;
  std::unique_ptr<Renderer> overview;
  CameraView overview_view;
  if (options.overview_width > 0) {
    overview = std::make_unique<Renderer>(context, options.overview_width, options.overview_height);

  }

  const double dt = 1.0 / s.physics_rate_hz;
  const long long max_steps = static_cast<long long>(std::ceil((s.time_limit_s + 1.0) / dt));
  long long last_tick = -1;
  robot::MotionRequest request;
  robot::HeadRequest head;
  bool signalled = false;  // the referee's decision has been shown to the behaviour

  for (long long n = 0; n < max_steps; ++n) {
    const double t = n * dt;
    const long long tick = static_cast<long long>(std::floor(t * s.camera.rate_hz + 1e-9));
    if (tick != last_tick) {
      last_tick = tick;
      // ---- render: the head camera through EGL
      Clock::time_point t0 = Clock::now();
      view.world_from_camera = optical_from_link_pose(links[camera_link]);
      DynamicScene dyn;
      dyn.ball_position = world.ball().position;
      dyn.model = &kicker;
      dyn.kicker_links = &links;
      dyn.skip_link = head_link;
      dyn.keeper_links = &keeper.links();
      if (render) {
        renderer.render(build_draw_list(s, field_items, dyn), view, image);
        ++result.profile.frames_rendered;
        if (s.camera.noise_sigma > 0) add_noise(image, s.camera.noise_sigma, noise_rng);
      }
      result.profile.render_s += seconds_since(t0);

      // ---- perceive: the camera pose the robot knows (its own kinematics, robot frame)
      t0 = Clock::now();
      const std::vector<Eigen::Isometry3d> own =
          robot::forward_kinematics(kicker, gait.joint_angles(), gait.robot_from_root());
      camera_in_robot.parent_from_camera = optical_from_link_pose(own[camera_link]);
      vision::VisionResult seen;
      if (s.perception.oracle) {
        vision::CameraModel camera_in_world;
        camera_in_world.intrinsics = view.intrinsics;
        camera_in_world.parent_from_camera = view.world_from_camera;
        OracleTruth truth;
        truth.ball = dyn.ball_position;
        truth.keeper = keeper.pose().translation();
        truth.keeper_present = keeper.present();
        truth.keeper_half_width_m = keeper.half_width_m();
        truth.keeper_height_m = keeper.height_m();
        seen.percepts = oracle_percepts(s, truth, camera_in_world, gait.pose().to_isometry(),
                                        oracle, oracle_rng, t);
      } else {
        seen = model.pipeline.process(image, camera_in_robot, t);
        ++result.profile.frames_classified;
      }
      result.profile.vision_s += seconds_since(t0);

      // ---- decide
      t0 = Clock::now();
      behavior::BehaviorInput in;
      in.time_s = t;
      in.percepts = seen.percepts;
      in.odometry = gait.odometry();
      in.kicking = gait.kicking();
      in.kicks_done = gait.kicks_done();
      in.velocity = gait.velocity();
      if (referee.outcome()) {
        in.signal = *referee.outcome() == Outcome::goal ? behavior::RefereeSignal::goal
                                                        : behavior::RefereeSignal::no_goal;
        signalled = true;
      }
      const behavior::BehaviorOutput out = behavior.tick(in);
      request = out.motion;
      head = out.head;
      ++result.trace_len;
      result.final_state = out.trace.state_path;
      if (options.keep_trace) result.trace.push_back(out.trace);
      result.profile.behavior_s += seconds_since(t0);
      if (options.on_frame) {
        FrameInfo frame;
        frame.time_s = t;
        frame.world_from_camera = view.world_from_camera;
        frame.intrinsics = view.intrinsics;
        frame.ball_position = dyn.ball_position;
        frame.keeper_position = keeper.pose().translation();
        frame.image = &image;
        if (overview) {
          dyn.skip_link = -1;
          overview_view = overview_camera(s, options.overview_width, options.overview_height,
                                          gait.world_from_root().translation().head<2>(),
                                          dyn.ball_position.head<2>());
          overview->render(build_draw_list(s, field_items, dyn), overview_view, overview_image);
          frame.overview = &overview_image;
        }
        frame.vision = &seen;
        frame.trace = &out.trace;
        options.on_frame(frame);
      }
      if (signalled) break;
      if (options.max_ticks >= 0 && static_cast<long long>(result.trace_len) >= options.max_ticks) {
        // Stopped by the caller: its own outcome at the time it stopped, not a timeout.
        result.outcome = referee.outcome().value_or(Outcome::stopped);
        result.ball_end = world.ball().position;
        result.sim_time_s = referee.decided_at().value_or(t);
        result.shot = referee.record();
        return result;
      }
    }
    if (referee.outcome()) continue;  // decided: wait for the next tick to signal it

    // ---- move, simulate, referee
    const Clock::time_point t0 = Clock::now();
    gait.step(dt, request, head);
    links = robot::forward_kinematics(kicker, gait.joint_angles(), gait.world_from_root());
    world.set_kicker_links(links);
    const BallState before = world.ball();
    keeper.step(t, dt, before.position, before.velocity);
    world.set_keeper_links(keeper.links());
    world.step(dt);
    if (s.fault_corrupt_ball_at_s >= 0 && t < s.fault_corrupt_ball_at_s &&
        t + dt >= s.fault_corrupt_ball_at_s)
      world.set_ball(Eigen::Vector3d::Constant(NAN), Eigen::Vector3d::Constant(NAN));
    const BallState ball = world.ball();
    // Numerical trouble ends the episode with its reason instead of poisoning the result.
    const std::string trouble = numerical_trouble(ball, gait.world_from_root());
    if (!trouble.empty()) {
      ++result.warnings;
      result.error = trouble + " at t=" + std::to_string(t + dt) + " s";
      result.outcome = Outcome::error;
      result.ball_end = ball.position;
      result.sim_time_s = t + dt;
      result.shot = referee.record();
      return result;
    }
    BallObservation obs;
    obs.time_s = t + dt;
    obs.position = ball.position;
    obs.velocity = ball.velocity;
    obs.keeper_contact = world.ball_touched_keeper();
    if (keeper.present()) obs.keeper_xy = keeper.pose().translation().head<2>();
    referee.observe(obs);
    result.profile.physics_s += seconds_since(t0);
  }
  result.outcome = referee.outcome().value_or(Outcome::timeout);
  result.ball_end = world.ball().position;
  result.sim_time_s = referee.decided_at().value_or(s.time_limit_s);
  result.shot = referee.record();
  return result;
}

}  // namespace spotkick::sim
