// Tournaments: every pairing of the teams plays M shoot-outs on one venue, the first kick
// alternating (match m: the pairing's first team kicks first when m is even). Trials run in
// parallel on J workers like batch episodes (worker processes, each with its own EGL
// context): each match has at most one trial in flight, and a match's next trial is known
// once its last one ended, so J workers keep J matches going. Each match's seed depends
// only on (tournament seed, the two team names, m) and each trial's on (match seed, trial
// index), so job counts, shards and resumes give the same matches.
//
// DIR/matches.jsonl gets one line per finished match (written as it ends; a rerun skips the
// matches there, refuses lines of another experiment, and at the end the file is rewritten
// in pairing order so it is byte-identical for any job count); then DIR/standings.json,
// standings.csv, pairings.csv and win_matrix.png from all its lines (sim/analysis/standings).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/analysis/standings.hpp"
#include "sim/batch/provenance.hpp"
#include "sim/episode/episode.hpp"
#include "sim/match/match.hpp"
#include "sim/match/team.hpp"

namespace spotkick::sim {

class EglContext;

/// The most matches per pairing one tournament accepts (a typo must not look like a hang).
constexpr long long kMaxMatches = 1'000'000;

/// The teams and the venue of a tournament or a match, with every trial's model (kicker of
/// one team against the keeper of another) loaded once and shared read-only.
class TournamentSetup {
 public:
  /// Throws InputError for a bad team or venue file, a team named twice, fewer than two teams.
  TournamentSetup(const std::vector<std::string>& team_files, const std::string& venue_file,
                  const ScenarioOverrides& overrides, std::uint64_t seed);
  const std::vector<Team>& teams() const { return teams_; }
  const Scenario& venue() const { return venue_; }
  /// The index of the team named NAME, or -1.
  int team_index(const std::string& name) const;
  /// The model of KICKING's kicker against KEEPING's keeper.
  const EpisodeModel& model(size_t kicking, size_t keeping) const;
  /// The provenance of the matches between teams I and J: seed, code, venue and the teams'
  /// files.
  Provenance provenance(size_t i, size_t j) const;
  /// One trial's episode result (an `error` outcome naming the exception when it throws).
  nlohmann::ordered_json run_trial(size_t kicking, size_t keeping, std::uint64_t seed,
                                   EglContext& context) const;

 private:
  std::vector<Team> teams_;
  Scenario venue_;
  std::string venue_file_;
  std::uint64_t seed_;
  std::vector<std::unique_ptr<EpisodeModel>> models_;  // kicking * teams + keeping
  std::vector<Provenance> provenances_;                // same index
  Provenance compute_provenance(size_t i, size_t j) const;
};

struct TournamentOptions {
  std::vector<std::string> team_files;
  std::string venue_file;       ///< the scenario the matches are played on
  ScenarioOverrides overrides;  ///< the venue's camera model (--camera)
  long long matches = 10;       ///< per pairing
  int jobs = 1;
  /// As BatchOptions::worker_command: the program's own worker (tournament-worker).
  std::vector<std::string> worker_command;
  std::uint64_t seed = 1;
  std::string out_dir = "tournament";
  int shard_index = 0;   ///< this process plays the matches g (pairing p, match m; g = p M + m)
  int shard_count = 1;   ///< with g % shard_count == shard_index
  bool progress = true;  ///< a line on stderr per finished match
};

/// Seed of match M between the teams named A and B (in the tournament's team order).
std::uint64_t match_seed(std::uint64_t seed, const std::string& a, const std::string& b,
                         long long m);

/// One match of a tournament: the pairing (team indices I < J), its number M in the pairing
/// and who kicks first (team I when M is even, J when odd).
struct ScheduledMatch {
  size_t i = 0, j = 0;
  long long m = 0;
  int first = 0;  ///< 0: team I, 1: team J
};

/// The matches of shard (K, N) of a tournament of TEAMS teams with MATCHES per pairing:
/// match g (pairings in order (0,1), (0,2), ..., then m) when g % N == K.
std::vector<ScheduledMatch> schedule_matches(size_t teams, long long matches, int shard_index,
                                             int shard_count);

struct TournamentReport {
  long long played = 0;   ///< matches played now
  long long skipped = 0;  ///< already in matches.jsonl
  long long trials = 0;   ///< trials played now
  long long errors = 0;   ///< of those, ended in `error`
  Standings standings;    ///< of everything in matches.jsonl
};

/// Plays the tournament; throws InputError for bad input, RenderError when workers fail.
TournamentReport run_tournament(const TournamentOptions& options);

/// The worker side: loads the setup, says "ready", answers each "KICKING KEEPING SEED"
/// line with the trial's result line until EOF.
int serve_tournament_worker(const TournamentOptions& options, int worker_id);

/// The decided matches in FILES (matches.jsonl of one tournament or of its shards), checked
/// to be one experiment with no match twice; SEED gets the tournament seed.
std::vector<MatchOutcome> read_matches(const std::vector<std::string>& files, std::uint64_t& seed);

/// standings.json, standings.csv, pairings.csv and win_matrix.png in DIR.
void write_standings(const Standings& s, const std::string& dir, const std::string& title);

}  // namespace spotkick::sim
