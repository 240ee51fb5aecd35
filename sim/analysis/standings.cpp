#include "sim/analysis/standings.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

#include "common/image_io.hpp"
#include "common/rng.hpp"

namespace spotkick::sim {

namespace {

// Index of NAME in TEAMS, or an error.
size_t index_of(const std::vector<std::string>& teams, const std::string& name) {
  const auto it = std::find(teams.begin(), teams.end(), name);
  if (it == teams.end()) throw std::invalid_argument("bradley_terry: unknown team " + name);
  return static_cast<size_t>(it - teams.begin());
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

std::vector<double> bradley_terry(const std::vector<std::string>& teams,
                                  const std::vector<MatchOutcome>& matches) {
  const size_t n = teams.size();
  std::vector<double> wins(n, 0.0);
  std::vector<std::vector<double>> games(n, std::vector<double>(n, 0.0));
  for (const MatchOutcome& m : matches) {
    const size_t i = index_of(teams, m.a), j = index_of(teams, m.b);
    wins[i] += m.a_score;
    wins[j] += 1.0 - m.a_score;
    games[i][j] += 1.0;
    games[j][i] += 1.0;
  }
  // The prior: one virtual draw per pairing that played.
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j)
      if (i != j && games[i][j] > 0) {
        games[i][j] += 1.0;
        wins[i] += 0.5;
      }
  std::vector<double> p(n, 1.0), next(n);
  for (int iter = 0; iter < 10000; ++iter) {
    double change = 0.0;
    for (size_t i = 0; i < n; ++i) {
      double denom = 0.0;
      for (size_t j = 0; j < n; ++j)
        if (j != i && games[i][j] > 0) denom += games[i][j] / (p[i] + p[j]);
      next[i] = denom > 0 ? wins[i] / denom : 1.0;
    }
    // Fix the scale: geometric mean 1.
    double log_mean = 0.0;
    for (double v : next) log_mean += std::log(v) / static_cast<double>(n);
    for (size_t i = 0; i < n; ++i) {
      const double v = next[i] / std::exp(log_mean);
      change = std::max(change, std::abs(std::log(v / p[i])));
      p[i] = v;
    }
    if (change < 1e-12) break;
  }
  std::vector<double> rating(n);
  for (size_t i = 0; i < n; ++i) rating[i] = 400.0 * std::log10(p[i]);
  return rating;
}

Standings compute_standings(const std::vector<MatchOutcome>& matches, std::uint64_t seed) {
  Standings s;
  s.matches = static_cast<long long>(matches.size());
  std::vector<std::string> names;
  std::map<std::pair<std::string, std::string>, PairingStanding> pairings;
  for (const MatchOutcome& m : matches) {
    for (const std::string* t : {&m.a, &m.b})
      if (std::find(names.begin(), names.end(), *t) == names.end()) names.push_back(*t);
    const bool swap = m.b < m.a;
    PairingStanding& p = pairings[swap ? std::make_pair(m.b, m.a) : std::make_pair(m.a, m.b)];
    p.a = swap ? m.b : m.a;
    p.b = swap ? m.a : m.b;
    const double a_score = swap ? 1.0 - m.a_score : m.a_score;
    ++p.matches;
    if (a_score == 1.0)
      ++p.a_wins;
    else if (a_score == 0.0)
      ++p.b_wins;
    else
      ++p.draws;
  }
  std::sort(names.begin(), names.end());
  for (auto& [key, p] : pairings) {
    const double k = p.a_wins + 0.5 * p.draws;
    p.a_win_probability = k / p.matches;
    p.a_win_interval = wilson_interval(k, p.matches);
    s.pairings.push_back(p);
  }
  const std::vector<double> rating = bradley_terry(names, matches);
  // The bootstrap: refits on resampled match lists.
  std::vector<std::vector<double>> samples(names.size());
  Rng rng = Rng::split(seed, "standings-bootstrap");
  std::vector<MatchOutcome> resample(matches.size());
  for (int b = 0; b < kBootstrapSamples && !matches.empty(); ++b) {
    for (MatchOutcome& r : resample)
      r = matches[static_cast<size_t>(rng.uniform() * static_cast<double>(matches.size()))];
    // A resample can leave a team out: it keeps rating 0 there (it played nobody).
    std::vector<std::string> present;
    for (const std::string& t : names)
      for (const MatchOutcome& r : resample)
        if (r.a == t || r.b == t) {
          present.push_back(t);
          break;
        }
    const std::vector<double> fit = bradley_terry(present, resample);
    for (size_t i = 0; i < names.size(); ++i) {
      const auto it = std::find(present.begin(), present.end(), names[i]);
      samples[i].push_back(it == present.end() ? 0.0
                                               : fit[static_cast<size_t>(it - present.begin())]);
    }
  }
  for (size_t i = 0; i < names.size(); ++i) {
    TeamStanding t;
    t.name = names[i];
    t.rating = rating[i];
    std::vector<double>& v = samples[i];
    std::sort(v.begin(), v.end());
    if (!v.empty()) {
      const auto at = [&](double q) {
        return v[static_cast<size_t>(std::floor(q * (v.size() - 1) + 0.5))];
      };
      t.rating_lo = at(0.025);
      t.rating_hi = at(0.975);
    }
    for (const PairingStanding& p : s.pairings) {
      if (p.a != t.name && p.b != t.name) continue;
      const bool is_a = p.a == t.name;
      t.matches += p.matches;
      t.wins += is_a ? p.a_wins : p.b_wins;
      t.losses += is_a ? p.b_wins : p.a_wins;
      t.draws += p.draws;
    }
    s.teams.push_back(t);
  }
  std::stable_sort(
      s.teams.begin(), s.teams.end(),
      [](const TeamStanding& x, const TeamStanding& y) { return x.rating > y.rating; });
  return s;
}

nlohmann::ordered_json standings_to_json(const Standings& s) {
  nlohmann::ordered_json j;
  j["matches"] = s.matches;
  j["rating"] = "Bradley-Terry, Elo scale (400 log10), mean 0, bootstrap 95% interval";
  j["teams"] = nlohmann::ordered_json::array();
  for (const TeamStanding& t : s.teams)
    j["teams"].push_back({{"name", t.name},
                          {"rating", t.rating},
                          {"rating_95", {t.rating_lo, t.rating_hi}},
                          {"matches", t.matches},
                          {"wins", t.wins},
                          {"losses", t.losses},
                          {"draws", t.draws}});
  j["pairings"] = nlohmann::ordered_json::array();
  for (const PairingStanding& p : s.pairings)
    j["pairings"].push_back({{"teams", {p.a, p.b}},
                             {"matches", p.matches},
                             {"wins", {p.a_wins, p.b_wins}},
                             {"draws", p.draws},
                             {"win_probability", p.a_win_probability},
                             {"win_probability_95", {p.a_win_interval.lo, p.a_win_interval.hi}}});
  return j;
}

std::string teams_to_csv(const Standings& s) {
  std::string out = "team,rating,rating_lo,rating_hi,matches,wins,losses,draws\n";
  for (const TeamStanding& t : s.teams)
    out += t.name + "," + fixed(t.rating, 2) + "," + fixed(t.rating_lo, 2) + "," +
           fixed(t.rating_hi, 2) + "," + std::to_string(t.matches) + "," + std::to_string(t.wins) +
           "," + std::to_string(t.losses) + "," + std::to_string(t.draws) + "\n";
  return out;
}

std::string pairings_to_csv(const Standings& s) {
  std::string out = "team_a,team_b,matches,a_wins,b_wins,draws,a_win_probability,lo,hi\n";
  for (const PairingStanding& p : s.pairings)
    out += p.a + "," + p.b + "," + std::to_string(p.matches) + "," + std::to_string(p.a_wins) +
           "," + std::to_string(p.b_wins) + "," + std::to_string(p.draws) + "," +
           fixed(p.a_win_probability, 4) + "," + fixed(p.a_win_interval.lo, 4) + "," +
           fixed(p.a_win_interval.hi, 4) + "\n";
  return out;
}

std::string standings_to_table(const Standings& s) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "%-16s %8s %18s %7s %5s %6s %5s\n", "team", "rating",
                "95% interval", "matches", "wins", "losses", "draws");
  out << line;
  for (const TeamStanding& t : s.teams) {
    std::snprintf(line, sizeof line, "%-16s %8.1f   [%6.1f, %6.1f] %7lld %5lld %6lld %5lld\n",
                  t.name.c_str(), t.rating, t.rating_lo, t.rating_hi, t.matches, t.wins, t.losses,
                  t.draws);
    out << line;
  }
  for (const PairingStanding& p : s.pairings) {
    std::snprintf(line, sizeof line, "%s beats %s in %.0f%% [%.0f, %.0f] of %lld matches\n",
                  p.a.c_str(), p.b.c_str(), 100 * p.a_win_probability, 100 * p.a_win_interval.lo,
                  100 * p.a_win_interval.hi, p.matches);
    out << line;
  }
  return out.str();
}

void write_win_matrix(const Standings& s, const std::string& path, const std::string& title) {
  const int n = static_cast<int>(s.teams.size()), cell = 90, left = 150, top = 70;
  cv::Mat img(top + n * cell + 40, left + n * cell + 20, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Scalar black(0, 0, 0);
  cv::putText(img, title, cv::Point(10, 22), cv::FONT_HERSHEY_SIMPLEX, 0.55, black);
  // Row team's win probability against the column team (rows and columns by rating).
  const auto probability = [&](const std::string& row, const std::string& col, long long& m) {
    for (const PairingStanding& p : s.pairings) {
      if (p.a == row && p.b == col) return (m = p.matches), p.a_win_probability;
      if (p.a == col && p.b == row) return (m = p.matches), 1.0 - p.a_win_probability;
    }
    return (m = 0), -1.0;
  };
  for (int c = 0; c < n; ++c)
    cv::putText(img, s.teams[c].name.substr(0, 11), cv::Point(left + c * cell + 4, top - 8),
                cv::FONT_HERSHEY_SIMPLEX, 0.4, black);
  for (int r = 0; r < n; ++r) {
    cv::putText(img, s.teams[r].name.substr(0, 18), cv::Point(8, top + r * cell + cell / 2 + 5),
                cv::FONT_HERSHEY_SIMPLEX, 0.45, black);
    for (int c = 0; c < n; ++c) {
      const cv::Rect box(left + c * cell, top + r * cell, cell - 2, cell - 2);
      long long m = 0;
      const double p = r == c ? -1.0 : probability(s.teams[r].name, s.teams[c].name, m);
      // Red (loses) through white to green (wins); grey where they did not meet.
      const double fade = p >= 0.5 ? 255 * 2 * (1 - p) : 255 * 2 * p;  // 255 at p = 0.5
      const cv::Scalar colour = p < 0      ? cv::Scalar(225, 225, 225)
                                : p >= 0.5 ? cv::Scalar(fade, 255, fade)
                                           : cv::Scalar(fade, fade, 255);
      cv::rectangle(img, box, colour, cv::FILLED);
      if (p >= 0) {
        cv::putText(img, fixed(100 * p, 0) + "%", cv::Point(box.x + 22, box.y + 42),
                    cv::FONT_HERSHEY_SIMPLEX, 0.6, black);
        cv::putText(img, "of " + std::to_string(m), cv::Point(box.x + 24, box.y + 64),
                    cv::FONT_HERSHEY_SIMPLEX, 0.4, black);
      }
    }
  }
  cv::putText(img, "row team's win probability against the column team",
              cv::Point(10, img.rows - 14), cv::FONT_HERSHEY_SIMPLEX, 0.45, black);
  write_png_file(path, img.cols, img.rows, img.channels(), img.data, img.step, true);
}

}  // namespace spotkick::sim
