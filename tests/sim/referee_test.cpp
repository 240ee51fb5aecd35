#include "sim/referee.hpp"

#include <gtest/gtest.h>

namespace spotkick::sim {
namespace {

// Drives the referee with a ball moving straight from the spot at VELOCITY (constant,
// decelerating by DECEL m/s^2 along its direction), sampling every 2 ms.
Referee drive(const Eigen::Vector3d& velocity, double decel, double z = 0.07,
              bool keeper_contact_at_line = false) {
  const Scenario s = parse_scenario("name: t\n", "t.yaml", ".");
  Referee ref(s);
  Eigen::Vector3d p(s.ball.spot.x(), s.ball.spot.y(), z);
  Eigen::Vector3d v = velocity;
  for (int i = 0; i < 10000 && !ref.outcome(); ++i) {
    BallObservation obs;
    obs.time_s = 1.0 + i * 0.002;
    p += v * 0.002;
    const double speed = v.norm();
    if (speed > 0) v *= std::max(0.0, speed - decel * 0.002) / speed;
    obs.position = p;
    obs.velocity = v;
    obs.keeper_contact = keeper_contact_at_line && p.x() > 4.3 && p.x() < 4.4;
    ref.observe(obs);
  }
  return ref;
}

TEST(Referee, StraightShotIntoTheGoalIsAGoalWithItsCrossingPoint) {
  const Referee r = drive({3.0, 0.3, 0.0}, 0.0);
  ASSERT_TRUE(r.outcome().has_value());
  EXPECT_EQ(*r.outcome(), Outcome::goal);
  ASSERT_TRUE(r.record().crossing.has_value());
  // 1.5 m in x at 3 m/s takes 0.5 s, so y = 0.3 * 0.5 = 0.15.
  EXPECT_NEAR(r.record().crossing->x(), 0.15, 0.003);
  EXPECT_NEAR(r.record().crossing->y(), 0.07, 1e-9);
  EXPECT_NEAR(*r.record().time_to_shot_s, 1.0 + 0.05 / 3.0, 0.003);
  EXPECT_NEAR(r.record().shot_speed_mps, std::hypot(3.0, 0.3), 1e-9);
}

TEST(Referee, WideShotIsAMissAndHighShotIsAMiss) {
  EXPECT_EQ(*drive({3.0, 3.0, 0.0}, 0.0).outcome(), Outcome::miss);  // crosses at y = 1.5
  EXPECT_EQ(*drive({3.0, 0.0, 0.0}, 0.0, 1.5).outcome(), Outcome::miss);  // over the bar
}

TEST(Referee, BallStoppingShortIsAMissAndAfterKeeperTouchASave) {
  // v^2 / (2 a) = 1 m < 1.5 m: stops short.
  EXPECT_EQ(*drive({2.0, 0.0, 0.0}, 2.0).outcome(), Outcome::miss);
  // 9 / 6.2 = 1.45 m: passes the keeper at x 4.3..4.4, stops before the line.
  EXPECT_EQ(*drive({3.0, 0.0, 0.0}, 3.1, 0.07, true).outcome(), Outcome::save);
}

TEST(Referee, LeavingOverTheTouchLineIsOut) {
  EXPECT_EQ(*drive({0.0, 3.0, 0.0}, 0.0).outcome(), Outcome::out);
}

TEST(Referee, NoShotIsATimeoutAtTheLimit) {
  const Scenario s = parse_scenario("time_limit_s: 2\n", "t.yaml", ".");
  Referee ref(s);
  BallObservation obs;
  obs.position = Eigen::Vector3d(3.0, 0.0, 0.07);
  for (int i = 0; i <= 1000 && !ref.outcome(); ++i) {
    obs.time_s = i * 0.002;
    ref.observe(obs);
  }
  ASSERT_TRUE(ref.outcome().has_value());
  EXPECT_EQ(*ref.outcome(), Outcome::timeout);
  EXPECT_NEAR(*ref.decided_at(), 2.0, 1e-9);
  EXPECT_FALSE(ref.record().time_to_shot_s.has_value());
}

}  // namespace
}  // namespace spotkick::sim
