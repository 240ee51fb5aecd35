// Statistics over episode results (episodes.jsonl lines): outcome rates with Wilson 95%
// score intervals, median time to shot, mean shot speed; and the expectation gate.
// Pure functions over parsed lines, shared by `batch` (its summary) and `stats`.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/outcome.hpp"

namespace spotkick::sim {

/// The outcomes counted, in report order: spotkick::outcome_names() (common/outcome.hpp).
using spotkick::outcome_names;

/// One episode as read back from episodes.jsonl.
struct EpisodeRecord {
  std::string scenario;
  long long index = 0;
  std::string outcome;
  std::optional<double> time_to_shot_s;
  double shot_speed_mps = 0.0;
  std::optional<double> crossing_y, crossing_z;
  std::optional<double> keeper_y;
  std::optional<double> end_y;  ///< lateral ball position when the episode ended (ball_end)
  std::string profile;          ///< the kicker's robot profile ("" in lines written before it)
  std::optional<double> kick_direction_error_deg;
  int falls = 0;
  nlohmann::ordered_json line;  ///< the whole line as read
  std::string source;           ///< the file it was read from
  int line_no = 0;              ///< its line there
};

/// Parses one line; throws InputError naming SOURCE and LINE_NO on a malformed line.
EpisodeRecord parse_record(const std::string& text, const std::string& source, int line_no);

/// Mean and sample standard deviation of one per-episode quantity.
struct SampleMoments {
  long long n = 0;
  double mean = 0.0;
  double sd = 0.0;  ///< sample sd (n - 1 denominator); 0 when n < 2
};

/// The moments of V (summed in order).
SampleMoments sample_moments(const std::vector<double>& v);

struct Interval {
  double lo = 0.0, hi = 1.0;
};

/// Wilson score interval for K successes in N trials at 95% (z = 1.959964); K may be
/// fractional (a draw counted as half a win).
Interval wilson_interval(double k, long long n);

struct ScenarioStats {
  std::string scenario;
  long long episodes = 0;
  std::map<std::string, long long> counts;    ///< by outcome name
  std::map<std::string, Interval> intervals;  ///< by outcome name
  std::optional<double> median_time_to_shot_s;
  std::optional<double> mean_shot_speed_mps;  ///< over episodes with a shot
  /// The robot profile of its episodes ("mixed" when they differ, "" when none says).
  std::string profile;
  /// The realised kick: sd of kick_direction_error_deg (episodes with one, at least two) and
  /// the shot speed's sd over its mean (episodes with a shot, at least two).
  std::optional<double> kick_direction_sd_deg;
  std::optional<double> shot_speed_rel_sd;
  double falls_per_episode = 0.0;
};

/// Per-scenario statistics, scenarios in name order.
std::vector<ScenarioStats> summarize(const std::vector<EpisodeRecord>& records);

/// Rejects a second line for the same (scenario, index) and (unless ALLOW_GAPS, as for one
/// shard) holes in 0..max index per scenario; throws InputError naming them.
void check_complete(const std::vector<EpisodeRecord>& records, bool allow_gaps = false);

/// The expectation file (assets/expectations.yaml): per scenario, bounds per metric:
///   scenarios: {default: {goal_rate: {min: 0.6}, median_time_to_shot_s: {max: 25}}}
///   profiles: {ideal: {scenarios: {...}}}
/// A scenario's episodes are checked against the `profiles:` block of their robot profile
/// when there is one, else against the top-level `scenarios:`.
/// Metrics: <outcome>_rate (tested on its interval: min fails only when the whole interval
/// is below it, max only when the whole interval is above it), median_time_to_shot_s,
/// mean_shot_speed_mps, kick_direction_sd_deg, shot_speed_rel_sd and falls_per_episode
/// (tested on the value), episodes (at least).
/// Returns one message per failed bound (empty: the gate passes). Scenarios of the file
/// with no episodes in STATS are not checked (their bounds are still validated) and are
/// listed in NOT_CHECKED.
std::vector<std::string> check_expectations(const std::vector<ScenarioStats>& stats,
                                            const std::string& expect_file,
                                            std::vector<std::string>* not_checked = nullptr);

nlohmann::ordered_json stats_to_json(const std::vector<ScenarioStats>& stats);
std::string stats_to_csv(const std::vector<ScenarioStats>& stats);
/// A fixed-width table for people.
std::string stats_to_table(const std::vector<ScenarioStats>& stats);

}  // namespace spotkick::sim
