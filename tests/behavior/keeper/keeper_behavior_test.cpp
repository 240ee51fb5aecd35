// The agent keeper's behaviour on synthetic percepts: the shipped automaton
// (assets/behavior/keeper.yaml), its bisector, its choice between block and dive, and its
// letters and files checked at construction.
#include "behavior/keeper/keeper_behavior.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "behavior/keeper/ball_tracker.hpp"
#include "common/error.hpp"
#include "tests/support/source_paths.hpp"

namespace spotkick::behavior {
namespace {

constexpr double kLine = 4.5;

Automaton shipped() {
  return Automaton::load(std::string(SPOTKICK_SOURCE_DIR) + "/assets/behavior/keeper.yaml");
}

FieldInfo field() {
  FieldInfo f;
  f.goal_line_x_m = kLine;
  f.goal_half_width_m = 1.3;
  return f;
}

// The keeper stands on its line at (4.5, Y) facing -x: a field point in its robot frame.
Eigen::Vector2d in_keeper_frame(const Eigen::Vector2d& p, double keeper_y) {
  return {kLine - p.x(), -(p.y() - keeper_y)};
}

KeeperInput seen(double t, const Eigen::Vector2d& ball, double keeper_y) {
  KeeperInput in;
  in.time_s = t;
  in.frame = true;
  in.pose = {kLine, keeper_y, M_PI};
  in.percepts.time_s = t;
  in.percepts.ball.status = vision::SeenStatus::seen;
  in.percepts.ball.position_m = in_keeper_frame(ball, keeper_y);
  return in;
}

// Ball still at SPOT for 1 s, then rolling at SPEED toward (4.5, AIM_Y); returns the first
// dive action (or none) and the last state path.
struct Play {
  bool dived = false;
  double dive_y = 0, dive_t = 0;
  std::string state;
  double target_y = 0;
};
Play play(const Eigen::Vector2d& spot, double speed, double aim_y, double keeper_y = 0.0) {
  const Automaton a = shipped();
  KeeperBehavior keeper(a, field(), KeeperParams{});
  const Eigen::Vector2d dir = (Eigen::Vector2d(kLine, aim_y) - spot).normalized();
  const Eigen::Vector4d kicked(spot.x(), spot.y(), speed * dir.x(), speed * dir.y());
  Play r;
  for (int i = 0; i < 90; ++i) {
    const double t = i / 30.0;
    const Eigen::Vector2d ball =
        t < 1.0 ? spot : Eigen::Vector2d(BallTracker::propagate(kicked, t - 1.0, 0.57).head<2>());
    if (ball.x() >= kLine) break;
    const KeeperOutput out = keeper.tick(seen(t, ball, keeper_y));
    r.state = out.trace.state_path;
    r.target_y = out.action.target_y_m;
    if (out.action.dive && !r.dived) r = {true, out.action.dive_to_y_m, t, r.state, r.target_y};
  }
  return r;
}

TEST(KeeperBehavior, BeforeTheKickItStandsOnTheBisectorOfTheGoalAtTheBall) {
  const Automaton a = shipped();
  KeeperBehavior keeper(a, field(), KeeperParams{});
  const Eigen::Vector2d ball(3.0, 0.8);
  KeeperOutput out;
  for (int i = 0; i < 10; ++i) out = keeper.tick(seen(i / 30.0, ball, 0.0));
  EXPECT_EQ(out.trace.state_path, "s0/bisector");
  // The angles from the ball to each post and to the target are equal (independent check).
  const double to_left = std::atan2(1.3 - ball.y(), kLine - ball.x());
  const double to_right = std::atan2(-1.3 - ball.y(), kLine - ball.x());
  const double to_target = std::atan2(out.action.target_y_m - ball.y(), kLine - ball.x());
  EXPECT_NEAR(to_left - to_target, to_target - to_right, 1e-6);
  EXPECT_GT(out.action.target_y_m, 0.0);
}

TEST(KeeperBehavior, AShotAtTheCornerIsDivedForOnItsSideBeforeItArrives) {
  for (double aim : {1.0, -1.0}) {
    const Play r = play({3.0, 0.0}, 3.0, aim);
    ASSERT_TRUE(r.dived) << aim;
    EXPECT_GT(r.dive_y * aim, 0.6) << aim;
    EXPECT_LT(r.dive_t, 1.0 + 0.5) << aim;  // the ball takes about 0.53 s to the line
  }
}

TEST(KeeperBehavior, AShotAtItsBodyIsBlockedStandingNotDived) {
  const Play r = play({3.0, 0.0}, 3.0, 0.05);
  EXPECT_FALSE(r.dived);
  EXPECT_EQ(r.state, "s2/step");
  EXPECT_NEAR(r.target_y, 0.05, 0.1);
}

TEST(KeeperBehavior, AShotWideOfThePostsIsLetGo) {
  const Play r = play({3.0, 0.0}, 3.0, 1.9);
  EXPECT_FALSE(r.dived);
}

TEST(KeeperBehavior, ItGetsUpAfterTheDiveAndGoesBackToPositioning) {
  const Automaton a = shipped();
  KeeperBehavior keeper(a, field(), KeeperParams{});
  const Eigen::Vector2d spot(3.0, 0.0);
  const Eigen::Vector2d dir = (Eigen::Vector2d(kLine, 1.0) - spot).normalized();
  const Eigen::Vector4d kicked(spot.x(), spot.y(), 3.0 * dir.x(), 3.0 * dir.y());
  double t = 0;
  bool dived = false;
  for (int i = 0; i < 60 && !dived; ++i, t = i / 30.0) {
    const Eigen::Vector2d ball =
        t < 1.0 ? spot : Eigen::Vector2d(BallTracker::propagate(kicked, t - 1.0, 0.57).head<2>());
    dived = keeper.tick(seen(t, ball, 0.0)).action.dive;
  }
  ASSERT_TRUE(dived);
  KeeperInput down;
  down.pose = {kLine, 0.6, M_PI};
  down.down = true;
  down.time_s = t + 0.2;
  EXPECT_EQ(keeper.tick(down).trace.state_path, "s3/down");  // diving: no sighting counts
  down.lying = true;
  down.time_s = t + 0.5;
  KeeperOutput out = keeper.tick(down);
  EXPECT_EQ(out.trace.state_path, "s4/rise");
  EXPECT_TRUE(out.action.get_up);
  down.lying = false;  // getting up
  down.time_s = t + 1.0;
  EXPECT_FALSE(keeper.tick(down).action.get_up);  // asked once
  KeeperInput up = seen(t + 3.0, {4.0, 0.3}, 0.6);
  EXPECT_EQ(keeper.tick(up).trace.state_path.substr(0, 2), "s0");
}

TEST(KeeperBehavior, AnUnknownOptionOrLetterIsAnInputErrorNamingTheLine) {
  const Automaton bad_option = Automaton::parse(
      "states:\n  - {id: s0, name: a, option: position}\n  - {id: s1, name: b, option: juggle}\n"
      "letters:\n  - {id: k8, meaning: over}\ninitial: s0\nfinal: [s1]\ntransitions:\n"
      "  - [s0, k8, s1]\n",
      "bad_option.yaml");
  try {
    KeeperBehavior k(bad_option, field(), KeeperParams{});
    FAIL() << "accepted an unknown option";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_option.yaml:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("juggle"), std::string::npos) << e.what();
  }
  const Automaton bad_letter = Automaton::parse(
      "states:\n  - {id: s0, name: a, option: position}\n  - {id: s1, name: b, option: done}\n"
      "letters:\n  - {id: w1, meaning: kicker's}\ninitial: s0\nfinal: [s1]\ntransitions:\n"
      "  - [s0, w1, s1]\n",
      "bad_letter.yaml");
  EXPECT_THROW(KeeperBehavior(bad_letter, field(), KeeperParams{}), InputError);
}

}  // namespace
}  // namespace spotkick::behavior
