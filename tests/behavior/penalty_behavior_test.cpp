#include "behavior/penalty_behavior.hpp"
#include "robot/gait_player.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "common/error.hpp"
#include "tests/support/source_paths.hpp"

namespace spotkick::behavior {
namespace {

const std::string kDir = std::string(SPOTKICK_SOURCE_DIR) + "/assets/";

// Closed loop without rendering: the gait player moves the robot, ground truth (an oracle
// with no noise) fills the percepts while the ball is in front of the head.
TEST(PenaltyBehavior, OracleEpisodeWalksThroughQ1ToQ4AndKicksFromTheKickSpot) {
  const Automaton a = Automaton::load(kDir + "behavior/paper.yaml");
  const robot::RobotModel model = robot::RobotModel::load(kDir + "robot/kicker.urdf");
  robot::GaitParams gp;
  gp.slip_sigma = 0.0;
  gp.slip_yaw_sigma_rad = 0.0;
  robot::GaitPlayer gait(model, gp, robot::Pose2{2.0, 0.3, 0.2}, Rng(1));
  PenaltyBehavior behavior(a, FieldInfo{});
  const Eigen::Vector2d ball(3.0, 0.0);
  std::vector<std::string> states;
  bool kicked = false;
  robot::MotionRequest request;
  robot::HeadRequest head;
  const double dt = 0.002;
  for (int n = 0; n < 30 * 500 && !kicked; ++n) {
    if (n % 16 == 0) {
      BehaviorInput in;
      in.time_s = n * dt;
      const robot::Pose2& p = gait.pose();
      const double c = std::cos(p.yaw), s = std::sin(p.yaw);
      const Eigen::Vector2d rel(c * (ball.x() - p.x) + s * (ball.y() - p.y),
                                -s * (ball.x() - p.x) + c * (ball.y() - p.y));
      const double pan = gait.joint_angles()[model.joint_index("head_pan")];
      if (std::abs(std::remainder(std::atan2(rel.y(), rel.x()) - pan, 2 * M_PI)) < 0.5) {
        in.percepts.ball.status = vision::SeenStatus::seen;
        in.percepts.ball.position_m = rel;
        in.percepts.ball.confidence = 1.0;
      }
      in.odometry = gait.odometry();
      in.kicking = gait.kicking();
      in.kicks_done = gait.kicks_done();
      in.velocity = gait.velocity();
      const BehaviorOutput out = behavior.tick(in);
      const std::string top = out.trace.state_path.substr(0, 2);
      if (states.empty() || states.back() != top) states.push_back(top);
      request = out.motion;
      head = out.head;
      if (request.kind == robot::MotionRequest::Kind::kick) {
        kicked = true;
        // At the kick the ball sits at the kick spot in front of the chosen foot.
        const double foot_y = request.kick.foot == robot::Foot::left ? 0.045 : -0.045;
        EXPECT_NEAR(rel.x(), BehaviorParams{}.kick_spot_x_m, 0.03);
        EXPECT_NEAR(rel.y(), foot_y, 0.02);
      }
    }
    gait.step(dt, request, head);
  }
  ASSERT_TRUE(kicked);
  // The ball is in view at the first tick, so w1 takes q0 to q1 before the first trace entry.
  const std::vector<std::string> want = {"q1", "q2", "q3", "q4"};
  EXPECT_EQ(states, want);
}

TEST(PenaltyBehavior, TableWithAStateWithoutAnOptionIsRejected) {
  const Automaton a = Automaton::parse(
      "states: [{id: q0}, {id: q9}]\nletters: [{id: w1}]\ninitial: q0\nfinal: [q9]\n"
      "transitions: [[q0, w1, q9]]\n",
      "t.yaml");
  try {
    PenaltyBehavior b(a, FieldInfo{});
    FAIL() << "accepted a state without an option";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "t.yaml:1: key 'states[1].id': state 'q9' names no option (options: find_ball, "
                 "approach_ball, adjust_direction, adjust_foot, shoot, done)");
  }
}

TEST(PenaltyBehavior, TableWithALetterTheSymboliserNeverEmitsIsRejected) {
  const Automaton a = Automaton::parse(
      "states: [{id: q0}, {id: q5}]\nletters:\n  - {id: w1}\n  - {id: w9}\ninitial: q0\n"
      "final: [q5]\ntransitions: [[q0, w9, q5]]\n",
      "t.yaml");
  try {
    PenaltyBehavior b(a, FieldInfo{});
    FAIL() << "accepted letter w9";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "t.yaml:4: key 'letters[1].id': letter 'w9' is never emitted (the "
                 "symboliser emits w1..w7)");
  }
  // Every shipped table passes (they use w1..w7 and name their options).
  for (const char* table : {"paper.yaml", "extended.yaml"})
    EXPECT_NO_THROW(PenaltyBehavior(
        Automaton::load(std::string(SPOTKICK_SOURCE_DIR) + "/assets/behavior/" + table),
        FieldInfo{}));
}

}  // namespace
}  // namespace spotkick::behavior
