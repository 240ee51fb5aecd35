#include "sim/episode.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <fstream>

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
  const EpisodeModel seeing = EpisodeModel::load(scenario_file("seeing", "keeper: {script: none}\n"));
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

}  // namespace
}  // namespace spotkick::sim
