#include "sim/analysis/baseline_gate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "common/error.hpp"
#include "common/rng.hpp"

namespace spotkick::sim {
namespace {

// Exact binomial coefficients from Pascal's triangle: an implementation independent of the
// lgamma sums under test (exact in a double up to n = 60 or so, enough here).
double choose(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  std::vector<double> row{1.0};
  for (int i = 1; i <= n; ++i) {
    std::vector<double> next(i + 1, 1.0);
    for (int j = 1; j < i; ++j) next[j] = row[j - 1] + row[j];
    row = next;
  }
  return row[k];
}

TEST(Fisher, TailsMatchBruteForceHypergeometricSums) {
  for (int n1 : {5, 12, 30})
    for (int n2 : {4, 17, 25})
      for (int k1 = 0; k1 <= n1; k1 += 3)
        for (int k2 = 0; k2 <= n2; k2 += 2) {
          const int N = n1 + n2, K = k1 + k2;
          double low = 0, high = 0;
          for (int k = 0; k <= n2; ++k) {
            const double p = choose(K, k) * choose(N - K, n2 - k) / choose(N, n2);
            if (k <= k2) low += p;
            if (k >= k2) high += p;
          }
          const FisherTails t = fisher_tails(k1, n1, k2, n2);
          EXPECT_NEAR(t.low, std::min(1.0, low), 1e-9) << k1 << "/" << n1 << " " << k2 << "/" << n2;
          EXPECT_NEAR(t.high, std::min(1.0, high), 1e-9)
              << k1 << "/" << n1 << " " << k2 << "/" << n2;
        }
}

TEST(Fisher, LadyTastingTea) {
  // Fisher's own example: 3 of 4 cups right each way; one-sided p = 17/70.
  EXPECT_NEAR(fisher_tails(3, 4, 1, 4).low, 17.0 / 70.0, 1e-12);
  EXPECT_NEAR(fisher_tails(1, 4, 3, 4).high, 17.0 / 70.0, 1e-12);
  // All goals in the baseline, 5 misses of 100 now: P = C(100,5)/C(200,5) (the 5 failures
  // all fall in the second row).
  EXPECT_NEAR(fisher_tails(100, 100, 95, 100).low,
              100.0 * 99 * 98 * 97 * 96 / (200.0 * 199 * 198 * 197 * 196), 1e-12);
}

TEST(Binomial, CdfMatchesDirectSum) {
  for (int n : {1, 7, 40})
    for (double p : {0.03, 0.5, 0.91})
      for (int k = -1; k <= n; ++k) {
        double s = 0;
        for (int i = 0; i <= k; ++i) s += choose(n, i) * std::pow(p, i) * std::pow(1 - p, n - i);
        EXPECT_NEAR(binomial_cdf(k, n, p), std::min(1.0, s), 1e-10) << n << " " << p << " " << k;
      }
}

// Rejection frequency of the gate's goal test by simulation: draws of Bin(n2, p) with the
// project's RNG, each judged by the two-sided Fisher test. An independent check of the
// analytic power behind detectable_rate_below.
double simulated_power(long long k1, long long n1, long long n2, double p, double alpha,
                       int draws) {
  Rng rng(99);
  int rejected = 0;
  for (int d = 0; d < draws; ++d) {
    long long k2 = 0;
    for (long long i = 0; i < n2; ++i) k2 += rng.uniform() < p;
    const FisherTails t = fisher_tails(k1, n1, k2, n2);
    rejected += std::min(t.low, t.high) <= alpha / 2;
  }
  return static_cast<double>(rejected) / draws;
}

TEST(DetectableDrop, IsWherePowerReachesItsTargetBySimulation) {
  for (long long k1 : {100LL, 90LL, 61LL}) {
    const double alpha = 0.005;
    const double p = detectable_rate_below(k1, 100, 100, alpha, 0.95);
    ASSERT_GT(p, 0.0) << k1;
    ASSERT_LT(p, k1 / 100.0) << k1;
    // 20000 draws: the frequency's sd is 0.0015 at 0.95. Just below the rate the power
    // exceeds 0.95; a little above it the power is clearly lower.
    EXPECT_NEAR(simulated_power(k1, 100, 100, p - 1e-6, alpha, 20000), 0.95, 0.006) << k1;
    EXPECT_LT(simulated_power(k1, 100, 100, p + 0.03, alpha, 20000), 0.90) << k1;
  }
  // Nothing is detectable with one episode each.
  EXPECT_LT(detectable_rate_below(1, 1, 1, 0.005, 0.95), 0.0);
}

TEST(Welch, PValueOfAKnownDifference) {
  const SampleMoments a{100, 10.0, 1.0}, b{100, 10.3, 1.0};
  // z = 0.3 / sqrt(1/100 + 1/100) = 2.1213, two-sided p = erfc(z / sqrt 2) = 0.0339.
  EXPECT_NEAR(welch_p_value(a, b), 0.033895, 1e-5);
  EXPECT_NEAR(welch_p_value(b, a), 0.033895, 1e-5);
  EXPECT_DOUBLE_EQ(welch_p_value(a, a), 1.0);
  // No spread on either side: equal within 1e-9 or different.
  EXPECT_DOUBLE_EQ(welch_p_value({10, 3.0, 0.0}, {10, 3.0, 0.0}), 1.0);
  EXPECT_DOUBLE_EQ(welch_p_value({10, 3.0, 0.0}, {10, 3.1, 0.0}), 0.0);
}

TEST(Welch, DetectableShiftHasItsPowerBySimulation) {
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-12);
  EXPECT_NEAR(normal_quantile(0.95), 1.644853626951463, 1e-12);
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-15);
  // Means of 100 normal draws, base sd 2: a shift by the detectable amount is caught 95% of
  // the time by the z test with the samples' own sds.
  const SampleMoments base{100, 0.0, 2.0};
  const double alpha = 0.01, shift = detectable_shift(base, 100, alpha, 0.95);
  EXPECT_NEAR(shift, (2.5758293035489 + 1.6448536269515) * 2.0 * std::sqrt(0.02), 1e-9);
  Rng rng(5);
  int caught = 0;
  const int trials = 4000;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> a(100), b(100);
    for (double& x : a) x = 2.0 * rng.normal();
    for (double& x : b) x = shift + 2.0 * rng.normal();
    const auto m = [](const std::vector<double>& v) {
      SampleMoments r{static_cast<long long>(v.size()), 0.0, 0.0};
      for (double x : v) r.mean += x / v.size();
      for (double x : v) r.sd += (x - r.mean) * (x - r.mean) / (v.size() - 1);
      r.sd = std::sqrt(r.sd);
      return r;
    };
    caught += welch_p_value(m(a), m(b)) <= alpha;
  }
  EXPECT_NEAR(static_cast<double>(caught) / trials, 0.95, 0.015);
}

EpisodeRecord rec(const std::string& scenario, long long index, const std::string& outcome,
                  double t, double v, std::uint64_t seed) {
  nlohmann::ordered_json j;
  j["scenario"] = scenario;
  j["index"] = index;
  j["seed"] = seed;
  j["outcome"] = outcome;
  if (outcome == "goal") j["crossing"] = {0.1, 0.07};  // a goal always has its crossing point
  j["time_to_shot_s"] = t;
  j["shot_speed_mps"] = v;
  return parse_record(j.dump(), "r.jsonl", 1);
}

// N episodes of scenario S with GOALS goals first; times and speeds vary a little by index.
std::vector<EpisodeRecord> run(const std::string& s, int n, int goals, double speed = 3.45,
                               double time = 10.0, std::uint64_t seed0 = 0) {
  std::vector<EpisodeRecord> r;
  for (int i = 0; i < n; ++i)
    r.push_back(rec(s, i, i < goals ? "goal" : "save", time + 0.1 * (i % 7), speed + 0.01 * (i % 5),
                    seed0 + i));
  return r;
}

TEST(GateSamples, MomentsAndDigest) {
  const std::vector<GateSample> s = gate_samples(run("a", 4, 3));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].episodes, 4);
  EXPECT_EQ(s[0].counts.at("goal"), 3);
  EXPECT_EQ(s[0].counts.at("save"), 1);
  EXPECT_NEAR(s[0].time_to_shot_s.mean, 10.15, 1e-12);  // 10.0, 10.1, 10.2, 10.3
  EXPECT_NEAR(s[0].time_to_shot_s.sd, std::sqrt((0.0225 + 0.0025 + 0.0025 + 0.0225) / 3), 1e-12);
  // Order of the lines does not matter, their seeds do.
  std::vector<EpisodeRecord> shuffled = run("a", 4, 3);
  std::swap(shuffled[0], shuffled[3]);
  EXPECT_EQ(gate_samples(shuffled)[0].seeds_digest, s[0].seeds_digest);
  EXPECT_NE(gate_samples(run("a", 4, 3, 3.45, 10.0, 1))[0].seeds_digest, s[0].seeds_digest);
}

Baseline baseline_of(const std::vector<EpisodeRecord>& r) {
  Baseline b;
  b.scenarios = gate_samples(r);
  return b;
}

TEST(Gate, UnchangedPassesAModerateDropFailsASmallOneDoesNot) {
  const Baseline base = baseline_of(run("a", 100, 100));
  EXPECT_TRUE(compare_with_baseline(gate_samples(run("a", 100, 100)), base).failures.empty());
  EXPECT_TRUE(compare_with_baseline(gate_samples(run("a", 100, 97)), base).failures.empty());
  const GateReport drop = compare_with_baseline(gate_samples(run("a", 100, 85)), base);
  ASSERT_EQ(drop.failures.size(), 1u);
  EXPECT_NE(drop.failures[0].find("a goal rate 0.850 differs from the baseline's 1.000"),
            std::string::npos)
      << drop.failures[0];
  // The old fixed bound (min 0.70, whole interval below) would have passed 85 of 100.
  EXPECT_GT(wilson_interval(85, 100).hi, 0.70);
  // A rise is a change too (a keeper that got worse).
  const Baseline dive = baseline_of(run("a", 100, 60));
  EXPECT_EQ(compare_with_baseline(gate_samples(run("a", 100, 80)), dive).failures.size(), 1u);
  ASSERT_EQ(drop.rows.size(), 1u);
  EXPECT_GT(drop.rows[0].detectable_drop, 0.05);
  EXPECT_LT(drop.rows[0].detectable_drop, 0.20);
}

TEST(Gate, ShotSpeedAndTimeShiftsAreCaughtBeyondTheirSpread) {
  const Baseline base = baseline_of(run("a", 100, 100));
  // Speeds spread with sd 0.014 m/s: a 0.02 m/s shift is far outside it; 0.001 is not.
  const GateReport fast = compare_with_baseline(gate_samples(run("a", 100, 100, 3.47)), base);
  ASSERT_EQ(fast.failures.size(), 1u);
  EXPECT_NE(fast.failures[0].find("a mean shot speed"), std::string::npos) << fast.failures[0];
  EXPECT_TRUE(
      compare_with_baseline(gate_samples(run("a", 100, 100, 3.451)), base).failures.empty());
  const GateReport slow = compare_with_baseline(gate_samples(run("a", 100, 100, 3.45, 10.5)), base);
  ASSERT_EQ(slow.failures.size(), 1u);
  EXPECT_NE(slow.failures[0].find("a mean time to shot"), std::string::npos) << slow.failures[0];
}

TEST(Gate, StaleOrMissingBaselinesFailAndSaySo) {
  const Baseline base = baseline_of(run("a", 100, 100));
  const GateReport other_seed =
      compare_with_baseline(gate_samples(run("a", 100, 100, 3.45, 10, 7)), base);
  ASSERT_EQ(other_seed.failures.size(), 1u);
  EXPECT_NE(other_seed.failures[0].find("stale baseline"), std::string::npos);
  const GateReport fewer = compare_with_baseline(gate_samples(run("a", 50, 50)), base);
  ASSERT_EQ(fewer.failures.size(), 1u);
  const GateReport unknown = compare_with_baseline(gate_samples(run("b", 10, 10)), base);
  ASSERT_EQ(unknown.failures.size(), 1u);
  EXPECT_NE(unknown.failures[0].find("b: no baseline"), std::string::npos);
  ASSERT_EQ(unknown.not_checked.size(), 1u);
  EXPECT_EQ(unknown.not_checked[0], "a");
}

TEST(Gate, BonferroniLevelsFollowTheScenarioCount) {
  std::vector<EpisodeRecord> r = run("a", 20, 20);
  for (const EpisodeRecord& e : run("b", 20, 20)) r.push_back(e);
  const GateReport rep = compare_with_baseline(gate_samples(r), baseline_of(r));
  EXPECT_DOUBLE_EQ(rep.rate_level, 0.025);
  EXPECT_DOUBLE_EQ(rep.mean_level, 0.0125);
  EXPECT_TRUE(rep.failures.empty());
  EXPECT_EQ(rep.rows.size(), 2u);
}

TEST(BaselineFile, RoundTripsAndRejectsBadValuesByKey) {
  const Baseline b = baseline_of(run("a", 30, 21));
  const std::string path = ::testing::TempDir() + "/baseline.json";
  std::ofstream(path) << baseline_to_json(b).dump(2);
  const Baseline back = load_baseline(path);
  ASSERT_EQ(back.scenarios.size(), 1u);
  EXPECT_EQ(back.scenarios[0].counts.at("goal"), 21);
  EXPECT_EQ(back.scenarios[0].seeds_digest, b.scenarios[0].seeds_digest);
  // Stored to seven significant digits.
  EXPECT_NEAR(back.scenarios[0].shot_speed_mps.sd, b.scenarios[0].shot_speed_mps.sd,
              1e-6 * b.scenarios[0].shot_speed_mps.sd);
  EXPECT_TRUE(compare_with_baseline(b.scenarios, back).failures.empty());

  const auto error_of = [&](const std::string& text) {
    std::ofstream(path) << text;
    try {
      load_baseline(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  nlohmann::ordered_json j = baseline_to_json(b);
  j["scenarios"]["a"]["counts"]["goal"] = -1;
  EXPECT_NE(error_of(j.dump()).find("key 'scenarios.a.counts.goal': expected a count"),
            std::string::npos);
  j = baseline_to_json(b);
  j["scenarios"]["a"]["counts"]["goal"] = 22;
  EXPECT_NE(error_of(j.dump()).find("counts add up to 31, not episodes 30"), std::string::npos);
  j = baseline_to_json(b);
  j["scenarios"]["a"]["shot_speed"] = 1;
  EXPECT_NE(error_of(j.dump()).find("key 'scenarios.a.shot_speed': unknown key"),
            std::string::npos);
  j = baseline_to_json(b);
  j["scenarios"]["a"]["time_to_shot_s"]["sd"] = -0.5;
  EXPECT_NE(error_of(j.dump()).find("scenarios.a.time_to_shot_s.sd"), std::string::npos);
  EXPECT_NE(error_of("{not json").find("not JSON"), std::string::npos);
}

}  // namespace
}  // namespace spotkick::sim
