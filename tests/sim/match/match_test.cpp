// A match's bookkeeping: which team kicks, with which seed, and its JSON, over scripted
// trial results (the episodes themselves are the integration tests').
#include "sim/match/match.hpp"
#include "sim/match/tournament.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace spotkick::sim {
namespace {

nlohmann::ordered_json episode(const std::string& outcome, std::uint64_t seed) {
  nlohmann::ordered_json j;
  j["scenario"] = "default";
  j["seed"] = seed;
  j["outcome"] = outcome;
  j["crossing"] = {0.25, 0.1};
  return j;
}

TEST(Match, TrialSeedsDependOnTheMatchSeedAndIndexOnly) {
  std::set<std::uint64_t> seeds;
  for (int i = 0; i < 40; ++i) seeds.insert(trial_seed(7, i));
  EXPECT_EQ(seeds.size(), 40u);
  EXPECT_EQ(trial_seed(7, 3), trial_seed(7, 3));
  EXPECT_NE(trial_seed(7, 3), trial_seed(8, 3));
}

TEST(Match, PlaysTheScriptedResultsInOrderAndStopsWhenDecided) {
  // Team 0 scores everything, team 1 nothing: 3-0 after six trials.
  std::vector<std::pair<int, std::uint64_t>> asked;
  const MatchState m = play_match({"red", "blue"}, 11, 0, [&](int team, std::uint64_t seed) {
    asked.push_back({team, seed});
    return episode(team == 0 ? "goal" : "save", seed);
  });
  ASSERT_EQ(asked.size(), 6u);
  for (size_t i = 0; i < asked.size(); ++i) {
    EXPECT_EQ(asked[i].first, static_cast<int>(i % 2));
    EXPECT_EQ(asked[i].second, trial_seed(11, static_cast<int>(i)));
  }
  const nlohmann::ordered_json j = match_to_json(m);
  EXPECT_EQ(j["teams"], nlohmann::ordered_json::array({"red", "blue"}));
  EXPECT_EQ(j["seed"], 11u);
  EXPECT_EQ(j["first"], "red");
  EXPECT_EQ(j["score"], nlohmann::ordered_json::array({3, 0}));
  EXPECT_EQ(j["winner"], "red");
  EXPECT_EQ(j["sudden_death_rounds"], 0);
  ASSERT_EQ(j["trials"].size(), 6u);
  EXPECT_EQ(j["trials"][1]["index"], 1);
  EXPECT_EQ(j["trials"][1]["kicking_team"], "blue");
  EXPECT_EQ(j["trials"][1]["outcome"], "save");
  EXPECT_EQ(j["trials"][1]["seed"], trial_seed(11, 1));
  EXPECT_EQ(j["trials"][1]["crossing"][0], 0.25);  // the episode's fields follow
  const std::string text = match_to_text(m);
  EXPECT_NE(text.find("red 3 - 0 blue: red wins"), std::string::npos) << text;
}

TEST(Match, TheSecondTeamKicksFirstWhenAskedAndErrorsAreNoGoals) {
  int n = 0;
  const MatchState m = play_match({"red", "blue"}, 5, 1, [&](int team, std::uint64_t seed) {
    ++n;
    // blue's trials end in error, red scores: red wins though it kicks second.
    return episode(team == 1 ? "error" : "goal", seed);
  });
  EXPECT_EQ(m.trials().front().kicking_team, 1);
  EXPECT_EQ(m.rules().winner(), 0);
  EXPECT_EQ(m.errors(), n / 2);
  EXPECT_EQ(match_to_json(m)["errors"], n / 2);
  EXPECT_EQ(match_to_json(m)["first"], "blue");
}

TEST(Match, ADrawHasNoWinner) {
  const MatchState m =
      play_match({"a", "b"}, 1, 0, [](int, std::uint64_t s) { return episode("goal", s); });
  EXPECT_EQ(m.trials().size(), 10u + 2u * kMaxSuddenDeathRounds);
  EXPECT_TRUE(match_to_json(m)["winner"].is_null());
  EXPECT_EQ(match_to_json(m)["sudden_death_rounds"], kMaxSuddenDeathRounds);
}

// A tournament's schedule: every pairing M times, the first kick alternating, and shards
// that split it into disjoint parts whose union is the whole.
TEST(Tournament, ScheduleAlternatesTheFirstKickAndShardsPartitionIt) {
  const std::vector<ScheduledMatch> all = schedule_matches(4, 3, 0, 1);
  ASSERT_EQ(all.size(), 6u * 3u);
  std::set<std::tuple<size_t, size_t, long long>> whole;
  for (const ScheduledMatch& s : all) {
    EXPECT_LT(s.i, s.j);
    EXPECT_EQ(s.first, static_cast<int>(s.m % 2));
    whole.insert({s.i, s.j, s.m});
  }
  EXPECT_EQ(whole.size(), all.size());
  std::set<std::tuple<size_t, size_t, long long>> merged;
  size_t total = 0;
  for (int k = 0; k < 4; ++k)
    for (const ScheduledMatch& s : schedule_matches(4, 3, k, 4)) {
      merged.insert({s.i, s.j, s.m});
      ++total;
    }
  EXPECT_EQ(total, all.size());  // no match in two shards
  EXPECT_EQ(merged, whole);
  EXPECT_NE(match_seed(1, "a", "b", 0), match_seed(1, "b", "a", 0));
  EXPECT_NE(match_seed(1, "a", "b", 0), match_seed(1, "a", "b", 1));
}

}  // namespace
}  // namespace spotkick::sim
