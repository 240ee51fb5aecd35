// The agent goalkeeper end to end (sim/episode/keeper_agent_policy.hpp): its decisions come
// from its own rendered images only, and a slower camera makes it slower.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sim/episode/episode.hpp"
#include "sim/episode/result_json.hpp"
#include "sim/render/render_egl.hpp"
#include "tests/integration/cli_runner.hpp"

namespace spotkick::testing {
namespace {

// A scenario file in the test's temporary folder: the agent keeper against the kicker's
// oracle percepts (no kicker camera) through the ideal camera (cheap frames); KEEPER is the
// rest of the keeper section.
std::string agent_scenario(const std::string& name, const std::string& keeper) {
  const std::string path =
      ::testing::TempDir() + "/" + name + "_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(path) << "name: " << name
                      << "\nperception: {source: oracle}\ncamera: {model: ideal}\nkeeper: {"
                      << keeper << "}\n";
  return path;
}

std::string agent(double rate_hz) {
  return "policy: agent, camera_rate_hz: " + std::to_string(rate_hz) +
         ", colors: " + asset("colors/ideal_keeper.yaml");
}

// The result line and the keeper's trace of SEED.
std::string played(const sim::EpisodeModel& model, std::uint64_t seed, bool garbage,
                   sim::EglContext& context, sim::EpisodeResult* out = nullptr) {
  sim::EpisodeOptions options;
  options.keep_trace = true;
  options.keeper_truth_garbage = garbage;
  const sim::EpisodeResult r = sim::run_episode(model, seed, context, options);
  std::string text = sim::result_to_json(r).dump() + "\n";
  for (const behavior::TraceEntry& e : r.keeper_trace) text += sim::trace_to_json(e).dump() + "\n";
  if (out) *out = r;
  return text;
}

TEST(KeeperAgentEpisode, ItsDecisionsComeFromItsImagesOnlyGarbageTruthChangesNothing) {
  std::unique_ptr<sim::EglContext> context = sim::EglContext::create();
  const sim::EpisodeModel model = sim::EpisodeModel::load(agent_scenario("agent_truth", agent(30)));
  int dived = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    sim::EpisodeResult r;
    const std::string honest = played(model, seed, false, *context, &r);
    EXPECT_EQ(played(model, seed, true, *context), honest) << "seed " << seed;
    EXPECT_GT(r.keeper_trace.size(), 100u);  // it decided every camera tick
    dived += r.keeper.dived;
  }
  EXPECT_GE(dived, 1);  // the decisions compared include dives
  // The probe bites: a scripted keeper reads the truth and its play changes.
  const sim::EpisodeModel scripted =
      sim::EpisodeModel::load(agent_scenario("scripted_truth", "policy: dive"));
  EXPECT_NE(played(scripted, 1, true, *context), played(scripted, 1, false, *context));
}

TEST(KeeperAgentEpisode, AtFifteenHertzItReactsLater) {
  std::unique_ptr<sim::EglContext> context = sim::EglContext::create();
  std::vector<double> reaction[2];
  int i = 0;
  for (double rate : {30.0, 15.0}) {
    const sim::EpisodeModel model =
        sim::EpisodeModel::load(agent_scenario("agent_rate", agent(rate)));
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      sim::EpisodeResult r;
      played(model, seed, false, *context, &r);
      ASSERT_TRUE(r.keeper.reaction_s) << rate << " Hz seed " << seed;
      reaction[i].push_back(*r.keeper.reaction_s);
    }
    std::sort(reaction[i].begin(), reaction[i].end());
    ++i;
  }
  const double median30 = reaction[0][4], median15 = reaction[1][4];
  // Between one frame and half a second, and later by at least half a 30 Hz frame at 15 Hz.
  EXPECT_GE(median30, 1.0 / 30.0);
  EXPECT_LE(median30, 0.5);
  EXPECT_GT(median15, median30 + 0.5 / 30.0) << median15 << " vs " << median30;
}

}  // namespace
}  // namespace spotkick::testing
