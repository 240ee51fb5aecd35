// End-to-end episodes through the CLI: the run --json contract and determinism.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <fstream>
#include <set>

#include "tests/integration/cli_runner.hpp"

namespace spotkick::testing {
namespace {

TEST(Episode, RunJsonHasTheContractKeysAndAConsistentOutcome) {
  const CliResult r = run_cli("run " + asset("scenarios/default.yaml") + " --seed 1 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"scenario", "seed", "outcome", "sim_time_s", "time_to_shot_s",
                          "crossing", "shot_speed_mps", "trace_len"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["scenario"], "default");
  EXPECT_EQ(j["seed"], 1);
  const std::string outcome = j["outcome"];
  EXPECT_TRUE((std::set<std::string>{"goal", "save", "miss", "out", "timeout"}.count(outcome)));
  if (outcome == "goal") {
    // A goal crossed the line between the posts, under the bar, after a real shot.
    ASSERT_TRUE(j["crossing"].is_array());
    EXPECT_LT(std::abs(j["crossing"][0].get<double>()), 1.3);
    EXPECT_LT(j["crossing"][1].get<double>(), 1.2);
    EXPECT_GT(j["shot_speed_mps"].get<double>(), 1.0);
    EXPECT_EQ(j["final_state"], "q5/wait");
  }
  if (outcome != "timeout") {
    ASSERT_TRUE(j["time_to_shot_s"].is_number());
    EXPECT_LT(j["time_to_shot_s"].get<double>(), j["sim_time_s"].get<double>());
  }
  // 30 Hz control ticks over the episode.
  EXPECT_NEAR(j["trace_len"].get<double>(), 30.0 * j["sim_time_s"].get<double>(), 2.0);
}

TEST(Episode, SameScenarioAndSeedGiveByteIdenticalJson) {
  const std::string cmd = "run " + asset("scenarios/default.yaml") + " --seed 7 --json";
  const CliResult a = run_cli(cmd);
  const CliResult b = run_cli(cmd);
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  const CliResult c = run_cli("run " + asset("scenarios/default.yaml") + " --seed 8 --json");
  EXPECT_NE(a.out, c.out);  // the seed matters (slip noise differs)
}

TEST(Episode, RecordWritesOneTraceLinePerTick) {
  const std::string dir = ::testing::TempDir() + "/rec_" + std::to_string(::getpid());
  const CliResult r =
      run_cli("run " + asset("scenarios/default.yaml") + " --seed 2 --json --record " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  std::ifstream in(dir + "/trace.jsonl");
  std::string line;
  size_t n = 0;
  std::set<std::string> top_states;
  while (std::getline(in, line)) {
    const nlohmann::json t = nlohmann::json::parse(line);
    top_states.insert(t["state"].get<std::string>().substr(0, 2));
    ++n;
  }
  EXPECT_EQ(n, j["trace_len"].get<size_t>());
  EXPECT_TRUE(top_states.count("q1"));
  EXPECT_TRUE(top_states.count("q4"));
}

}  // namespace
}  // namespace spotkick::testing
