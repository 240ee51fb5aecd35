// Standings against closed forms: the two-team Bradley-Terry fit with its prior, the
// likelihood equations of a many-team fit, Wilson intervals, and a bootstrap that is
// reproducible and narrows with more matches.
#include "sim/analysis/standings.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>

namespace spotkick::sim {
namespace {

std::vector<MatchOutcome> series(const std::string& a, const std::string& b, int a_wins, int b_wins,
                                 int draws = 0) {
  std::vector<MatchOutcome> m;
  for (int i = 0; i < a_wins; ++i) m.push_back({a, b, 1.0});
  for (int i = 0; i < b_wins; ++i) m.push_back({b, a, 1.0});  // either order of names
  for (int i = 0; i < draws; ++i) m.push_back({a, b, 0.5});
  return m;
}

TEST(Standings, TwoTeamsFitTheClosedFormWithOneVirtualDraw) {
  // With the prior, p_a / (p_a + p_b) = (w_a + 1/2) / (n + 1) exactly.
  for (const auto& [w, l] : std::vector<std::pair<int, int>>{{7, 3}, {10, 0}, {2, 9}}) {
    const std::vector<double> r = bradley_terry({"a", "b"}, series("a", "b", w, l));
    const double expected = 400 * std::log10((w + 0.5) / (l + 0.5));
    EXPECT_NEAR(r[0] - r[1], expected, 1e-6) << w << "-" << l;
    EXPECT_NEAR(r[0] + r[1], 0.0, 1e-9);  // centred
  }
}

TEST(Standings, ManyTeamsSatisfyTheLikelihoodEquations) {
  // At the maximum, each team's expected wins equal its wins (prior included).
  std::vector<MatchOutcome> m = series("a", "b", 6, 4);
  for (const MatchOutcome& x : series("b", "c", 5, 2, 1)) m.push_back(x);
  for (const MatchOutcome& x : series("a", "c", 8, 1)) m.push_back(x);
  for (const MatchOutcome& x : series("c", "d", 3, 3)) m.push_back(x);
  const std::vector<std::string> teams = {"a", "b", "c", "d"};
  const std::vector<double> r = bradley_terry(teams, m);
  for (size_t i = 0; i < teams.size(); ++i) {
    double wins = 0, expected = 0;
    std::map<std::string, int> games;
    for (const MatchOutcome& x : m) {
      if (x.a == teams[i]) wins += x.a_score, ++games[x.b];
      if (x.b == teams[i]) wins += 1 - x.a_score, ++games[x.a];
    }
    for (const auto& [other, n] : games) {
      const double rj =
          r[static_cast<size_t>(std::find(teams.begin(), teams.end(), other) - teams.begin())];
      const double p = 1.0 / (1.0 + std::pow(10.0, (rj - r[i]) / 400.0));
      wins += 0.5;  // the virtual draw
      expected += (n + 1) * p;
    }
    EXPECT_NEAR(expected, wins, 1e-6) << teams[i];
  }
  EXPECT_GT(r[0], r[1]);  // a beat b and c
  EXPECT_GT(r[1], r[2]);
}

TEST(Standings, PairingsCountWinsEitherWayRoundAndUseWilson) {
  const Standings s = compute_standings(series("b", "a", 7, 2, 1), 1);
  ASSERT_EQ(s.pairings.size(), 1u);
  const PairingStanding& p = s.pairings[0];
  EXPECT_EQ(p.a, "a");  // name order
  EXPECT_EQ(p.a_wins, 2);
  EXPECT_EQ(p.b_wins, 7);
  EXPECT_EQ(p.draws, 1);
  EXPECT_DOUBLE_EQ(p.a_win_probability, 0.25);
  const Interval w = wilson_interval(2.5, 10);
  EXPECT_DOUBLE_EQ(p.a_win_interval.lo, w.lo);
  EXPECT_DOUBLE_EQ(p.a_win_interval.hi, w.hi);
  ASSERT_EQ(s.teams.size(), 2u);
  EXPECT_EQ(s.teams[0].name, "b");  // best first
  EXPECT_EQ(s.teams[0].wins, 7);
  EXPECT_EQ(s.teams[0].losses, 2);
  EXPECT_EQ(s.teams[0].draws, 1);
}

TEST(Standings, TheBootstrapIsSeededContainsTheFitAndNarrowsWithMoreMatches) {
  const Standings few = compute_standings(series("a", "b", 6, 4), 3);
  const Standings again = compute_standings(series("a", "b", 6, 4), 3);
  const Standings many = compute_standings(series("a", "b", 70, 30), 3);
  EXPECT_EQ(standings_to_json(few).dump(), standings_to_json(again).dump());
  for (const TeamStanding& t : few.teams) {
    EXPECT_LE(t.rating_lo, t.rating);
    EXPECT_GE(t.rating_hi, t.rating);
  }
  const auto width = [](const Standings& s) { return s.teams[0].rating_hi - s.teams[0].rating_lo; };
  EXPECT_LT(width(many), 0.5 * width(few));
  // 70-30 over 100 (Wilson [0.61, 0.78]): the better team's interval is above the other's.
  EXPECT_GT(many.teams[0].rating_lo, many.teams[1].rating_hi);
  EXPECT_LT(few.teams[0].rating_lo, few.teams[1].rating_hi);  // 6-4 tells them apart not
}

TEST(Standings, WritesTablesAndAWinMatrix) {
  std::vector<MatchOutcome> m = series("a", "b", 3, 1);
  for (const MatchOutcome& x : series("a", "c", 2, 2)) m.push_back(x);
  const Standings s = compute_standings(m, 1);
  EXPECT_EQ(teams_to_csv(s).substr(0, 11), "team,rating");
  EXPECT_NE(pairings_to_csv(s).find("a,b,4,3,1,0,0.7500,"), std::string::npos)
      << pairings_to_csv(s);
  EXPECT_NE(standings_to_table(s).find("a beats b in 75%"), std::string::npos);
  const std::string png = ::testing::TempDir() + "/win_matrix.png";
  write_win_matrix(s, png, "test");
  const cv::Mat img = cv::imread(png);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 150 + 3 * 90 + 20);
}

}  // namespace
}  // namespace spotkick::sim
