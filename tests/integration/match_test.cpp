// Shoot-outs and tournaments through the CLI on the ideal camera (cheap frames): a match is
// byte-identical across runs and follows the rules trial by trial; a tournament gives the
// same matches for any job count, the same standings merged from two shards, and resumes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "sim/match/match.hpp"
#include "sim/match/shootout.hpp"
#include "tests/integration/cli_runner.hpp"

namespace spotkick::testing {
namespace {

std::string fresh_dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "/match_" + std::to_string(::getpid()) + "_" + name;
  std::system(("rm -rf " + d).c_str());
  return d;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string teams(std::initializer_list<const char*> names) {
  std::string s;
  for (const char* n : names) s += " " + asset(std::string("teams/") + n + ".yaml");
  return s;
}

TEST(MatchCli, IsByteIdenticalAcrossRunsAndFollowsTheRulesTrialByTrial) {
  const std::string cmd = "match" + teams({"paper", "ideal"}) + " --camera ideal --seed 3 --json";
  const CliResult a = run_cli(cmd), b = run_cli(cmd);
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  const nlohmann::json m = nlohmann::json::parse(a.out);
  EXPECT_EQ(m["teams"], nlohmann::json::array({"paper", "ideal"}));
  // Replays the trials through the rules: each trial is the one they ask for, with the
  // seed of its index, and the last one is the one that decided the match.
  sim::Shootout rules(0);
  const auto& trials = m["trials"];
  ASSERT_GE(trials.size(), 6u);
  for (size_t i = 0; i < trials.size(); ++i) {
    ASSERT_FALSE(rules.decided()) << "trial " << i << " after the result was decided";
    EXPECT_EQ(trials[i]["index"], i);
    EXPECT_EQ(trials[i]["kicking_team"], m["teams"][rules.next_team()]);
    EXPECT_EQ(trials[i]["seed"], sim::trial_seed(3, static_cast<int>(i)));
    EXPECT_NE(trials[i]["outcome"], "error") << trials[i].dump();
    rules.record(trials[i]["outcome"] == "goal");
  }
  EXPECT_TRUE(rules.decided());
  EXPECT_EQ(m["score"], nlohmann::json::array({rules.score()[0], rules.score()[1]}));
  EXPECT_EQ(m["sudden_death_rounds"], rules.sudden_death_rounds());
  if (rules.winner()) {
    EXPECT_EQ(m["winner"], m["teams"][*rules.winner()]);
  } else {
    EXPECT_TRUE(m["winner"].is_null());
  }
}

// The shipped teams' short tournament (one match per pairing of three of them, so that it
// stays cheap): two jobs against two shards of one job each, then merged.
TEST(TournamentCli, JobCountsShardsAndResumesGiveTheSameMatchesAndStandings) {
  const std::string args =
      "tournament" + teams({"paper", "ideal", "agent"}) + " --camera ideal --matches 1 --seed 5";
  const std::string full = fresh_dir("full"), s0 = fresh_dir("s0"), s1 = fresh_dir("s1");
  const CliResult r = run_cli(args + " --jobs 2 --out " + full);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string matches = slurp(full + "/matches.jsonl");
  EXPECT_EQ(std::count(matches.begin(), matches.end(), '\n'), 3);  // 3 pairings x 1
  for (const std::string& line : lines_of(matches))
    EXPECT_EQ(nlohmann::json::parse(line)["errors"], 0) << line;
  ASSERT_EQ(run_cli(args + " --jobs 1 --shard 0/2 --out " + s0).status, 0);
  ASSERT_EQ(run_cli(args + " --jobs 1 --shard 1/2 --out " + s1).status, 0);
  // The same match lines, byte for byte, whichever process and job count played them.
  std::vector<std::string> sharded = lines_of(slurp(s0 + "/matches.jsonl"));
  for (const std::string& l : lines_of(slurp(s1 + "/matches.jsonl"))) sharded.push_back(l);
  std::vector<std::string> whole = lines_of(matches);
  std::sort(sharded.begin(), sharded.end());
  std::sort(whole.begin(), whole.end());
  EXPECT_EQ(sharded, whole);
  // Merged by `standings`: the whole tournament's standings.
  const CliResult merged =
      run_cli("standings " + s0 + "/matches.jsonl " + s1 + "/matches.jsonl --json");
  ASSERT_EQ(merged.status, 0) << merged.err;
  EXPECT_EQ(nlohmann::json::parse(merged.out),
            nlohmann::json::parse(slurp(full + "/standings.json")));
  // A shard's file twice is the same match twice: refused.
  const CliResult twice = run_cli("standings " + s0 + "/matches.jsonl " + s0 + "/matches.jsonl");
  EXPECT_EQ(twice.status, 2);
  EXPECT_NE(twice.err.find("is also line"), std::string::npos) << twice.err;
  // A rerun plays nothing; another seed on the same folder is refused.
  const CliResult again = run_cli(args + " --jobs 2 --out " + full);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("played 0 matches"), std::string::npos) << again.err;
  EXPECT_EQ(slurp(full + "/matches.jsonl"), matches);
  const CliResult other = run_cli("tournament" + teams({"paper", "ideal", "agent"}) +
                                  " --camera ideal --matches 1 --seed 6 --out " + full);
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find("belongs to another tournament"), std::string::npos) << other.err;
}

TEST(TournamentCli, BadInputIsAClearError) {
  const CliResult one_team =
      run_cli("tournament" + teams({"paper"}) + " --out " + fresh_dir("bad"));
  EXPECT_EQ(one_team.status, 2);
  EXPECT_NE(one_team.err.find("at least two team"), std::string::npos) << one_team.err;
  const CliResult twice =
      run_cli("tournament" + teams({"paper", "paper"}) + " --out " + fresh_dir("bad"));
  EXPECT_EQ(twice.status, 2);
  EXPECT_NE(twice.err.find("used twice"), std::string::npos) << twice.err;
  const CliResult zero =
      run_cli("tournament" + teams({"paper", "ideal"}) + " --matches 0 --out " + fresh_dir("bad"));
  EXPECT_EQ(zero.status, 2);
  EXPECT_NE(zero.err.find("--matches 0"), std::string::npos) << zero.err;
  // A scenario with venue keys is no team.
  const CliResult scenario_as_team =
      run_cli("match " + asset("scenarios/dim_light.yaml") + teams({"paper"}));
  EXPECT_EQ(scenario_as_team.status, 2);
  EXPECT_NE(scenario_as_team.err.find("dim_light.yaml"), std::string::npos) << scenario_as_team.err;
  EXPECT_NE(scenario_as_team.err.find("not a team's key"), std::string::npos)
      << scenario_as_team.err;
}

}  // namespace
}  // namespace spotkick::testing
