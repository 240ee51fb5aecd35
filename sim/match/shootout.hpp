// The rules of a penalty shoot-out (RoboCup Humanoid League, as in football): the teams
// kick alternately, five trials each; it ends as soon as one team cannot catch up with the
// kicks it has left; a level score after five each goes to sudden-death rounds of one kick
// each, in the same order, until a round ends with one team ahead. Pure bookkeeping over
// the trials' results, so tests drive it with hand-made sequences.
//
// Bench limit (not a rule): after kMaxSuddenDeathRounds level rounds the match is a draw.
// Two teams that (nearly) always score would otherwise play for ever; a draw is rare
// (it needs that many level rounds) and the standings count it as half a win each.
#pragma once

#include <array>
#include <optional>

namespace spotkick::sim {

inline constexpr int kShootoutKicks = 5;
inline constexpr int kMaxSuddenDeathRounds = 10;

class Shootout {
 public:
  /// FIRST_TEAM (0 or 1) kicks the first trial of every round.
  explicit Shootout(int first_team = 0, int max_sudden_death_rounds = kMaxSuddenDeathRounds);

  /// True once the result cannot change (a winner, or a draw at the round limit).
  bool decided() const { return decided_; }
  /// The team that kicks the next trial (meaningful only while !decided()).
  int next_team() const;
  /// Trials recorded so far.
  int trials() const { return trials_; }
  /// Records the next trial: GOAL or not. Throws std::logic_error once decided().
  void record(bool goal);

  const std::array<int, 2>& score() const { return score_; }
  /// The winning team once decided; empty while undecided and for a draw.
  std::optional<int> winner() const;
  /// Sudden-death rounds started so far.
  int sudden_death_rounds() const { return sudden_death_rounds_; }
  int first_team() const { return first_; }

 private:
  int first_, max_rounds_;
  int trials_ = 0;
  std::array<int, 2> score_{0, 0};
  std::array<int, 2> taken_{0, 0};  // kicks taken in the current phase (regular or a round)
  int phase_kicks_ = kShootoutKicks;
  int sudden_death_rounds_ = 0;
  bool decided_ = false;
};

}  // namespace spotkick::sim
