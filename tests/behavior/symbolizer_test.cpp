#include "behavior/symbolizer.hpp"
#include "tests/support/source_paths.hpp"

#include <gtest/gtest.h>

namespace spotkick::behavior {
namespace {

const std::string kPaper = std::string(SPOTKICK_SOURCE_DIR) + "/assets/behavior/paper.yaml";

struct Fixture {
  Automaton a = Automaton::load(kPaper);
  BehaviorParams p;
  Symbolizer sym{a, p};
  WorldBelief b;
  BehaviorInput in;
  std::string letter(const char* state) {
    const int l = sym.letter(a.state_index(state), b, in);
    return l < 0 ? "" : a.letters()[l].id;
  }
  void ball_at(double x, double y) {
    b.ball = Eigen::Vector2d(x, y);
    b.frames_since_ball = 0;
  }
};

TEST(Symbolizer, NoBallIsW2AndAFarBallIsW1) {
  Fixture f;
  EXPECT_EQ(f.letter("q0"), "w2");
  f.ball_at(2.0, 0.0);  // robot at the origin
  EXPECT_EQ(f.letter("q0"), "w1");
  f.b.frames_since_ball = f.p.lost_frames;
  EXPECT_EQ(f.letter("q1"), "w2");
}

TEST(Symbolizer, NearHasHysteresis) {
  Fixture f;
  f.ball_at(0.5, 0.0);
  EXPECT_EQ(f.letter("q1"), "w3");
  f.ball_at(0.65, 0.0);  // between near_m and near_exit_m: still near
  EXPECT_EQ(f.letter("q1"), "w3");
  f.ball_at(0.75, 0.0);
  EXPECT_EQ(f.letter("q1"), "w1");
  f.ball_at(0.65, 0.0);  // coming back from far: not near yet
  EXPECT_EQ(f.letter("q1"), "w1");
}

TEST(Symbolizer, AlignedNeedsAChosenTargetAndPrefersLettersWithATransition) {
  Fixture f;
  f.b.target = Eigen::Vector2d(4.5, 0.0);
  f.ball_at(0.3, 0.0);              // straight ahead on the target line
  EXPECT_EQ(f.letter("q2"), "w3");  // target not chosen yet: no w4
  f.b.target_chosen = true;
  EXPECT_EQ(f.letter("q2"), "w4");
  // In q1, w4 has no transition but w3 does: the symboliser emits w3.
  EXPECT_EQ(f.letter("q1"), "w3");
}

TEST(Symbolizer, ATargetOnTheBallGivesNoLineToAlignWith) {
  Fixture f;
  f.ball_at(0.3, 0.0);
  f.b.target_chosen = true;
  f.b.target = *f.b.ball;  // degenerate: no shooting line
  EXPECT_EQ(f.letter("q2"), "w3");
  f.b.target = *f.b.ball + Eigen::Vector2d(0.0005, 0.0);  // under a millimetre: still none
  EXPECT_EQ(f.letter("q2"), "w3");
  f.b.target = *f.b.ball + Eigen::Vector2d(1.0, 0.0);
  EXPECT_EQ(f.letter("q2"), "w4");
}

TEST(Symbolizer, KickSpotAndStoppedGiveW5) {
  Fixture f;
  f.b.target = Eigen::Vector2d(4.5, -0.045);
  f.b.target_chosen = true;
  f.b.foot = robot::Foot::right;
  f.ball_at(f.p.kick_spot_x_m, -0.045);
  EXPECT_EQ(f.letter("q3"), "w5");
  f.in.velocity = Eigen::Vector3d(0.05, 0, 0);  // still walking
  EXPECT_EQ(f.letter("q3"), "w4");
}

TEST(Symbolizer, RefereeSignalGivesW6OrW7) {
  Fixture f;
  f.ball_at(2.0, 0.0);
  f.in.signal = RefereeSignal::goal;
  EXPECT_EQ(f.letter("q4"), "w6");
  f.in.signal = RefereeSignal::no_goal;
  EXPECT_EQ(f.letter("q4"), "w7");
}

}  // namespace
}  // namespace spotkick::behavior
