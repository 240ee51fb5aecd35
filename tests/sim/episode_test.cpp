#include "sim/episode.hpp"

#include <gtest/gtest.h>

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
  EXPECT_EQ(r.profile.vision_s < 0.05, true);  // no image was classified
  EXPECT_EQ(r.final_state, "q5/wait");
}

}  // namespace
}  // namespace spotkick::sim
