#include "sim/match/shootout.hpp"

#include <stdexcept>

namespace spotkick::sim {

Shootout::Shootout(int first_team, int max_sudden_death_rounds)
    : first_(first_team), max_rounds_(max_sudden_death_rounds) {
  if (first_team != 0 && first_team != 1) throw std::logic_error("Shootout: first team 0 or 1");
}

int Shootout::next_team() const { return (first_ + trials_) % 2; }

void Shootout::record(bool goal) {
  if (decided_) throw std::logic_error("Shootout: a trial after the result was decided");
  const int team = next_team();
  ++trials_;
  ++taken_[team];
  if (goal) ++score_[team];
  // Ahead by more than the other team can still score in this phase.
  for (int t = 0; t < 2; ++t)
    if (score_[t] > score_[1 - t] + (phase_kicks_ - taken_[1 - t])) decided_ = true;
  if (decided_ || taken_[0] < phase_kicks_ || taken_[1] < phase_kicks_) return;
  // Both took every kick of the phase and the score is level: another round.
  if (sudden_death_rounds_ == max_rounds_) {
    decided_ = true;  // a draw (the bench's limit)
    return;
  }
  ++sudden_death_rounds_;
  phase_kicks_ = 1;
  taken_ = {0, 0};
}

std::optional<int> Shootout::winner() const {
  if (!decided_ || score_[0] == score_[1]) return std::nullopt;
  return score_[0] > score_[1] ? 0 : 1;
}

}  // namespace spotkick::sim
