// Standings of a tournament from its matches: per pairing the win probability with its
// Wilson 95% interval, per team a Bradley-Terry rating with a bootstrap 95% interval, and
// a PNG of the pairwise win matrix.
//
// Bradley-Terry: P(i beats j) = p_i / (p_i + p_j), fitted by the MM iteration (Hunter
// 2004, "MM algorithms for generalized Bradley-Terry models"), a draw counting half a win
// each. Every pairing that played gets one virtual draw as a prior, so a team that won
// every match has a finite rating (without it the maximum likelihood is infinite).
// Ratings are on the Elo scale, 400 log10 p_i, centred on a mean of 0: a 100-point gap is a
// 64 % win probability. The interval: the fit repeated on kBootstrapSamples resamples of
// the matches (drawn with replacement, seeded), its 2.5th and 97.5th percentiles.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/analysis/stats.hpp"

namespace spotkick::sim {

inline constexpr int kBootstrapSamples = 1000;

/// One decided match between teams A and B.
struct MatchOutcome {
  std::string a, b;
  double a_score = 0.5;  ///< 1: A won, 0: B won, 0.5: a draw
};

struct PairingStanding {
  std::string a, b;
  long long matches = 0, a_wins = 0, b_wins = 0, draws = 0;
  double a_win_probability = 0.5;  ///< (A's wins + draws / 2) / matches
  Interval a_win_interval;         ///< Wilson 95%
};

struct TeamStanding {
  std::string name;
  long long matches = 0, wins = 0, losses = 0, draws = 0;
  double rating = 0.0, rating_lo = 0.0, rating_hi = 0.0;  ///< Elo scale, 95% bootstrap
};

struct Standings {
  std::vector<TeamStanding> teams;        ///< by rating, best first (ties by name)
  std::vector<PairingStanding> pairings;  ///< in (a, b) name order, a < b
  long long matches = 0;
};

/// Bradley-Terry ratings (Elo scale, mean 0) of TEAMS from MATCHES (names not in TEAMS
/// are an error: std::invalid_argument).
std::vector<double> bradley_terry(const std::vector<std::string>& teams,
                                  const std::vector<MatchOutcome>& matches);

/// The standings of MATCHES; the bootstrap is seeded with SEED.
Standings compute_standings(const std::vector<MatchOutcome>& matches, std::uint64_t seed);

nlohmann::ordered_json standings_to_json(const Standings& s);
/// standings.csv: one row per team; pairings.csv: one row per pairing.
std::string teams_to_csv(const Standings& s);
std::string pairings_to_csv(const Standings& s);
/// For people: the teams by rating, then the pairings.
std::string standings_to_table(const Standings& s);
/// The win matrix: row team's win probability against the column team, as a PNG at PATH.
void write_win_matrix(const Standings& s, const std::string& path, const std::string& title);

}  // namespace spotkick::sim
