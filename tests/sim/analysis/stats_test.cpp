#include "sim/analysis/stats.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "common/error.hpp"

namespace spotkick::sim {
namespace {

TEST(Wilson, MatchesPublishedValuesAndItsDefiningEquation) {
  const Interval a = wilson_interval(5, 10);
  EXPECT_NEAR(a.lo, 0.2366, 1e-4);
  EXPECT_NEAR(a.hi, 0.7634, 1e-4);
  const Interval b = wilson_interval(0, 10);
  EXPECT_DOUBLE_EQ(b.lo, 0.0);
  EXPECT_NEAR(b.hi, 0.2775, 1e-4);
  for (long long n = 1; n <= 1000; ++n) {
    EXPECT_EQ(wilson_interval(0, n).lo, 0.0) << n;
    EXPECT_EQ(wilson_interval(n, n).hi, 1.0) << n;
  }
  // The endpoints solve |p_hat - p| = z sqrt(p (1 - p) / n).
  const double z = 1.959963984540054;
  for (long long n : {7LL, 50LL, 333LL})
    for (long long k = 1; k < n; k += n / 5 + 1) {
      const Interval ci = wilson_interval(k, n);
      const double ph = static_cast<double>(k) / n;
      for (double p : {ci.lo, ci.hi})
        EXPECT_NEAR(std::abs(ph - p), z * std::sqrt(p * (1 - p) / n), 1e-12) << k << "/" << n;
    }
}

EpisodeRecord rec(const std::string& scenario, long long index, const std::string& outcome,
                  std::optional<double> t = std::nullopt, double v = 0.0) {
  nlohmann::ordered_json j;
  j["scenario"] = scenario;
  j["index"] = index;
  j["outcome"] = outcome;
  if (outcome == "goal") j["crossing"] = {0.1, 0.07};  // a goal always has its crossing point
  j["time_to_shot_s"] = t ? nlohmann::ordered_json(*t) : nlohmann::ordered_json(nullptr);
  j["shot_speed_mps"] = v;
  return parse_record(j.dump(), "r.jsonl", 1);
}

TEST(Stats, SummarizeCountsRatesMedianAndMean) {
  const std::vector<EpisodeRecord> r = {
      rec("a", 0, "goal", 4.0, 3.0), rec("a", 1, "save", 6.0, 2.0), rec("a", 2, "goal", 5.0, 4.0),
      rec("a", 3, "timeout"), rec("b", 0, "miss", 9.0, 1.0)};
  const std::vector<ScenarioStats> s = summarize(r);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].scenario, "a");
  EXPECT_EQ(s[0].episodes, 4);
  EXPECT_EQ(s[0].counts.at("goal"), 2);
  EXPECT_DOUBLE_EQ(*s[0].median_time_to_shot_s, 5.0);
  EXPECT_DOUBLE_EQ(*s[0].mean_shot_speed_mps, 3.0);
  EXPECT_EQ(s[1].counts.at("miss"), 1);
}

TEST(Stats, DuplicatesAndGapsAreRefused) {
  EXPECT_THROW(check_complete({rec("a", 0, "goal"), rec("a", 0, "goal")}), InputError);
  try {
    check_complete({rec("a", 0, "goal"), rec("a", 2, "goal")});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing index 1"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(check_complete({rec("a", 1, "goal"), rec("a", 0, "save"), rec("b", 0, "goal")}));
  EXPECT_THROW(parse_record("{\"scenario\": 1}", "x.jsonl", 3), InputError);
  // Strict values: each error names the key and the value.
  const auto error_of = [](const std::string& line) {
    try {
      parse_record(line, "x.jsonl", 3);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string tail = R"(, "outcome": "save", "time_to_shot_s": 1.0, "shot_speed_mps": 2.0})";
  for (const char* index : {"-1", "9223372036854775808", "1.5", "\"3\""})
    EXPECT_NE(error_of(std::string(R"({"scenario": "a", "index": )") + index + tail)
                  .find(std::string("x.jsonl:3: key 'index': bad value '") + index),
              std::string::npos)
        << index;
  EXPECT_EQ(error_of(R"({"scenario": "a", "index": 4611686018427387904)" + tail),
            "accepted");  // 2^62
  EXPECT_NE(error_of(R"({"scenario": "", "index": 0)" + tail).find("an empty scenario name"),
            std::string::npos);
  EXPECT_NE(
      error_of(
          R"({"scenario": "a", "index": 0, "outcome": "save", "time_to_shot_s": 1, "shot_speed_mps": -2})")
          .find("key 'shot_speed_mps': bad value '-2': a speed must not be negative"),
      std::string::npos);
  EXPECT_NE(
      error_of(
          R"({"scenario": "a", "index": 0, "outcome": "goal", "time_to_shot_s": 1, "shot_speed_mps": 2})")
          .find("key 'crossing': a goal needs"),
      std::string::npos);
  EXPECT_THROW(parse_record("not json", "x.jsonl", 3), InputError);
}

TEST(Stats, GateFailsOnlyWhenTheIntervalIsWhollyOnTheWrongSide) {
  std::vector<EpisodeRecord> r;
  for (int i = 0; i < 20; ++i) r.push_back(rec("a", i, i < 14 ? "goal" : "save", 10.0, 3.0));
  const std::vector<ScenarioStats> s = summarize(r);  // goal 70%, CI about [0.48, 0.85]
  const std::string path = ::testing::TempDir() + "/expect.yaml";
  std::ofstream(path) << "scenarios:\n  a:\n    goal_rate: {min: 0.8}\n"
                         "    save_rate: {max: 0.1}\n    median_time_to_shot_s: {max: 9}\n";
  const std::vector<std::string> f = check_expectations(s, path);
  // 0.8 lies inside the goal interval: no failure; save's interval [0.15, 0.52] > 0.1: fails.
  ASSERT_EQ(f.size(), 2u);
  EXPECT_NE(f[0].find("a save_rate"), std::string::npos) << f[0];
  EXPECT_NE(f[1].find("a median_time_to_shot_s"), std::string::npos) << f[1];
  std::ofstream(path) << "scenarios:\n  a:\n    goal_rate: {minimum: 0.8}\n";
  EXPECT_THROW(check_expectations(s, path), InputError);
}

// Each side of each kind of bound, just inside and just outside, computed from the interval
// itself: 14/20 goals has the Wilson interval [lo, hi].
TEST(Stats, GateBoundsFailExactlyWhenTheIntervalClearsThem) {
  std::vector<EpisodeRecord> r;
  for (int i = 0; i < 20; ++i) r.push_back(rec("a", i, i < 14 ? "goal" : "save", 10.0 + i, 3.0));
  const std::vector<ScenarioStats> s = summarize(r);
  const Interval ci = wilson_interval(14, 20);
  ASSERT_GT(ci.lo, 0.45);
  ASSERT_LT(ci.hi, 0.9);
  const std::string path = ::testing::TempDir() + "/expect_sides.yaml";
  const auto failures = [&](const std::string& bound) {
    std::ofstream(path) << "scenarios:\n  a:\n    " << bound << "\n";
    return check_expectations(s, path);
  };
  const auto num = [](double x) { return std::to_string(x); };
  // min: fails only when the whole interval is below it.
  EXPECT_EQ(failures("goal_rate: {min: " + num(ci.hi - 1e-4) + "}").size(), 0u);
  const auto below = failures("goal_rate: {min: " + num(ci.hi + 1e-4) + "}");
  ASSERT_EQ(below.size(), 1u);
  EXPECT_NE(below[0].find("wholly below min"), std::string::npos) << below[0];
  // max: an interval that overlaps the bound passes; one wholly above it fails.
  EXPECT_EQ(failures("goal_rate: {max: " + num(ci.lo + 1e-4) + "}").size(), 0u);
  const auto above = failures("goal_rate: {max: " + num(ci.lo - 1e-4) + "}");
  ASSERT_EQ(above.size(), 1u);
  EXPECT_NE(above[0].find("wholly above max"), std::string::npos) << above[0];
  // Values: the median of 10..29 is 19.5 (even count), the mean speed 3.0.
  EXPECT_EQ(failures("median_time_to_shot_s: {min: 19.5, max: 19.5}").size(), 0u);
  EXPECT_EQ(failures("median_time_to_shot_s: {max: 19.49}").size(), 1u);
  EXPECT_EQ(failures("median_time_to_shot_s: {min: 19.51}").size(), 1u);
  EXPECT_EQ(failures("mean_shot_speed_mps: {min: 2.99, max: 3.01}").size(), 0u);
  EXPECT_EQ(failures("mean_shot_speed_mps: {min: 3.01}").size(), 1u);
  EXPECT_EQ(failures("episodes: {min: 21}").size(), 1u);
  EXPECT_EQ(failures("episodes: {min: 20}").size(), 0u);
}

TEST(Stats, CsvQuotesNamesAndTheTableShowsADashWithoutShots) {
  const std::vector<ScenarioStats> s = summarize({rec("a, \"b\"", 0, "timeout")});
  const std::string csv = stats_to_csv(s);
  EXPECT_NE(csv.find("\n\"a, \"\"b\"\"\",1,"), std::string::npos) << csv;
  const std::string table = stats_to_table(s);
  EXPECT_EQ(table.find("nan"), std::string::npos) << table;
  EXPECT_NE(table.find("      -     -      -     -  0.00\n"), std::string::npos) << table;
}

// A line with the robot's fields: profile, kick direction error, falls.
EpisodeRecord robot_rec(const std::string& profile, long long index, double v,
                        std::optional<double> dir, int falls) {
  nlohmann::ordered_json j;
  j["scenario"] = "s";
  j["index"] = index;
  j["outcome"] = "miss";
  j["time_to_shot_s"] = 9.0;
  j["shot_speed_mps"] = v;
  j["profile"] = profile;
  j["kick_direction_error_deg"] = dir ? nlohmann::ordered_json(*dir) : nlohmann::ordered_json();
  j["falls"] = falls;
  return parse_record(j.dump(), "r.jsonl", 1);
}

// The realised kick spread against a direct computation: sample sd (n - 1) of the direction
// errors present, the speed sd over the mean speed; falls per episode; the profile.
TEST(Stats, RealisedKickSpreadAndFalls) {
  const std::vector<double> v = {3.0, 3.3, 2.7, 3.6}, dir = {-4.0, 1.0, 6.0};
  std::vector<EpisodeRecord> r;
  for (int i = 0; i < 4; ++i)
    r.push_back(robot_rec("kidsize", i, v[i], i < 3 ? std::optional<double>(dir[i]) : std::nullopt,
                          i == 1 ? 2 : 0));
  const ScenarioStats s = summarize(r).at(0);
  EXPECT_EQ(s.profile, "kidsize");
  ASSERT_TRUE(s.kick_direction_sd_deg);
  EXPECT_NEAR(*s.kick_direction_sd_deg, 5.0, 1e-12);  // deviations -5, 0, 5: sqrt(50 / 2)
  ASSERT_TRUE(s.shot_speed_rel_sd);
  const double mean = 3.15, sd = std::sqrt((0.0225 + 0.0225 + 0.2025 + 0.2025) / 3.0);
  EXPECT_NEAR(*s.shot_speed_rel_sd, sd / mean, 1e-12);
  EXPECT_DOUBLE_EQ(s.falls_per_episode, 0.5);
  r.push_back(robot_rec("ideal", 4, 3.0, 0.0, 0));
  EXPECT_EQ(summarize(r).at(0).profile, "mixed");
  // One direction: no sd. A bad fall count is refused with the key.
  EXPECT_FALSE(summarize({robot_rec("kidsize", 0, 3.0, 1.0, 0)}).at(0).kick_direction_sd_deg);
  nlohmann::ordered_json j = r[0].line;
  j["falls"] = -1;
  EXPECT_THROW(parse_record(j.dump(), "r.jsonl", 1), InputError);
}

// Episodes of a profile with its own block are checked against it, the others against the
// top-level scenarios.
TEST(Stats, ProfilesBlocksCheckTheirOwnEpisodes) {
  const std::string path = ::testing::TempDir() + "/expect_profiles.yaml";
  std::ofstream(path) << "scenarios:\n  s:\n    miss_rate: {max: 0.1}\n"
                         "profiles:\n  ideal:\n    scenarios:\n      s:\n"
                         "        miss_rate: {min: 0.9}\n";
  std::vector<EpisodeRecord> kid, ideal;
  for (int i = 0; i < 20; ++i) {
    kid.push_back(robot_rec("kidsize", i, 3.0, 0.0, 0));  // all misses
    ideal.push_back(robot_rec("ideal", i, 3.0, 0.0, 0));
  }
  const auto kid_failures = check_expectations(summarize(kid), path);
  ASSERT_EQ(kid_failures.size(), 1u);  // the top-level block's max 0.1
  EXPECT_NE(kid_failures[0].find("wholly above max"), std::string::npos);
  EXPECT_TRUE(check_expectations(summarize(ideal), path).empty());  // the ideal block's min 0.9
}

TEST(Stats, ScenariosWithoutEpisodesAreListedAsNotCheckedButStillValidated) {
  const std::vector<ScenarioStats> s = summarize({rec("a", 0, "goal", 1.0, 3.0)});
  const std::string path = ::testing::TempDir() + "/expect_absent.yaml";
  std::ofstream(path)
      << "scenarios:\n  a:\n    goal_rate: {min: 0.01}\n  b:\n    goal_rate: {min: 0.9}\n"
         "  c:\n    save_rate: {max: 0.5}\n";
  std::vector<std::string> not_checked;
  EXPECT_TRUE(check_expectations(s, path, &not_checked).empty());
  EXPECT_EQ(not_checked, (std::vector<std::string>{"b", "c"}));
  // A typo in an absent scenario's bound is still an error.
  std::ofstream(path) << "scenarios:\n  b:\n    goal_ratio: {min: 0.9}\n";
  EXPECT_THROW(check_expectations(s, path, &not_checked), InputError);
  std::ofstream(path) << "scenarios:\n  b:\n    goal_rate: {min: 1.9}\n";
  EXPECT_THROW(check_expectations(s, path, &not_checked), InputError);
}

TEST(Stats, MedianOfAnEvenCountIsTheMeanOfTheMiddleTwo) {
  const std::vector<ScenarioStats> even =
      summarize({rec("a", 0, "goal", 4.0, 1.0), rec("a", 1, "goal", 9.0, 1.0),
                 rec("a", 2, "goal", 1.0, 1.0), rec("a", 3, "goal", 6.0, 1.0)});
  EXPECT_DOUBLE_EQ(*even[0].median_time_to_shot_s, 5.0);  // sorted 1 4 6 9
  const std::vector<ScenarioStats> two =
      summarize({rec("a", 0, "goal", 2.0), rec("a", 1, "goal", 3.0)});
  EXPECT_DOUBLE_EQ(*two[0].median_time_to_shot_s, 2.5);
  // Episodes without a shot do not count toward the median or the mean speed.
  const std::vector<ScenarioStats> some = summarize(
      {rec("a", 0, "goal", 2.0, 4.0), rec("a", 1, "timeout"), rec("a", 2, "goal", 3.0, 2.0)});
  EXPECT_DOUBLE_EQ(*some[0].median_time_to_shot_s, 2.5);
  EXPECT_DOUBLE_EQ(*some[0].mean_shot_speed_mps, 3.0);
}

}  // namespace
}  // namespace spotkick::sim

namespace spotkick::sim {
namespace {

// A batch with several jobs writes its lines in the order episodes end; the summary must not
// depend on it to the last bit (floating-point sums do depend on their order).
TEST(Stats, TheSummaryIsTheSameBitForBitWhateverTheLineOrder) {
  // Speeds and directions whose sums round differently in different orders.
  const std::vector<double> v = {0.1, 3.7, 1e-9, 2.9999999, 0.3, 4.1, 0.7000001, 1.3};
  std::vector<EpisodeRecord> in_order;
  for (int i = 0; i < static_cast<int>(v.size()); ++i)
    in_order.push_back(robot_rec("kidsize", i, v[i], v[(i * 3) % v.size()] * 1.7 - 3.0, 0));
  const nlohmann::ordered_json reference = stats_to_json(summarize(in_order));
  std::vector<EpisodeRecord> shuffled = in_order;
  bool some_order_differs = false;
  for (int round = 0; round < 20; ++round) {
    std::rotate(shuffled.begin(), shuffled.begin() + 3, shuffled.end());
    std::swap(shuffled[round % shuffled.size()], shuffled[(round * 5 + 1) % shuffled.size()]);
    EXPECT_EQ(stats_to_json(summarize(shuffled)).dump(), reference.dump()) << round;
    // The same sums taken in file order: that the test data can tell orders apart.
    std::vector<double> speeds;
    for (const EpisodeRecord& r : shuffled) speeds.push_back(r.shot_speed_mps);
    std::vector<double> sorted_speeds(v.begin(), v.end());
    some_order_differs |= sample_moments(speeds).sd != sample_moments(sorted_speeds).sd ||
                          sample_moments(speeds).mean != sample_moments(sorted_speeds).mean;
  }
  EXPECT_TRUE(some_order_differs);
}

}  // namespace
}  // namespace spotkick::sim
