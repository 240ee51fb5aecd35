// The keeper's ball filter against closed forms and scripted trajectories with seeded noise.
#include "behavior/keeper/ball_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace spotkick::behavior {
namespace {

constexpr double kDecel = 0.57;

TEST(BallTracker, PropagateIsTheConstantDecelerationClosedFormAndStops) {
  const Eigen::Vector4d s(1.0, 2.0, 3.0 * 0.6, 3.0 * 0.8);  // 3 m/s along (0.6, 0.8)
  const Eigen::Vector4d a = BallTracker::propagate(s, 1.5, kDecel);
  const double along = 3.0 * 1.5 - 0.5 * kDecel * 1.5 * 1.5;
  EXPECT_NEAR(a(0), 1.0 + 0.6 * along, 1e-12);
  EXPECT_NEAR(a(1), 2.0 + 0.8 * along, 1e-12);
  EXPECT_NEAR(a.tail<2>().norm(), 3.0 - kDecel * 1.5, 1e-12);
  // Past its stopping time it lies where v^2 / 2a put it.
  const Eigen::Vector4d stop = BallTracker::propagate(s, 100.0, kDecel);
  EXPECT_NEAR((stop.head<2>() - s.head<2>()).norm(), 9.0 / (2 * kDecel), 1e-9);
  EXPECT_EQ(stop.tail<2>().norm(), 0.0);
}

TEST(BallTracker, CrossingTimeSolvesTheQuadraticAndShortBallsDoNotReach) {
  const Eigen::Vector4d s(3.0, 0.0, 2.0, 0.5);
  const CrossingPrediction c = BallTracker::crossing_of(s, 10.0, 4.5, kDecel);
  ASSERT_TRUE(c.reaches);
  const double speed = std::hypot(2.0, 0.5), path = 1.5 * speed / 2.0;
  EXPECT_NEAR(c.y_m, 0.5 / 2.0 * 1.5, 1e-12);
  const double t = (speed - std::sqrt(speed * speed - 2 * kDecel * path)) / kDecel;
  EXPECT_NEAR(c.time_s, 10.0 + t, 1e-12);
  // The same ball at the crossing time is on the line.
  EXPECT_NEAR(BallTracker::propagate(s, t, kDecel)(0), 4.5, 1e-9);
  const CrossingPrediction slow =
      BallTracker::crossing_of(Eigen::Vector4d(3.0, 0.0, 1.0, 0.0), 0.0, 4.5, kDecel);
  EXPECT_FALSE(slow.reaches);  // 1 m/s rolls 0.88 m: short of 1.5 m
}

struct Trial {
  double y_error, t_error, sd_y, sd_t;
  int restarts;
};

// A ball still at the spot (3, 0) for 1 s, then kicked at SPEED toward (4.5, AIM_Y); seen at
// 30 Hz from a keeper at (4.5, 0) with the tracker's own noise model; predicted after
// FRAMES frames of the roll.
Trial kicked_ball(unsigned seed, double speed, double aim_y, int frames) {
  BallTrackerParams p;
  BallTracker tracker(p);
  std::mt19937 rng(seed);
  std::normal_distribution<double> unit;
  const Eigen::Vector2d spot(3.0, 0.0), keeper(4.5, 0.0);
  const Eigen::Vector2d dir = (Eigen::Vector2d(4.5, aim_y) - spot).normalized();
  const Eigen::Vector4d kicked(spot.x(), spot.y(), speed * dir.x(), speed * dir.y());
  const double kick_s = 1.0, dt = 1.0 / 30.0;
  for (int i = 0; i <= 30 + frames; ++i) {
    const double t = i * dt;
    const Eigen::Vector2d truth =
        t < kick_s ? spot
                   : Eigen::Vector2d(BallTracker::propagate(kicked, t - kick_s, kDecel).head<2>());
    const double d = (truth - keeper).norm();
    const double sd = p.meas_sd_m + p.meas_sd_per_m * d;
    tracker.update(t, truth + sd * Eigen::Vector2d(unit(rng), unit(rng)), d);
  }
  const CrossingPrediction truth = BallTracker::crossing_of(kicked, kick_s, 4.5, kDecel);
  const CrossingPrediction c = *tracker.crossing(4.5);
  return {c.y_m - truth.y_m, c.time_s - truth.time_s, c.sd_y_m, c.sd_time_s, tracker.restarts()};
}

TEST(BallTracker, AKickRestartsTheTrackAndTheCrossingIsFoundWithinAFewFrames) {
  const Trial t = kicked_ball(1, 3.0, 0.6, 6);
  EXPECT_EQ(t.restarts, 1);
  EXPECT_LT(std::abs(t.y_error), 0.15);
  EXPECT_LT(std::abs(t.t_error), 0.08);
}

TEST(BallTracker, ItsUncertaintyCoversItsErrors) {
  // Over seeded trials about 95 % of the errors lie within two of its own sigmas (a filter
  // that claims too little or too much fails this).
  int within_y = 0, within_t = 0, n = 200;
  double mean_sd_y = 0;
  for (int i = 0; i < n; ++i) {
    const Trial t = kicked_ball(100 + i, 2.5 + 0.01 * i, -0.9 + 0.009 * i, 8);
    within_y += std::abs(t.y_error) <= 2 * t.sd_y;
    within_t += std::abs(t.t_error) <= 2 * t.sd_t;
    mean_sd_y += t.sd_y / n;
  }
  EXPECT_GE(within_y, 0.85 * n);
  EXPECT_GE(within_t, 0.85 * n);
  EXPECT_LT(mean_sd_y, 0.3);  // and it is informative
}

TEST(BallTracker, ALoneFalseSightingIsDroppedAndTheTrackGoesOn) {
  BallTracker tracker;
  for (int i = 0; i < 20; ++i) tracker.update(i / 30.0, Eigen::Vector2d(3.0, 0.0), 1.5);
  EXPECT_FALSE(tracker.update(20 / 30.0, Eigen::Vector2d(2.0, 1.5), 2.0));  // held back
  EXPECT_TRUE(tracker.update(21 / 30.0, Eigen::Vector2d(3.0, 0.0), 1.5));
  EXPECT_EQ(tracker.restarts(), 0);
  EXPECT_NEAR(tracker.position().x(), 3.0, 1e-3);
  EXPECT_NEAR(tracker.velocity().norm(), 0.0, 0.05);
}

}  // namespace
}  // namespace spotkick::behavior
