// Batch episodes through the CLI: determinism across job counts and shards, resuming
// after SIGKILL, the summary files.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/integration/cli_runner.hpp"
#include "tests/support/source_paths.hpp"

namespace spotkick::testing {
namespace {

std::string fresh_dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "/batch_" + std::to_string(::getpid()) + "_" + name;
  std::system(("rm -rf " + d).c_str());
  return d;
}

// episodes.jsonl lines without wall time, sorted by (scenario, index).
std::vector<std::string> canonical(const std::vector<std::string>& files) {
  std::vector<std::pair<std::pair<std::string, long long>, std::string>> rows;
  for (const std::string& f : files) {
    std::ifstream in(f);
    std::string line;
    while (std::getline(in, line)) {
      nlohmann::ordered_json j = nlohmann::ordered_json::parse(line);
      j.erase("wall_s");
      rows.push_back({{j["scenario"], j["index"]}, j.dump()});
    }
  }
  std::sort(rows.begin(), rows.end());
  std::vector<std::string> out;
  for (auto& r : rows) out.push_back(r.second);
  return out;
}

const std::string kScenario = asset("scenarios/default.yaml");

TEST(Batch, JobsAndShardsGiveByteIdenticalEpisodes) {
  const std::string one = fresh_dir("j1"), two = fresh_dir("j2"), s0 = fresh_dir("s0"),
                    s1 = fresh_dir("s1");
  const std::string common = "batch " + kScenario + " --episodes 4 --seed 5 --out ";
  ASSERT_EQ(run_cli(common + one + " --jobs 1").status, 0);
  ASSERT_EQ(run_cli(common + two + " --jobs 2").status, 0);
  ASSERT_EQ(run_cli(common + s0 + " --jobs 1 --shard 0/2").status, 0);
  // Shard 1/2 the way a Kubernetes indexed job gives it.
  ASSERT_EQ(run_cli_env("JOB_COMPLETION_INDEX=1", common + s1 + " --jobs 1 --shards 2").status, 0);
  const auto a = canonical({one + "/episodes.jsonl"});
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(a, canonical({two + "/episodes.jsonl"}));
  EXPECT_EQ(canonical({s0 + "/episodes.jsonl"}).size(), 2u);
  EXPECT_EQ(a, canonical({s0 + "/episodes.jsonl", s1 + "/episodes.jsonl"}));
  EXPECT_EQ(run_cli("stats " + s0 + "/episodes.jsonl " + s1 + "/episodes.jsonl").status, 0);
  // One shard alone has gaps the merge refuses.
  const CliResult stats = run_cli("stats " + s0 + "/episodes.jsonl --json");
  EXPECT_EQ(stats.status, 2);
  EXPECT_NE(stats.err.find("missing index 1"), std::string::npos) << stats.err;
}

// Review regression: the summary of an empty shard (more shards than episodes) was refused
// as a lost result; alone, an empty results file still is.
TEST(Batch, AShardWithNoEpisodesSucceedsButAnEmptyResultsFileIsAnError) {
  const std::string dir = fresh_dir("empty_shard");
  const CliResult r = run_cli("batch " + asset("scenarios/no_keeper.yaml") +
                              " --episodes 1 --seed 3 --shard 1/2 --out " + dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("ran 0"), std::string::npos) << r.err;
  const CliResult stats = run_cli("stats " + dir + "/episodes.jsonl");
  EXPECT_EQ(stats.status, 2);
  EXPECT_NE(stats.err.find("no episodes in the file"), std::string::npos) << stats.err;
}

TEST(Batch, ResumesAfterSigkillWithEveryEpisodeExactlyOnce) {
  const std::string dir = fresh_dir("kill");
  const std::string cmd = std::string(SPOTKICK_BIN) + " batch " + kScenario +
                          " --episodes 6 --jobs 2 --seed 9 --out " + dir;
  // Kill it hard as soon as the first episode line is out.
  std::system(("mkdir -p " + dir + "; (" + cmd + " >/dev/null 2>&1 & pid=$!; while [ ! -s " + dir +
               "/episodes.jsonl ]; do sleep 0.02; done; kill -9 $pid; wait $pid) 2>/dev/null")
                  .c_str());
  const size_t before = canonical({dir + "/episodes.jsonl"}).size();
  EXPECT_LT(before, 6u);
  const CliResult r =
      run_cli("batch " + kScenario + " --episodes 6 --jobs 2 --seed 9 --out " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("skipped " + std::to_string(before)), std::string::npos) << r.err;
  const auto rows = canonical({dir + "/episodes.jsonl"});
  ASSERT_EQ(rows.size(), 6u);
  for (long long i = 0; i < 6; ++i) EXPECT_EQ(nlohmann::json::parse(rows[i])["index"], i);
  // The same episodes as an uninterrupted run.
  const std::string clean = fresh_dir("clean");
  ASSERT_EQ(run_cli("batch " + kScenario + " --episodes 6 --jobs 2 --seed 9 --out " + clean).status,
            0);
  EXPECT_EQ(rows, canonical({clean + "/episodes.jsonl"}));
  struct stat st {};
  EXPECT_EQ(::stat((clean + "/shotmap.png").c_str(), &st), 0);
  EXPECT_EQ(::stat((clean + "/summary.csv").c_str(), &st), 0);
  std::ifstream summary(clean + "/summary.json");
  const nlohmann::json s = nlohmann::json::parse(summary);
  EXPECT_EQ(s["scenarios"][0]["episodes"], 6);
}

TEST(Batch, AnEpisodeWithNumericalTroubleIsRecordedAndTheBatchGoesOn) {
  const std::string dir = fresh_dir("fault");
  const std::string fault = ::testing::TempDir() + "/fault_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(fault) << "name: fault\nfault: {corrupt_ball_at_s: 0.5}\n";
  const CliResult r = run_cli("batch " + fault + " " + asset("scenarios/no_keeper.yaml") +
                              " --episodes 2 --jobs 2 --out " + dir);
  EXPECT_EQ(r.status, 1);  // errors make the batch fail, after it ran everything
  const auto rows = canonical({dir + "/episodes.jsonl"});
  ASSERT_EQ(rows.size(), 4u);
  for (const std::string& row : rows) {
    const nlohmann::json j = nlohmann::json::parse(row);
    if (j["scenario"] == "fault") {
      EXPECT_EQ(j["outcome"], "error");
      EXPECT_NE(j["error"].get<std::string>().find("not finite"), std::string::npos);
    } else {
      EXPECT_EQ(j["outcome"], "goal");
    }
  }
}

}  // namespace
}  // namespace spotkick::testing
