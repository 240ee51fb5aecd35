#include "sim/stats.hpp"

#include <gtest/gtest.h>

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
  j["time_to_shot_s"] = t ? nlohmann::ordered_json(*t) : nlohmann::ordered_json(nullptr);
  j["shot_speed_mps"] = v;
  return parse_record(j.dump(), "r.jsonl", 1);
}

TEST(Stats, SummarizeCountsRatesMedianAndMean) {
  const std::vector<EpisodeRecord> r = {rec("a", 0, "goal", 4.0, 3.0), rec("a", 1, "save", 6.0, 2.0),
                                        rec("a", 2, "goal", 5.0, 4.0), rec("a", 3, "timeout"),
                                        rec("b", 0, "miss", 9.0, 1.0)};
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

}  // namespace
}  // namespace spotkick::sim
