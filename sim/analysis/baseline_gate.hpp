// The regression gate: this run's statistics against a stored baseline run of the same
// scenarios, batch seed and episode count (assets/gate_baseline.json, written by
// `spotkick stats --write-baseline`).
//
// Why a baseline and not only fixed bounds: with 100 episodes a fixed "min 0.70" bound that
// must see its whole Wilson interval below it lets a scenario lose 38 of 100 goals. Comparing
// with the measured baseline catches a moderate drop and still never flaps: the bench is
// deterministic, so the same build gives the same counts; a false alarm can only follow a
// change that redraws the random streams without changing the true rates, and its
// probability is bounded by the family-wise level below.
//
// The tests, per scenario:
//  - goal rate: Fisher's exact test on the 2x2 table (baseline goals / not, this run's goals
//    / not), two-sided, at level alpha_rates / number of scenarios (Bonferroni);
//  - mean shot speed and mean time to shot: Welch's z test (both samples have tens of
//    values), two-sided, at level alpha_means / (2 x number of scenarios). A sample with no
//    spread at all (sd 0) is compared for equality within 1e-9.
// With the default alphas (0.05 each) the chance that an unchanged bench fails after its
// streams are redrawn is at most 5% for the rates and 5% for the means.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/analysis/stats.hpp"

namespace spotkick::sim {

/// One scenario of a baseline (or of the run under test), as the gate compares it.
struct GateSample {
  std::string scenario;
  long long episodes = 0;
  std::map<std::string, long long> counts;  ///< by outcome name
  SampleMoments time_to_shot_s;             ///< over episodes with a shot
  SampleMoments shot_speed_mps;             ///< over episodes with a shot
  /// FNV-1a over the episode seeds in index order and the digests of their input files
  /// (hex): the same batch seed, episode count and inputs give the same digest. The gate
  /// compares only samples of one digest, since other seeds or inputs are other episodes.
  std::string seeds_digest;
};

struct Baseline {
  std::vector<GateSample> scenarios;  ///< in name order
};

struct GateLevels {
  double alpha_rates = 0.05;  ///< family-wise, over the goal-rate tests
  double alpha_means = 0.05;  ///< family-wise, over the shot-speed and time-to-shot tests
  double power = 0.95;        ///< for the reported detectable drop
};

/// Per-episode samples of each scenario in the records, in name order.
std::vector<GateSample> gate_samples(const std::vector<EpisodeRecord>& records);

nlohmann::ordered_json baseline_to_json(const Baseline& b);
/// Reads a baseline file; throws InputError naming the file, the key and the bad value.
Baseline load_baseline(const std::string& path);

/// Fisher's exact test on [[k1, n1 - k1], [k2, n2 - k2]]: the probabilities, under equal
/// rates and the margins fixed, of a k2 at most (low) and at least (high) the one seen.
struct FisherTails {
  double low = 1.0, high = 1.0;
};
FisherTails fisher_tails(long long k1, long long n1, long long k2, long long n2);

/// P(X <= k) for X ~ Binomial(n, p).
double binomial_cdf(long long k, long long n, double p);

/// The smallest true goal rate below the baseline's K1/N1 that a run of N2 episodes detects
/// with probability POWER, with the two-sided Fisher test at level ALPHA; the detectable
/// drop is K1/N1 minus it. Returns a negative value when no count of N2 would fail the test.
double detectable_rate_below(long long k1, long long n1, long long n2, double alpha, double power);

/// The standard normal quantile: P(Z <= x) = P.
double normal_quantile(double p);

/// The shift of the mean that a run of N2 detects with probability POWER, given the
/// baseline's spread (Welch's z test, two-sided at ALPHA, both samples with the baseline's
/// sd). Negative when there are fewer than two values.
double detectable_shift(const SampleMoments& base, long long n2, double alpha, double power);

/// Two-sided p-value of Welch's z test for equal means (normal approximation).
double welch_p_value(const SampleMoments& a, const SampleMoments& b);

struct GateRow {
  std::string scenario;
  long long episodes = 0, baseline_episodes = 0;
  double goal_rate = 0.0, baseline_goal_rate = 0.0;
  double goal_p = 1.0;            ///< two-sided Fisher p-value
  double detectable_drop = -1.0;  ///< with the level's power; negative: none detectable
  double speed_p = 1.0, time_p = 1.0;
  double speed_shift = -1.0, time_shift = -1.0;  ///< detectable with the level's power
  SampleMoments speed, baseline_speed, time, baseline_time;
};

struct GateReport {
  std::vector<GateRow> rows;
  std::vector<std::string> failures;          ///< empty: the gate passes
  std::vector<std::string> not_checked;       ///< baseline scenarios absent from this run
  double rate_level = 0.0, mean_level = 0.0;  ///< per-test levels after Bonferroni
};

/// Compares the run's samples with the baseline's. A scenario with no baseline, or whose
/// baseline has another episode count or seeds digest (a stale baseline), is a failure that
/// says so.
GateReport compare_with_baseline(const std::vector<GateSample>& run, const Baseline& baseline,
                                 const GateLevels& levels = {});

/// A fixed-width table of the report for people, with the detectable drop per scenario.
std::string gate_report_table(const GateReport& report);

}  // namespace spotkick::sim
