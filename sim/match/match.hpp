// One penalty shoot-out between two teams: trials chosen by the Shootout rules, each an
// episode on the venue with the kicking team's kicker against the other team's keeper,
// seeded by (match seed, trial index) only, so a match is the same whichever machine, job
// count or order plays its trials.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/match/shootout.hpp"

namespace spotkick::sim {

/// Seed of trial INDEX (0-based) of a match seeded with MATCH_SEED.
std::uint64_t trial_seed(std::uint64_t match_seed, int index);

struct MatchTrial {
  int index = 0;
  int kicking_team = 0;            ///< 0 or 1 (the match's teams)
  nlohmann::ordered_json episode;  ///< the episode's result (run --json fields)
  bool goal() const;
};

/// A match being played: the next trial to run and the results so far.
class MatchState {
 public:
  MatchState(std::array<std::string, 2> teams, std::uint64_t seed, int first_team);
  bool decided() const { return rules_.decided(); }
  int next_index() const { return rules_.trials(); }
  int next_kicking_team() const { return rules_.next_team(); }
  std::uint64_t next_seed() const { return trial_seed(seed_, rules_.trials()); }
  /// The next trial's episode result (an `error` outcome counts as no goal).
  void record(nlohmann::ordered_json episode);

  const std::array<std::string, 2>& teams() const { return teams_; }
  std::uint64_t seed() const { return seed_; }
  const Shootout& rules() const { return rules_; }
  const std::vector<MatchTrial>& trials() const { return trials_; }
  /// Trials that ended in `error` (the bench's failure, not the teams').
  int errors() const;

 private:
  std::array<std::string, 2> teams_;
  std::uint64_t seed_;
  Shootout rules_;
  std::vector<MatchTrial> trials_;
};

/// Runs one trial: the episode of KICKING_TEAM's kicker against the other's keeper with SEED.
using TrialRunner = std::function<nlohmann::ordered_json(int kicking_team, std::uint64_t seed)>;

/// Plays the match to its end, trial by trial.
MatchState play_match(std::array<std::string, 2> teams, std::uint64_t seed, int first_team,
                      const TrialRunner& run_trial);

/// {"teams", "seed", "first", "trials": [{"index", "kicking_team", "outcome", ...episode
/// fields}], "score": [a, b], "winner" (a name, or null for a draw), "sudden_death_rounds",
/// "errors"}; key order fixed.
nlohmann::ordered_json match_to_json(const MatchState& match);

/// One line per trial and the result, for people.
std::string match_to_text(const MatchState& match);

}  // namespace spotkick::sim
