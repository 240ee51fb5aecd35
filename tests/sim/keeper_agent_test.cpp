#include "sim/keeper_agent.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace spotkick::sim {
namespace {

Scenario with_keeper(const std::string& keeper_yaml) {
  return parse_scenario("keeper: " + keeper_yaml + "\n", "k.yaml", ".");
}

// Runs the agent for SECONDS with the ball resting on the spot, or rolling at BALL_V from it.
std::vector<double> ys(const Scenario& s, double seconds, Eigen::Vector3d ball_v = {0, 0, 0},
                       std::uint64_t seed = 1) {
  KeeperAgent k(s, Rng(seed));
  std::vector<double> out;
  Eigen::Vector3d p(s.ball.spot.x(), s.ball.spot.y(), 0.07);
  for (int i = 0; i < seconds * 500; ++i) {
    p += ball_v * 0.002;
    out.push_back(k.step(i * 0.002, 0.002, p, ball_v).translation().y());
    EXPECT_NEAR(k.pose().translation().x(), 4.5 - 0.5 * s.keeper.depth_m, 1e-12);  // on its line
  }
  return out;
}

TEST(KeeperAgent, StaticStaysPut) {
  for (double y : ys(with_keeper("{script: static, y_m: 0.4}"), 2.0)) EXPECT_DOUBLE_EQ(y, 0.4);
}

TEST(KeeperAgent, SwayFollowsItsSine) {
  const std::vector<double> y = ys(with_keeper("{script: sway, amplitude_m: 0.5, period_s: 4}"), 4);
  EXPECT_NEAR(y[499], 0.5 * std::sin(2 * M_PI * 1.0 / 4), 1e-9);    // t = 1 s
  EXPECT_NEAR(y[1499], 0.5 * std::sin(2 * M_PI * 3.0 / 4), 1e-9);   // t = 3 s
}

TEST(KeeperAgent, RandomWalkStaysInRangeAtItsSpeedAndIsSeeded) {
  const Scenario s = with_keeper("{script: random_walk, amplitude_m: 0.6, speed_mps: 0.25}");
  const std::vector<double> a = ys(s, 20, {0, 0, 0}, 3), b = ys(s, 20, {0, 0, 0}, 3),
                            c = ys(s, 20, {0, 0, 0}, 4);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  double travelled = 0;
  for (size_t i = 1; i < a.size(); ++i) {
    EXPECT_LE(std::abs(a[i] - a[i - 1]), 0.25 * 0.002 + 1e-12);
    EXPECT_LE(std::abs(a[i]), 0.6 + 1e-12);
    travelled += std::abs(a[i] - a[i - 1]);
  }
  EXPECT_GT(travelled, 1.0);  // it really walks
}

TEST(KeeperAgent, TrackBallFollowsTheBallLateAndSpeedLimited) {
  Scenario s = with_keeper("{script: track_ball, reaction_delay_s: 0.3, max_speed_mps: 0.3, noise_m: 0}");
  s.ball.spot = {3.0, 0.0};
  // The ball rolls sideways at 0.2 m/s (slower than the keeper's limit).
  const std::vector<double> y = ys(s, 3.0, {0.0, 0.2, 0.0});
  EXPECT_NEAR(y.back(), 0.2 * (3.0 - 0.3), 0.02);  // 0.3 s behind
  EXPECT_NEAR(y[100], 0.0, 1e-3);  // before the delay it only sees the first sample
}

TEST(KeeperAgent, DiveWaitsForTheKickThenGoesTowardTheCrossingPoint) {
  const Scenario s = with_keeper("{script: dive, reaction_delay_s: 0.2, dive_speed_mps: 1.5}");
  KeeperAgent k(s, Rng(1));
  Eigen::Vector3d p(3.0, 0.0, 0.07);
  const Eigen::Vector3d v(3.0, 0.9, 0.0);  // crosses x = 4.5 at y = 0.45
  for (int i = 0; i < 200; ++i) k.step(i * 0.002, 0.002, p, Eigen::Vector3d::Zero());
  EXPECT_DOUBLE_EQ(k.pose().translation().y(), 0.0);  // no kick yet: stays
  for (int i = 200; i < 700; ++i) {
    p += v * 0.002;
    k.step(i * 0.002, 0.002, p, v);
  }
  EXPECT_NEAR(k.pose().translation().y(), 0.45, 1e-9);
  // Tipped toward +y: its up axis leans to +y.
  EXPECT_GT((k.pose().linear() * Eigen::Vector3d::UnitZ()).y(), 0.5);
}

}  // namespace
}  // namespace spotkick::sim

namespace spotkick::sim {
namespace {

// Time at which the dive keeper first moves after a kick at t = 0.4 s, for SEED.
double dive_start(const Scenario& s, std::uint64_t seed) {
  KeeperAgent k(s, Rng(seed));
  Eigen::Vector3d p(3.0, 0.0, 0.07);
  const Eigen::Vector3d v(3.0, 0.9, 0.0);
  for (int i = 0; i < 1000; ++i) {
    const bool kicked = i >= 200;
    if (kicked) p += v * 0.002;
    k.step(i * 0.002, 0.002, p, kicked ? v : Eigen::Vector3d::Zero());
    if (k.pose().translation().y() != 0.0) return i * 0.002;
  }
  return -1;
}

TEST(KeeperAgent, DiveReactionDelayIsDrawnPerEpisodeWithItsJitter) {
  const Scenario s = parse_scenario(
      "keeper: {script: dive, reaction_delay_s: 0.4, reaction_jitter_s: 0.05}\n", "k.yaml", ".");
  double sum = 0, sum2 = 0;
  const int n = 200;
  for (int seed = 0; seed < n; ++seed) {
    // In play once the ball has moved 5 cm: 8 steps of 3.13 m/s * 2 ms after the kick.
    const double delay = dive_start(s, seed) - (0.4 + 8 * 0.002);
    sum += delay;
    sum2 += delay * delay;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.4, 0.012);  // standard error 0.05 / sqrt(200) = 0.0035, plus 2 ms steps
  EXPECT_NEAR(sd, 0.05, 0.012);
  EXPECT_EQ(dive_start(s, 7), dive_start(s, 7));
}

}  // namespace
}  // namespace spotkick::sim
