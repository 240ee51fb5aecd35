#include "sim/episode/penalty_layout.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "tests/support/source_paths.hpp"

namespace spotkick::sim {
namespace {

struct Assets {
  robot::RobotModel robot =
      robot::RobotModel::load(std::string(SPOTKICK_SOURCE_DIR) + "/assets/robot/kicker.urdf");
  robot::MotionLibrary motions =
      robot::MotionLibrary::load(std::string(SPOTKICK_SOURCE_DIR) + "/assets/motions", robot);
};

const Assets& assets() {
  static const Assets a;
  return a;
}

std::string error_of(const std::string& yaml) {
  try {
    check_penalty_layout(parse_scenario("name: t\n" + yaml, "t.yaml", "."), assets().robot,
                         assets().motions);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PenaltyLayout, TheDefaultsAndEveryShippedLayoutAreAPenalty) {
  EXPECT_EQ(error_of(""), "");
  EXPECT_EQ(error_of("keeper: {script: static, y_m: 0.4}\n"), "");
}

TEST(PenaltyLayout, TheBallMustLieWhollyInFrontOfTheGoalLine) {
  // Goal line at x = 4.5, ball radius 0.07 (KidSize defaults): 4.43 touches the line.
  EXPECT_EQ(error_of("keeper: {script: none}\nball: {spot: [4.43, 0]}\n"), "");
  EXPECT_EQ(
      error_of("keeper: {script: none}\nball: {spot: [4.44, 0.5]}\n"),
      "t.yaml:3: key 'ball.spot': the ball at (4.440, 0.500) is not wholly in front of the goal "
      "line x = 4.500 (in the goal or its posts)");
  EXPECT_NE(error_of("keeper: {script: none}\nball: {spot: [4.44, 2.0]}\n"),
            "");  // beside the goal too
}

TEST(PenaltyLayout, TheKickerMayNotStartOnTheBallOrInTheGoal) {
  EXPECT_EQ(error_of("kicker: {start: [3.0, 0, 0]}\n"),
            "t.yaml:2: key 'kicker.start': the kicker at (3.000, 0.000) stands on the ball at "
            "(3.000, 0.000)");
  // The figure is a few cm deep: 0.5 m behind the ball is clear, as is 0.5 m beside it.
  EXPECT_EQ(error_of("kicker: {start: [2.5, 0, 0]}\n"), "");
  EXPECT_EQ(error_of("kicker: {start: [3.0, 0.5, 0]}\n"), "");
  EXPECT_EQ(error_of("kicker: {start: [4.7, 0.2, 0]}\n"),
            "t.yaml:2: key 'kicker.start': the kicker starts inside the goal at (4.700, 0.200)");
}

TEST(PenaltyLayout, TheKeeperMayNotStandOnTheBall) {
  EXPECT_EQ(error_of("keeper: {script: static, y_m: 0}\nball: {spot: [4.3, 0]}\n"),
            "t.yaml:2: key 'keeper.y_m': the keeper at (4.500, 0.000) stands on the ball at "
            "(4.300, 0.000)");
  // The same ball beside the keeper, or no keeper at all: fine.
  EXPECT_EQ(error_of("keeper: {script: static, y_m: 0.8}\nball: {spot: [4.3, 0]}\n"), "");
  EXPECT_EQ(error_of("keeper: {script: none}\nball: {spot: [4.3, 0]}\n"), "");
}

}  // namespace
}  // namespace spotkick::sim
