#include "sim/match/match.hpp"

#include <sstream>

#include "common/rng.hpp"

namespace spotkick::sim {

std::uint64_t trial_seed(std::uint64_t match_seed, int index) {
  return mix64(mix64(match_seed) ^ mix64(0x7a1a10000ULL + static_cast<std::uint64_t>(index)));
}

bool MatchTrial::goal() const {
  const auto it = episode.find("outcome");
  return it != episode.end() && *it == "goal";
}

MatchState::MatchState(std::array<std::string, 2> teams, std::uint64_t seed, int first_team)
    : teams_(std::move(teams)), seed_(seed), rules_(first_team) {}

void MatchState::record(nlohmann::ordered_json episode) {
  MatchTrial trial;
  trial.index = rules_.trials();
  trial.kicking_team = rules_.next_team();
  trial.episode = std::move(episode);
  rules_.record(trial.goal());
  trials_.push_back(std::move(trial));
}

int MatchState::errors() const {
  int n = 0;
  for (const MatchTrial& t : trials_) n += t.episode.value("outcome", "") == "error";
  return n;
}

MatchState play_match(std::array<std::string, 2> teams, std::uint64_t seed, int first_team,
                      const TrialRunner& run_trial) {
  MatchState match(std::move(teams), seed, first_team);
  while (!match.decided()) match.record(run_trial(match.next_kicking_team(), match.next_seed()));
  return match;
}

nlohmann::ordered_json match_to_json(const MatchState& m) {
  nlohmann::ordered_json j;
  j["teams"] = {m.teams()[0], m.teams()[1]};
  j["seed"] = m.seed();
  j["first"] = m.teams()[m.rules().first_team()];
  j["trials"] = nlohmann::ordered_json::array();
  for (const MatchTrial& t : m.trials()) {
    nlohmann::ordered_json tj;
    tj["index"] = t.index;
    tj["kicking_team"] = m.teams()[t.kicking_team];
    tj["outcome"] = t.episode.value("outcome", "error");
    for (const auto& [key, value] : t.episode.items())
      if (key != "outcome") tj[key] = value;
    j["trials"].push_back(std::move(tj));
  }
  j["score"] = {m.rules().score()[0], m.rules().score()[1]};
  const std::optional<int> w = m.rules().winner();
  j["winner"] = w ? nlohmann::ordered_json(m.teams()[*w]) : nlohmann::ordered_json(nullptr);
  j["sudden_death_rounds"] = m.rules().sudden_death_rounds();
  j["errors"] = m.errors();
  return j;
}

std::string match_to_text(const MatchState& m) {
  std::ostringstream out;
  std::array<int, 2> running{0, 0};
  for (const MatchTrial& t : m.trials()) {
    running[t.kicking_team] += t.goal();
    const std::string outcome = t.episode.value("outcome", "error");
    out << "  trial " << (t.index + 1) << (t.index >= 2 * kShootoutKicks ? " (sudden death)" : "")
        << ": " << m.teams()[t.kicking_team] << " kicks, " << outcome;
    if (const auto c = t.episode.find("crossing"); c != t.episode.end() && c->is_array())
      out << " (crossing y " << (*c)[0].get<double>() << ")";
    out << "  " << running[0] << "-" << running[1] << "\n";
  }
  const std::optional<int> w = m.rules().winner();
  out << m.teams()[0] << " " << m.rules().score()[0] << " - " << m.rules().score()[1] << " "
      << m.teams()[1] << ": "
      << (w ? m.teams()[*w] + " wins" : std::string("a draw (sudden-death round limit)"));
  if (m.rules().sudden_death_rounds() > 0)
    out << " after " << m.rules().sudden_death_rounds() << " sudden-death round(s)";
  out << "\n";
  return out.str();
}

}  // namespace spotkick::sim
