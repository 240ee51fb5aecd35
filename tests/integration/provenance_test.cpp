// Results that cannot lie (the new-user audit): a resume or a merge never mixes two
// experiments, input errors are found before the first episode, `error` episodes are
// re-run, and a huge or deep --out request gives a clear answer.
#include <gtest/gtest.h>
#include <unistd.h>
#include <algorithm>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/integration/cli_runner.hpp"

namespace spotkick::testing {
namespace {

std::string fresh_dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "/prov_" + std::to_string(::getpid()) + "_" + name;
  std::system(("rm -rf '" + d + "' && mkdir -p '" + d + "'").c_str());
  return d;
}

// Oracle percepts and no keeper: a few hundred ms per episode, no rendering.
std::string write_scenario(const std::string& dir, const std::string& extra = "") {
  const std::string path = dir + "/quick.yaml";
  std::ofstream(path) << "name: quick\nperception: {source: oracle}\nkeeper: {script: none}\n"
                      << extra;
  return path;
}

std::vector<nlohmann::json> lines_of(const std::string& file) {
  std::vector<nlohmann::json> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  return out;
}

std::string sha256sum(const std::string& file) {
  FILE* p = ::popen(("sha256sum '" + file + "'").c_str(), "r");
  char buf[65] = {};
  const size_t n = p ? std::fread(buf, 1, 64, p) : 0;
  if (p) ::pclose(p);
  return std::string(buf, n);
}

TEST(Provenance, EveryLineAndTheSummaryCarryIt) {
  const std::string d = fresh_dir("carry");
  const std::string s = write_scenario(d);
  ASSERT_EQ(run_cli("batch " + s + " --episodes 2 --seed 9 --out " + d + "/out").status, 0);
  const auto lines = lines_of(d + "/out/episodes.jsonl");
  ASSERT_EQ(lines.size(), 2u);
  for (const auto& l : lines) {
    const auto& p = l.at("provenance");
    EXPECT_EQ(p.at("batch_seed"), 9);
    EXPECT_EQ(p.at("spotkick"), "0.1.0");
    EXPECT_FALSE(p.at("git").get<std::string>().empty());
    // The digests are those of the files used, by an independent implementation.
    EXPECT_EQ(p.at("inputs").at("scenario"), sha256sum(s));
    EXPECT_EQ(p.at("inputs").at("behavior"), sha256sum(asset("behavior/paper.yaml")));
    EXPECT_EQ(p.at("inputs").at("colors"), sha256sum(asset("colors/default.yaml")));
    EXPECT_EQ(p.at("inputs").at("urdf"), sha256sum(asset("robot/kicker.urdf")));
    EXPECT_EQ(p.at("inputs").at("motions").get<std::string>().size(), 64u);
    // No keeper: no keeper position at the shot (not a keeper at the origin).
    EXPECT_TRUE(l.at("keeper_at_shot").is_null()) << l.dump();
  }
  std::ifstream summary(d + "/out/summary.json");
  const nlohmann::json j = nlohmann::json::parse(summary);
  EXPECT_EQ(j.at("provenance").at("quick"), lines[0].at("provenance"));
}

// The README's recipe: a batch line's own "seed" replays that episode with `run --seed`.
TEST(Provenance, ABatchEpisodeReplaysWithRunAndItsSeed) {
  const std::string d = fresh_dir("replay");
  const std::string s = asset("scenarios/keeper_dive.yaml");
  ASSERT_EQ(run_cli("batch " + s + " --episodes 2 --seed 77 --out " + d + "/out").status, 0);
  for (nlohmann::json line : lines_of(d + "/out/episodes.jsonl")) {
    const CliResult r = run_cli("run " + s + " --seed " + line.at("seed").dump() + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    nlohmann::json run = nlohmann::json::parse(r.out);
    for (const char* batch_only : {"index", "provenance", "wall_s"}) line.erase(batch_only);
    EXPECT_EQ(run, line);
  }
}

TEST(Provenance, ResumeWithAnotherSeedIsRefused) {
  const std::string d = fresh_dir("seed");
  const std::string s = write_scenario(d);
  ASSERT_EQ(run_cli("batch " + s + " --episodes 2 --seed 1 --out " + d + "/out").status, 0);
  const CliResult r = run_cli("batch " + s + " --episodes 4 --seed 2 --out " + d + "/out");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("episodes.jsonl:1: key 'provenance'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("batch seed 1, now 2"), std::string::npos) << r.err;
  EXPECT_EQ(lines_of(d + "/out/episodes.jsonl").size(), 2u);  // nothing appended
  // The same seed resumes.
  const CliResult ok = run_cli("batch " + s + " --episodes 4 --seed 1 --out " + d + "/out");
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_NE(ok.err.find("ran 2, skipped 2"), std::string::npos) << ok.err;
}

TEST(Provenance, ResumeAfterEditingTheScenarioIsRefused) {
  const std::string d = fresh_dir("edit");
  const std::string s = write_scenario(d);
  ASSERT_EQ(run_cli("batch " + s + " --episodes 1 --seed 1 --out " + d + "/out").status, 0);
  write_scenario(d, "time_limit_s: 30\n");  // same name, other content
  const CliResult r = run_cli("batch " + s + " --episodes 2 --seed 1 --out " + d + "/out");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("the scenario input (sha256"), std::string::npos) << r.err;
}

TEST(Provenance, StatsRefusesToMergeExperimentsUnlessAllowed) {
  const std::string d = fresh_dir("merge");
  const std::string s = write_scenario(d);
  ASSERT_EQ(run_cli("batch " + s + " --episodes 2 --seed 1 --shard 0/2 --out " + d + "/a").status,
            0);
  ASSERT_EQ(run_cli("batch " + s + " --episodes 2 --seed 2 --shard 1/2 --out " + d + "/b").status,
            0);
  const std::string files = d + "/a/episodes.jsonl " + d + "/b/episodes.jsonl";
  const CliResult r = run_cli("stats " + files);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("b/episodes.jsonl:1: key 'provenance'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("batch seed 1, now 2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--allow-mixed"), std::string::npos) << r.err;
  EXPECT_EQ(run_cli("stats " + files + " --allow-mixed").status, 0);
}

TEST(InputErrors, ATableStateWithoutAnOptionFailsBeforeTheFirstEpisode) {
  const std::string d = fresh_dir("table");
  std::ifstream in(asset("behavior/paper.yaml"));
  std::string table((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (size_t at; (at = table.find("q5")) != std::string::npos;) table.replace(at, 2, "q9");
  // q9 is not one of the paper's ids, and without `option:` it names none.
  const std::string named = ", option: done}";
  table.replace(table.find(named), named.size(), "}");
  std::ofstream(d + "/q9.yaml") << table;
  const std::string s = write_scenario(d, "behavior: q9.yaml\n");
  const CliResult r = run_cli("batch " + s + " --episodes 2 --out " + d + "/out");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("q9.yaml:9: key 'states[5].id': state 'q9' names no option"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(lines_of(d + "/out/episodes.jsonl").empty());
  EXPECT_EQ(run_cli("run " + s).status, 2);
}

TEST(InputErrors, AColourFileWithoutAClassThePerceptsNeedIsRefused) {
  const std::string d = fresh_dir("colors");
  std::ifstream in(asset("colors/default.yaml"));
  std::string colors((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t from = colors.find("  - name: keeper"), to = colors.find("  - name: field");
  ASSERT_NE(from, std::string::npos);
  std::ofstream(d + "/no_keeper.yaml") << colors.substr(0, from) + colors.substr(to);
  const std::string path = d + "/camera.yaml";
  std::ofstream(path) << "name: c\ncolors: no_keeper.yaml\nkeeper: {script: static}\n";
  const CliResult r = run_cli("batch " + path + " --episodes 1 --out " + d + "/out");
  EXPECT_EQ(r.status, 2);
  const std::string kept = colors.substr(0, from);
  // The error names the line of the classes' list: its first item, the line after "classes:".
  const long list_line =
      2 + std::count(kept.begin(), kept.begin() + static_cast<long>(kept.find("classes:")), '\n');
  EXPECT_NE(r.err.find("no_keeper.yaml:" + std::to_string(list_line) +
                       ": key 'classes': no class named 'keeper'"),
            std::string::npos)
      << r.err;
  // Without a keeper the class is not needed.
  std::ofstream(path) << "name: c\ncolors: no_keeper.yaml\nkeeper: {script: none}\n";
  EXPECT_EQ(run_cli("render " + path).status, 0);
}

TEST(InputErrors, ErrorEpisodesRunAgainOnResume) {
  const std::string d = fresh_dir("rerun");
  // Numerical trouble injected at 0.5 s: an `error` outcome, the one kind a resume retries.
  const std::string s = write_scenario(d, "fault: {corrupt_ball_at_s: 0.5}\n");
  const CliResult first = run_cli("batch " + s + " --episodes 2 --out " + d + "/out");
  EXPECT_EQ(first.status, 1);
  ASSERT_EQ(lines_of(d + "/out/episodes.jsonl").size(), 2u);
  const CliResult again = run_cli("batch " + s + " --episodes 2 --out " + d + "/out");
  EXPECT_EQ(again.status, 1);
  EXPECT_NE(again.err.find("ran 2, skipped 0"), std::string::npos) << again.err;
  const auto lines = lines_of(d + "/out/episodes.jsonl");
  ASSERT_EQ(lines.size(), 2u);  // replaced, not appended
  for (const auto& l : lines) EXPECT_EQ(l.at("outcome"), "error");
  EXPECT_EQ(run_cli("stats " + d + "/out/episodes.jsonl").status, 0);
}

TEST(InputErrors, AHugeEpisodeCountIsRefusedAtOnce) {
  const std::string d = fresh_dir("huge");
  const CliResult r =
      run_cli("batch " + write_scenario(d) + " --episodes 99999999999 --out " + d + "/out");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--episodes 99999999999: at most 100000000 per scenario"), std::string::npos)
      << r.err;
}

TEST(InputErrors, OutputParentsAreCreatedAndABlockedPathIsNamed) {
  const std::string d = fresh_dir("parents");
  const std::string s = write_scenario(d);
  EXPECT_EQ(run_cli("batch " + s + " --episodes 1 --out " + d + "/a/b/shard-0").status, 0);
  EXPECT_EQ(lines_of(d + "/a/b/shard-0/episodes.jsonl").size(), 1u);
  std::ofstream(d + "/file") << "x";
  const CliResult r = run_cli("batch " + s + " --episodes 1 --out " + d + "/file/sub");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/file/sub: cannot create the output directory: Not a directory"),
            std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace spotkick::testing
