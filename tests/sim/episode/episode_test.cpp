#include "sim/episode/episode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <opencv2/core.hpp>

#include "behavior/penalty_behavior.hpp"
#include "common/error.hpp"
#include "sim/episode/keeper_policy.hpp"
#include "sim/episode/kicker_policy.hpp"
#include "sim/episode/percept_source.hpp"
#include "sim/episode/policy_error.hpp"
#include "tests/support/source_paths.hpp"

namespace spotkick::sim {
namespace {

// Writes a scenario next to the shipped ones so its relative defaults still resolve.
std::string scenario_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(Episode, NumericalTroubleEndsInErrorWithTheReason) {
  const EpisodeModel model =
      EpisodeModel::load(scenario_file("fault", "fault: {corrupt_ball_at_s: 1.0}\n"));
  auto context = EglContext::create();
  const EpisodeResult r = run_episode(model, 1, *context);
  EXPECT_EQ(r.outcome, Outcome::error);
  EXPECT_EQ(r.warnings, 1);
  EXPECT_NE(r.error.find("ball state is not finite"), std::string::npos) << r.error;
  EXPECT_NEAR(r.sim_time_s, 1.0, 0.003);
}

TEST(Episode, OracleEpisodeScoresOnAnEmptyGoalWithoutRendering) {
  const EpisodeModel model = EpisodeModel::load(
      scenario_file("oracle", "keeper: {script: none}\nperception: {source: oracle}\n"));
  auto context = EglContext::create();
  const EpisodeResult r = run_episode(model, 3, *context);
  EXPECT_EQ(r.outcome, Outcome::goal);
  EXPECT_EQ(r.profile.frames_rendered, 0);
  EXPECT_EQ(r.profile.frames_classified, 0);
  EXPECT_GT(r.trace_len, 100u);  // while behaviour ran every tick
  // The same with vision: every tick renders and classifies one frame.
  const EpisodeModel seeing =
      EpisodeModel::load(scenario_file("seeing", "keeper: {script: none}\n"));
  EpisodeOptions options;
  options.max_ticks = 20;
  const EpisodeResult v = run_episode(seeing, 3, *context, options);
  EXPECT_EQ(v.trace_len, 20u);
  EXPECT_EQ(v.profile.frames_rendered, 20);
  EXPECT_EQ(v.profile.frames_classified, 20);
  // Stopped by the caller: its own outcome at the time of the last tick, not a timeout at
  // the limit. Tick 19 (30 Hz) runs at the first 500 Hz physics step at or after 19/30 s.
  EXPECT_EQ(v.outcome, Outcome::stopped);
  EXPECT_EQ(to_string(v.outcome), "stopped");
  EXPECT_NEAR(v.sim_time_s, std::ceil(19.0 / 30.0 * 500.0) / 500.0, 1e-9);
  EXPECT_EQ(r.final_state, "q5/wait");
}

TEST(Episode, SteppingByHandGivesTheSameResultAsRunEpisode) {
  const EpisodeModel model =
      EpisodeModel::load(scenario_file("stepped", "keeper: {script: sway}\n"));
  auto context = EglContext::create();
  const EpisodeResult whole = run_episode(model, 4, *context);
  Episode ep(model, 4, context.get());
  int ticks = 0;
  double last_t = -1.0;
  while (!ep.done()) {
    ep.step();
    ++ticks;
    // Between ticks: the frame, the percepts, the state path and the truth are there.
    ASSERT_EQ(ep.camera_frame().cols, model.scenario.camera.width);
    ASSERT_FALSE(ep.last_trace().state_path.empty());
    if (!ep.done()) {  // the deciding tick shows the outcome only
      ASSERT_GT(ep.time_s(), last_t);
    }
    last_t = ep.time_s();
    EXPECT_TRUE(ep.truth().ball_position.allFinite());
  }
  const EpisodeResult& r = ep.result();
  EXPECT_EQ(static_cast<size_t>(ticks), r.trace_len);
  EXPECT_EQ(r.outcome, whole.outcome);
  EXPECT_EQ(r.sim_time_s, whole.sim_time_s);
  EXPECT_EQ(r.shot.crossing, whole.shot.crossing);
  EXPECT_EQ(r.shot.shot_speed_mps, whole.shot.shot_speed_mps);
  EXPECT_EQ(r.final_state, whole.final_state);
  EXPECT_EQ(r.trace_len, whole.trace_len);
  // The referee's view: decided, and what the result reports.
  ASSERT_TRUE(ep.referee().outcome().has_value());
  EXPECT_EQ(*ep.referee().outcome(), r.outcome);
  ep.step();  // done: nothing more happens
  EXPECT_EQ(ep.result().trace_len, r.trace_len);
  // Eight buckets, each used.
  const PhaseProfile& p = r.profile;
  for (double sec : {p.render_s, p.camera_s, p.vision_s, p.behavior_s, p.gait_s, p.keeper_s,
                     p.physics_s, p.referee_s})
    EXPECT_GT(sec, 0.0);
}

// What the episode gives its behaviour and its referee, checked against the truth: vision's
// ball percept in the robot frame, and the keeper's position at the shot.
TEST(Episode, PerceptsAreInTheRobotFrameAndTheKeeperIsWhereTheRefereeSaysAtTheShot) {
  const EpisodeModel model = EpisodeModel::load(scenario_file(
      "frames", "keeper: {script: static, y_m: 0.3}\nkicker: {start: [2.2, 0.4, -20]}\n"));
  Episode ep(model, 2);
  ep.step();
  const vision::BallPercept& ball = ep.percepts().percepts.ball;
  ASSERT_EQ(ball.status, vision::SeenStatus::seen);
  // The ball in the robot frame from the truth: the robot stands at (2.2, 0.4), yaw -20 deg.
  const Eigen::Isometry3d world_from_robot =
      robot::Pose2{2.2, 0.4, -20.0 * M_PI / 180}.to_isometry();
  const Eigen::Vector3d truth = world_from_robot.inverse() * ep.truth().ball_position;
  EXPECT_NEAR(ball.position_m.x(), truth.x(), 0.03 * truth.head<2>().norm());
  EXPECT_NEAR(ball.position_m.y(), truth.y(), 0.03 * truth.head<2>().norm());
  while (!ep.done()) ep.step();
  ASSERT_TRUE(ep.result().shot.keeper_at_shot.has_value());
  EXPECT_NEAR(ep.result().shot.keeper_at_shot->y(), 0.3, 0.02);
  EXPECT_NEAR(ep.result().shot.keeper_at_shot->x(), model.scenario.goal_line_x(), 0.2);
}

// The realistic camera's percepts reach the behaviour one frame after capture (the
// default latency); with no latency in the same tick, as the ideal camera's.
TEST(Episode, PerceptsArriveAfterTheCameraLatencyAndDroppedFramesNever) {
  const std::string oracle = "keeper: {script: none}\nperception: {source: oracle}\n";
  const EpisodeModel late =
      EpisodeModel::load(scenario_file("late", oracle + "camera: {drop_rate: 0}\n"));
  Episode ep(late, 4);
  double previous = -1.0;
  for (int tick = 0; tick < 12; ++tick) {
    ep.step();
    const vision::VisionResult& got = ep.delivered_percepts();
    if (tick == 0) {
      EXPECT_EQ(got.percepts.ball.status, vision::SeenStatus::not_seen);  // nothing arrived yet
    } else {
      ASSERT_EQ(got.percepts.ball.status, vision::SeenStatus::seen) << "tick " << tick;
      EXPECT_DOUBLE_EQ(got.percepts.time_s, previous);  // taken the tick before
    }
    previous = ep.percepts().percepts.time_s;
  }
  const EpisodeModel now =
      EpisodeModel::load(scenario_file("now", oracle + "camera: {latency_ms: 0, drop_rate: 0}\n"));
  Episode at_once(now, 4);
  at_once.step();
  EXPECT_EQ(at_once.delivered_percepts().percepts.ball.status, vision::SeenStatus::seen);
  // Half the frames dropped: about half the ticks get nothing (binomial: within 4 sd of
  // ticks / 2), and each drop is a tick without percepts (besides the ticks the ball is
  // out of view, after the kick).
  const EpisodeModel lossy =
      EpisodeModel::load(scenario_file("lossy", oracle + "camera: {drop_rate: 0.5}\n"));
  EpisodeOptions options;
  options.max_ticks = 400;
  Episode dropping(lossy, 5, nullptr, options);
  int empty = 0;
  while (!dropping.done()) {
    dropping.step();
    empty += dropping.delivered_percepts().percepts.ball.status != vision::SeenStatus::seen;
  }
  const double ticks = static_cast<double>(dropping.result().trace_len);
  const int dropped = dropping.result().profile.frames_dropped;
  ASSERT_GT(ticks, 100);
  EXPECT_NEAR(dropped, ticks / 2, 4 * std::sqrt(ticks / 4));
  EXPECT_GE(empty, dropped);
  EXPECT_LE(empty - dropped, 0.15 * ticks);
}

// The realistic camera's frame: sub-frames over the exposure, the label image alongside.
TEST(Episode, TheRealisticCameraRendersSubframesAndLabelsWhatEachPixelShows) {
  const EpisodeModel model = EpisodeModel::load(
      scenario_file("labels", "keeper: {script: static}\nkicker: {start: [2.2, 0.0, 0]}\n"));
  EpisodeOptions options;
  options.labels = true;
  options.max_ticks = 3;
  cv::Mat labels, image;
  Eigen::Vector3d ball = Eigen::Vector3d::Zero();
  vision::CameraModel cam;
  options.on_frame = [&](const FrameInfo& f) {
    f.labels->copyTo(labels);
    f.image->copyTo(image);
    ball = f.ball_position;
    cam.intrinsics = f.intrinsics;
    cam.parent_from_camera = f.world_from_camera;
  };
  const EpisodeResult r = run_episode(model, 1, *EglContext::create(), options);
  EXPECT_EQ(r.profile.frames_rendered, 3);
  EXPECT_EQ(r.profile.subframes_rendered, 3 * model.scenario.camera.sensor.subframes);
  ASSERT_EQ(labels.type(), CV_8UC1);
  ASSERT_EQ(labels.size(), image.size());
  // The ball's centre projects through the lens onto a ball label (class 1 + index 0).
  const auto px = cam.project(ball);
  ASSERT_TRUE(px.has_value());
  EXPECT_EQ(labels.at<unsigned char>(static_cast<int>(std::lround(px->y())),
                                     static_cast<int>(std::lround(px->x()))),
            1);
  // Field everywhere below the horizon but the ball and the lines; nothing above 5.
  double lo, hi;
  cv::minMaxLoc(labels, &lo, &hi);
  EXPECT_LE(hi, 5.0);
  EXPECT_GT(cv::countNonZero(labels == 4), labels.total() / 2);
}

// An oracle episode needs no EGL at all: run in a fresh process whose Mesa has no driver, it
// still plays to the end.
TEST(EpisodeDeathTest, OracleEpisodesNeedNoEglContext) {
  const EpisodeModel model = EpisodeModel::load(
      scenario_file("no_egl", "keeper: {script: none}\nperception: {source: oracle}\n"));
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        setenv("LIBGL_DRIVERS_PATH", "/nonexistent", 1);
        Episode ep(model, 3);
        while (!ep.done()) ep.step();
        std::exit(ep.result().outcome == Outcome::goal && ep.camera_frame().empty() ? 7 : 1);
      },
      ::testing::ExitedWithCode(7), "");
}

// A kicker policy registered by name: it never moves, so the episode times out with no shot.
class StandStill : public KickerPolicy {
 public:
  behavior::BehaviorOutput tick(const behavior::BehaviorInput& in) override {
    ++ticks;
    last_seen_ball = in.percepts.ball.status == vision::SeenStatus::seen;
    behavior::BehaviorOutput out;
    out.trace.state_path = "still";
    return out;
  }
  int ticks = 0;
  bool last_seen_ball = false;
};

// A percept source registered by name: sees nothing, ever.
class Blind : public PerceptSource {
 public:
  bool needs_image() const override { return false; }
  vision::VisionResult perceive(const PerceptInput&) override { return {}; }
};

TEST(Episode, KickerPoliciesAndPerceptSourcesArePluggedInByName) {
  register_kicker_policy("test_still", [](const EpisodeModel&, std::uint64_t) {
    return std::make_unique<StandStill>();
  });
  register_percept_source(
      "test_blind", [](const EpisodeModel&, std::uint64_t) { return std::make_unique<Blind>(); });
  const EpisodeModel model =
      EpisodeModel::load(scenario_file("plugged",
                                       "time_limit_s: 3\nkeeper: {script: none}\nkicker: {policy: "
                                       "test_still}\nperception: {source: test_blind}\n"));
  Episode ep(model, 1);
  while (!ep.done()) ep.step();
  EXPECT_EQ(ep.result().outcome, Outcome::timeout);
  EXPECT_EQ(ep.result().final_state, "still");
  EXPECT_FALSE(ep.result().shot.time_to_shot_s.has_value());
  EXPECT_EQ(ep.result().profile.frames_rendered, 0);  // the blind source needs no frames
  // Unknown names are refused at load, naming what is known.
  try {
    EpisodeModel::load(scenario_file("unknown", "kicker: {policy: nobody}\n"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown kicker policy 'nobody' (automaton, test_still)"),
              std::string::npos)
        << e.what();
  }
  try {
    EpisodeModel::load(scenario_file("unknown_src", "perception: {source: sonar}\n"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown source 'sonar' (oracle, test_blind, vision)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace spotkick::sim

namespace spotkick::sim {
namespace {

// The behaviour's body numbers come from the robot model, not from literals: a kicker with
// wider hips kicks with its feet 6 cm out (the shipped one 4.5 cm), one with a 5 cm longer
// neck looks from 5 cm higher (the shipped camera: hip 0.23 + neck 0.19 + mount 0.045).
TEST(Episode, TheBodyNumbersOfTheBehaviourComeFromTheRobotModel) {
  const std::string assets = std::string(SPOTKICK_SOURCE_DIR) + "/assets";
  const EpisodeModel shipped = EpisodeModel::load(assets + "/scenarios/default.yaml");
  EXPECT_EQ(shipped.behavior_params.foot_y_m, 0.045);
  EXPECT_NEAR(shipped.behavior_params.camera_height_m, 0.23 + 0.19 + 0.045, 1e-12);
  std::ifstream in(assets + "/robot/kicker.urdf");
  std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"0 0.045 0", "0 0.06 0"},
                                 std::pair<std::string, std::string>{"0 -0.045 0", "0 -0.06 0"},
                                 std::pair<std::string, std::string>{"0 0 0.19", "0 0 0.24"}}) {
    const size_t at = urdf.find("<origin xyz=\"" + from + "\"/>");
    ASSERT_NE(at, std::string::npos) << from;
    urdf.replace(at + 13, from.size(), to);
  }
  const std::string wide = ::testing::TempDir() + "/wide_hips.urdf";
  std::ofstream(wide) << urdf;
  const std::string scenario = scenario_file(
      "wide_hips", "kicker:\n  urdf: " + wide + "\n  motions: " + assets + "/motions\n");
  const EpisodeModel built = EpisodeModel::load(scenario);
  EXPECT_EQ(built.behavior_params.foot_y_m, 0.06);
  EXPECT_NEAR(built.behavior_params.camera_height_m, 0.23 + 0.24 + 0.045, 1e-12);
}

}  // namespace
}  // namespace spotkick::sim

namespace spotkick::sim {
namespace {

// A table is not tied to q0..q5: the paper's automaton with other state ids, each naming its
// option, plays the same episode (same outcome, crossing, time and trace length), and only
// the final state's name differs.
TEST(Episode, ATableWithItsOwnStateNamesPlaysTheSameEpisode) {
  const std::string scenario = scenario_file("named_states", "perception: {source: oracle}\n");
  const EpisodeModel paper = EpisodeModel::load(scenario);
  ScenarioOverrides table;
  table.behavior_table =
      std::string(SPOTKICK_SOURCE_DIR) + "/tests/bad_inputs/fsm/named_states.yaml";
  const EpisodeModel named = EpisodeModel::load(scenario, table);
  ASSERT_EQ(named.automaton.states()[0].id, "search");
  Episode a(paper, 5), b(named, 5);
  while (!a.done()) a.step();
  while (!b.done()) b.step();
  EXPECT_EQ(a.result().outcome, b.result().outcome);
  EXPECT_EQ(a.result().sim_time_s, b.result().sim_time_s);
  EXPECT_EQ(a.result().trace_len, b.result().trace_len);
  ASSERT_TRUE(a.result().shot.crossing.has_value());
  ASSERT_TRUE(b.result().shot.crossing.has_value());
  EXPECT_EQ(*a.result().shot.crossing, *b.result().shot.crossing);
  EXPECT_EQ(a.result().final_state, "q5/wait");
  EXPECT_EQ(b.result().final_state, "end/wait");
}

}  // namespace
}  // namespace spotkick::sim

namespace spotkick::sim {
namespace {

// A kicker that runs the shipped behaviour with its own aim, and throws at a set time.
class AimedKicker : public KickerPolicy {
 public:
  AimedKicker(const EpisodeModel& m, std::optional<double> aim, double throw_at_s)
      : behavior_(m.automaton, field_info_of(m.scenario), m.behavior_params),
        throw_at_s_(throw_at_s) {
    behavior_.set_aim(aim);
  }
  behavior::BehaviorOutput tick(const behavior::BehaviorInput& in) override {
    if (in.time_s >= throw_at_s_) throw PolicyError("cannot decide");
    return behavior_.tick(in);
  }

 private:
  behavior::PenaltyBehavior behavior_;
  double throw_at_s_;
};

// A keeper that side-steps to a fixed place and throws at a set time.
class ParkedKeeper : public KeeperPolicy {
 public:
  ParkedKeeper(double y, double throw_at_s) : y_(y), throw_at_s_(throw_at_s) {}
  double start_y_m() const override { return 0.0; }
  KeeperCommand decide(const KeeperObservation& obs) override {
    if (obs.time_s >= throw_at_s_) throw PolicyError("keeper lost");
    KeeperCommand c;
    c.target_y_m = y_;
    return c;
  }

 private:
  double y_, throw_at_s_;
};

const char* kOracleEmptyGoal = "keeper: {script: none}\nperception: {source: oracle}\n";

TEST(Episode, TheCallersAimReplacesThePlannersOnBothSides) {
  const EpisodeModel model = EpisodeModel::load(scenario_file("aimed", kOracleEmptyGoal));
  for (const double aim : {0.7, -0.7}) {
    EpisodeOptions options;
    options.policy = std::make_shared<AimedKicker>(model, aim, 1e9);
    Episode ep(model, 3, nullptr, options);
    while (!ep.done()) ep.step();
    const EpisodeResult& r = ep.result();
    ASSERT_TRUE(r.aim.has_value());
    EXPECT_DOUBLE_EQ(r.aim->x(), aim);
    ASSERT_TRUE(r.shot.crossing.has_value()) << to_string(r.outcome);
    // The kick's few degrees of error move it by a few tens of cm at 1.5 m, not across.
    EXPECT_GT(r.shot.crossing->x() * aim, 0.0) << r.shot.crossing->x();
    EXPECT_NEAR(r.shot.crossing->x(), aim, 0.4);
  }
}

TEST(Episode, APolicyErrorEndsTheEpisodeInErrorAtItsTime) {
  const EpisodeModel model = EpisodeModel::load(scenario_file("thrower", kOracleEmptyGoal));
  EpisodeOptions options;
  options.policy = std::make_shared<AimedKicker>(model, std::nullopt, 0.5);
  Episode ep(model, 1, nullptr, options);
  while (!ep.done()) ep.step();
  EXPECT_EQ(ep.result().outcome, Outcome::error);
  EXPECT_NE(ep.result().error.find("policy error: cannot decide at t=0.5"), std::string::npos)
      << ep.result().error;
  EXPECT_NEAR(ep.result().sim_time_s, 0.5, 1.0 / 30.0 + 1e-9);
}

TEST(Episode, AKeeperPolicyObjectDrivesTheKeeperAndItsErrorsEndTheEpisode) {
  const EpisodeModel model = EpisodeModel::load(
      scenario_file("parked", "keeper: {policy: static}\nperception: {source: oracle}\n"));
  EpisodeOptions options;
  options.keeper_policy = std::make_shared<ParkedKeeper>(0.5, 1e9);
  options.max_ticks = 90;  // 3 s: time to side-step 0.5 m at the keeper's 0.3 m/s and stop
  Episode ep(model, 1, nullptr, options);
  while (!ep.done()) ep.step();
  EXPECT_NEAR(ep.truth().keeper_pose.translation().y(), 0.5, 0.03);
  options.max_ticks = -1;
  options.keeper_policy = std::make_shared<ParkedKeeper>(0.5, 2.0);
  Episode thrown(model, 1, nullptr, options);
  while (!thrown.done()) thrown.step();
  EXPECT_EQ(thrown.result().outcome, Outcome::error);
  EXPECT_NE(thrown.result().error.find("policy error: keeper lost"), std::string::npos)
      << thrown.result().error;
  // Without a keeper there is no body to drive: refused, naming the key.
  const EpisodeModel empty = EpisodeModel::load(scenario_file("nobody", kOracleEmptyGoal));
  try {
    Episode no_keeper(empty, 1, nullptr, options);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'keeper': the scenario has no keeper"),
              std::string::npos)
        << e.what();
  }
}

// Walks straight at the ball (its body pushes it into play, no kick), then stands; counts the
// referee's "failed for shooting" signals.
class Pusher : public KickerPolicy {
 public:
  behavior::BehaviorOutput tick(const behavior::BehaviorInput& in) override {
    behavior::BehaviorOutput out;
    if (in.time_s < 4.8) {
      out.motion.kind = robot::MotionRequest::Kind::walk;
      out.motion.walk.vx_mps = 0.25;
    }
    // Before the time limit (whose timeout the referee signals as no_goal, a decision).
    if (in.signal == behavior::RefereeSignal::no_goal && in.time_s < 14.9) ++no_goal_signals;
    out.trace.state_path = "push";
    return out;
  }
  int no_goal_signals = 0;
};

// w7 means "the shot failed": a ball the robot's body bumped into play (a fall, a walk) and
// that lies still is played on, not a failed shot (it left the paper kicker circling for
// 50 s in q2 with w7, the ball lost).
TEST(Episode, ABallPushedIntoPlayWithoutAKickIsNotAFailedShot) {
  const EpisodeModel model = EpisodeModel::load(
      scenario_file("push", "time_limit_s: 15\n" + std::string(kOracleEmptyGoal)));
  auto pusher = std::make_shared<Pusher>();
  EpisodeOptions options;
  options.policy = pusher;
  Episode ep(model, 1, nullptr, options);
  bool dead_seen = false;
  while (!ep.done()) {
    ep.step();
    dead_seen |= ep.referee().ball_dead();
  }
  EXPECT_TRUE(dead_seen) << "the ball was never pushed into play and left lying: "
                         << to_string(ep.result().outcome) << " at " << ep.result().sim_time_s
                         << " s, ball " << ep.result().ball_end.transpose();
  EXPECT_GE(ep.result().shot.touches, 1);
  EXPECT_EQ(pusher->no_goal_signals, 0);
  EXPECT_EQ(ep.result().outcome, Outcome::timeout);  // in play, never kicked: the time runs out
}

}  // namespace
}  // namespace spotkick::sim
