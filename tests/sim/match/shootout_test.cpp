// The shoot-out rules against hand-made sequences of results.
#include "sim/match/shootout.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace spotkick::sim {
namespace {

// Plays RESULTS ('G' goal, '-' not) in order while undecided; returns how many were used.
int play(Shootout& s, const std::string& results) {
  int used = 0;
  for (char c : results) {
    if (s.decided()) break;
    s.record(c == 'G');
    ++used;
  }
  return used;
}

TEST(Shootout, TeamsAlternateFromTheFirstKickerInBothPhases) {
  for (int first : {0, 1}) {
    Shootout s(first);
    std::string order;
    // Every kick scores: level after five each, then sudden death; stop after 14 trials.
    for (int k = 0; k < 14 && !s.decided(); ++k) {
      order += static_cast<char>('0' + s.next_team());
      s.record(true);
    }
    const std::string expected = first == 0 ? "01010101010101" : "10101010101010";
    EXPECT_EQ(order, expected);
  }
}

TEST(Shootout, EndsAsSoonAsOneTeamCannotCatchUp) {
  // A scores 3 of 3, B misses 3 of 3: B's 2 left cannot reach 3 -> over after 6 trials.
  Shootout s(0);
  EXPECT_EQ(play(s, "G-G-G-GGGG"), 6);
  EXPECT_TRUE(s.decided());
  EXPECT_EQ(s.score()[0], 3);
  EXPECT_EQ(s.score()[1], 0);
  EXPECT_EQ(s.winner(), 0);
  EXPECT_EQ(s.sudden_death_rounds(), 0);
  EXPECT_THROW(s.record(true), std::logic_error);  // no trial after the result is decided
}

TEST(Shootout, EndsBeforeTheTrailingTeamsLastKick) {
  // B kicks first: B G, A -, B G, A -, B G, A G, B -, A - -> B 3, A 1 after 8 trials, and
  // A's one kick left cannot reach 3.
  Shootout s(1);
  EXPECT_EQ(play(s, "G-G-GG--GG"), 8);
  EXPECT_EQ(s.score()[1], 3);
  EXPECT_EQ(s.score()[0], 1);
  EXPECT_EQ(s.winner(), 1);
}

TEST(Shootout, GoesToTheLastKickWhenItCanStillChange) {
  // A misses its fifth, B one of its first four: 4-4 after ten, nothing decided early.
  Shootout s(0);
  EXPECT_EQ(play(s, "GGG-GGGG-G"), 10);
  EXPECT_EQ(s.score()[0], 4);
  EXPECT_EQ(s.score()[1], 4);
  EXPECT_FALSE(s.decided());
  EXPECT_EQ(s.sudden_death_rounds(), 1);  // level after five each
}

TEST(Shootout, SuddenDeathEndsWithTheFirstUnequalRound) {
  Shootout s(0);
  // Five each all scored (10), round 1 both score, round 2 both miss, round 3 A scores, B not.
  EXPECT_EQ(play(s,
                 "GGGGGGGGGG"
                 "GG"
                 "--"
                 "G-"
                 "GG"),
            16);
  EXPECT_TRUE(s.decided());
  EXPECT_EQ(s.winner(), 0);
  EXPECT_EQ(s.sudden_death_rounds(), 3);
  EXPECT_EQ(s.score()[0], 7);
  EXPECT_EQ(s.score()[1], 6);
}

TEST(Shootout, ARoundIsNotDecidedAfterItsFirstKick) {
  Shootout s(0);
  play(s, "GGGGGGGGGG");  // 5-5
  s.record(false);        // A misses its round-1 kick: B can still win or level
  EXPECT_FALSE(s.decided());
  s.record(true);
  EXPECT_TRUE(s.decided());
  EXPECT_EQ(s.winner(), 1);
}

TEST(Shootout, IsADrawAtTheRoundLimit) {
  Shootout s(0, 2);
  EXPECT_EQ(play(s, std::string(30, 'G')), 14);  // 10 + 2 rounds of 2
  EXPECT_TRUE(s.decided());
  EXPECT_FALSE(s.winner().has_value());
  EXPECT_EQ(s.sudden_death_rounds(), 2);
}

TEST(Shootout, NoGoalsAtAllGoesToSuddenDeathToo) {
  Shootout s(1);
  EXPECT_EQ(play(s,
                 "----------"
                 "G-"),
            12);
  EXPECT_EQ(s.winner(), 1);  // B kicked first in the round and scored
}

}  // namespace
}  // namespace spotkick::sim
