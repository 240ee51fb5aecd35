#include "sim/analysis/stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "common/error.hpp"
#include "common/yaml_reader.hpp"

namespace spotkick::sim {

namespace {

// Reads one episodes.jsonl object field by field under its key's name, so an error names
// the key and the bad value.
class LineReader {
 public:
  explicit LineReader(EpisodeRecord& r) : r_(r) {}
  [[noreturn]] void fail(const std::string& msg) const {
    throw_input_error(r_.source, r_.line_no, "", msg);
  }
  [[noreturn]] void bad(const nlohmann::ordered_json& v, const std::string& why) const {
    throw_input_error(r_.source, r_.line_no, key_, "bad value '" + v.dump() + "': " + why);
  }
  const nlohmann::ordered_json& field(const char* name) {
    key_ = name;
    if (!r_.line.contains(name)) fail(std::string("missing key '") + name + "'");
    return r_.line[name];
  }
  // An optional array of N numbers: absent or null when there was no shot.
  const nlohmann::ordered_json* numbers(const char* name, size_t n) {
    key_ = name;
    if (!r_.line.contains(name) || r_.line[name].is_null()) return nullptr;
    const nlohmann::ordered_json& v = r_.line[name];
    if (!v.is_array() || v.size() != n)
      throw_input_error(r_.source, r_.line_no, name,
                        std::string("expected ") + (n == 2 ? "two" : "three") + " numbers, got '" +
                            v.dump() + "'");
    return &v;
  }
  const std::string& key() const { return key_; }
  void set_key(const char* name) { key_ = name; }

 private:
  EpisodeRecord& r_;
  std::string key_;
};

// scenario, index, outcome and the shot's time and speed.
void read_required(LineReader& in, EpisodeRecord& r) {
  r.scenario = in.field("scenario").get<std::string>();
  if (r.scenario.empty()) in.bad(r.line["scenario"], "an empty scenario name");
  // get<long long> would truncate 1.5 and wrap 2^63: read the index strictly.
  const auto& index = in.field("index");
  if (!index.is_number_integer() ||
      (index.is_number_unsigned() && index.get<unsigned long long>() > (1ULL << 62)) ||
      (!index.is_number_unsigned() && index.get<long long>() < 0))
    in.bad(index, "an episode index is a whole number 0 .. 2^62");
  r.index = index.get<long long>();
  r.outcome = in.field("outcome").get<std::string>();
  const auto& t = in.field("time_to_shot_s");
  if (!t.is_null()) r.time_to_shot_s = t.get<double>();
  if (r.time_to_shot_s && *r.time_to_shot_s < 0) in.bad(t, "a time must not be negative");
  in.set_key("shot_speed_mps");
  r.shot_speed_mps = r.line.value("shot_speed_mps", 0.0);
  if (r.shot_speed_mps < 0) in.bad(r.line["shot_speed_mps"], "a speed must not be negative");
}

// Where the ball crossed, where the keeper stood and where the ball ended (optional).
void read_places(LineReader& in, EpisodeRecord& r) {
  if (const auto* c = in.numbers("crossing", 2)) {
    r.crossing_y = c->at(0).get<double>();
    r.crossing_z = c->at(1).get<double>();
  }
  if (const auto* k = in.numbers("keeper_at_shot", 2)) r.keeper_y = k->at(1).get<double>();
  if (const auto* e = in.numbers("ball_end", 3)) r.end_y = e->at(1).get<double>();
}

// The robot fields (absent in lines written before robot profiles existed).
void read_robot(LineReader& in, EpisodeRecord& r) {
  in.set_key("profile");
  if (r.line.contains("profile")) r.profile = r.line["profile"].get<std::string>();
  in.set_key("kick_direction_error_deg");
  if (r.line.contains("kick_direction_error_deg") && !r.line["kick_direction_error_deg"].is_null())
    r.kick_direction_error_deg = r.line["kick_direction_error_deg"].get<double>();
  in.set_key("falls");
  if (r.line.contains("falls")) {
    const auto& f = r.line["falls"];
    if (!f.is_number_integer() || f.get<long long>() < 0 || f.get<long long>() > 1000000)
      in.bad(f, "a count of falls is a whole number >= 0");
    r.falls = f.get<int>();
  }
}

}  // namespace

EpisodeRecord parse_record(const std::string& text, const std::string& source, int line_no) {
  EpisodeRecord r;
  r.source = source;
  r.line_no = line_no;
  LineReader in(r);
  try {
    r.line = nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    in.fail(std::string("not a JSON object: ") + e.what());
  }
  if (!r.line.is_object()) in.fail("not a JSON object");
  try {
    read_required(in, r);
    read_places(in, r);
    read_robot(in, r);
  } catch (const nlohmann::json::exception& e) {
    const nlohmann::ordered_json* value = r.line.contains(in.key()) ? &r.line[in.key()] : nullptr;
    throw_input_error(
        source, line_no, in.key(),
        std::string("bad value") + (value ? " '" + value->dump() + "'" : "") + ": " + e.what());
  }
  const auto& names = outcome_names();
  if (std::find(names.begin(), names.end(), r.outcome) == names.end())
    in.fail("unknown outcome '" + r.outcome + "'");
  if (r.outcome == "goal" && !r.crossing_y)
    throw_input_error(source, line_no, "crossing",
                      "a goal needs the point where the ball crossed the line");
  return r;
}

SampleMoments sample_moments(const std::vector<double>& v) {
  SampleMoments m;
  m.n = static_cast<long long>(v.size());
  if (v.empty()) return m;
  double sum = 0.0;
  for (double x : v) sum += x;
  m.mean = sum / m.n;
  if (m.n < 2) return m;
  double ss = 0.0;
  for (double x : v) ss += (x - m.mean) * (x - m.mean);
  m.sd = std::sqrt(ss / (m.n - 1));
  return m;
}

Interval wilson_interval(double k, long long n) {
  if (n <= 0) return {0.0, 1.0};
  const double z = 1.959963984540054, z2 = z * z;
  const double p = static_cast<double>(k) / n;
  const double denom = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denom;
  const double half = z * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n)) / denom;
  // At k = 0 (k = n) the bound is exactly 0 (1); rounding must not make it 1e-17 off, or a
  // "max: 0" gate would fail on a clean run.
  return {k == 0 ? 0.0 : std::max(0.0, centre - half), k == n ? 1.0 : std::min(1.0, centre + half)};
}

std::vector<ScenarioStats> summarize(const std::vector<EpisodeRecord>& records) {
  std::map<std::string, std::vector<const EpisodeRecord*>> by_scenario;
  for (const EpisodeRecord& r : records) by_scenario[r.scenario].push_back(&r);
  std::vector<ScenarioStats> out;
  for (auto& [name, list] : by_scenario) {
    // In index order, not file order: sums of floating-point numbers depend on their order,
    // and a batch with several jobs writes its lines in the order the episodes end.
    std::stable_sort(list.begin(), list.end(), [](const EpisodeRecord* a, const EpisodeRecord* b) {
      return a->index < b->index;
    });
    ScenarioStats s;
    s.scenario = name;
    s.episodes = static_cast<long long>(list.size());
    for (const std::string& o : outcome_names()) s.counts[o] = 0;
    std::vector<double> times, speeds, directions;
    long long falls = 0;
    s.profile = list.front()->profile;
    for (const EpisodeRecord* r : list) {
      ++s.counts[r->outcome];
      if (r->time_to_shot_s) {
        times.push_back(*r->time_to_shot_s);
        speeds.push_back(r->shot_speed_mps);
      }
      if (r->kick_direction_error_deg) directions.push_back(*r->kick_direction_error_deg);
      falls += r->falls;
      if (r->profile != s.profile) s.profile = "mixed";
    }
    // A spread needs two values.
    const SampleMoments dir = sample_moments(directions), speed = sample_moments(speeds);
    if (dir.n >= 2) s.kick_direction_sd_deg = dir.sd;
    if (speed.n >= 2 && speed.mean > 0) s.shot_speed_rel_sd = speed.sd / speed.mean;
    s.falls_per_episode = static_cast<double>(falls) / s.episodes;
    for (const std::string& o : outcome_names())
      s.intervals[o] = wilson_interval(s.counts[o], s.episodes);
    if (!times.empty()) {
      std::sort(times.begin(), times.end());
      const size_t m = times.size() / 2;
      s.median_time_to_shot_s = times.size() % 2 ? times[m] : 0.5 * (times[m - 1] + times[m]);
      s.mean_shot_speed_mps = speed.mean;
    }
    out.push_back(s);
  }
  return out;
}

void check_complete(const std::vector<EpisodeRecord>& records, bool allow_gaps) {
  std::map<std::string, std::set<long long>> seen;
  for (const EpisodeRecord& r : records) {
    if (!seen[r.scenario].insert(r.index).second)
      throw InputError("duplicate episode: scenario '" + r.scenario + "' index " +
                       std::to_string(r.index) + " appears twice");
  }
  for (const auto& [name, indices] : seen) {
    if (allow_gaps) break;
    const long long max = *indices.rbegin();
    if (static_cast<long long>(indices.size()) != max + 1) {
      std::string missing;
      int listed = 0;
      for (long long i = 0; i <= max && listed < 10; ++i)
        if (!indices.count(i)) missing += (listed++ ? ", " : "") + std::to_string(i);
      throw InputError("gap in episodes of scenario '" + name + "': missing index " + missing +
                       (listed == 10 ? ", ..." : "") + " (a shard not merged?)");
    }
  }
}

namespace {

bool is_rate_metric(const std::string& metric) {
  return metric.size() > 5 && metric.substr(metric.size() - 5) == "_rate";
}

bool known_metric(const std::string& metric) {
  if (is_rate_metric(metric)) {
    const auto& names = outcome_names();
    return std::find(names.begin(), names.end(), metric.substr(0, metric.size() - 5)) !=
           names.end();
  }
  return metric == "median_time_to_shot_s" || metric == "mean_shot_speed_mps" ||
         metric == "kick_direction_sd_deg" || metric == "shot_speed_rel_sd" ||
         metric == "falls_per_episode" || metric == "episodes";
}

// Appends to FAILURES when METRIC of S lies outside [LO, HI]; a rate by its whole interval.
void check_bound(const ScenarioStats& s, const std::string& metric, double lo, double hi,
                 std::vector<std::string>& failures) {
  const std::string where = s.scenario + " " + metric;
  char buf[256];
  if (is_rate_metric(metric)) {
    const std::string outcome = metric.substr(0, metric.size() - 5);
    const Interval ci = s.intervals.at(outcome);
    const double rate = static_cast<double>(s.counts.at(outcome)) / s.episodes;
    if (ci.hi < lo) {
      std::snprintf(buf, sizeof buf, "%s = %.3f, 95%% interval [%.3f, %.3f] wholly below min %.3f",
                    where.c_str(), rate, ci.lo, ci.hi, lo);
      failures.push_back(buf);
    }
    if (ci.lo > hi) {
      std::snprintf(buf, sizeof buf, "%s = %.3f, 95%% interval [%.3f, %.3f] wholly above max %.3f",
                    where.c_str(), rate, ci.lo, ci.hi, hi);
      failures.push_back(buf);
    }
    return;
  }
  std::optional<double> value;
  if (metric == "median_time_to_shot_s")
    value = s.median_time_to_shot_s;
  else if (metric == "mean_shot_speed_mps")
    value = s.mean_shot_speed_mps;
  else if (metric == "kick_direction_sd_deg")
    value = s.kick_direction_sd_deg;
  else if (metric == "shot_speed_rel_sd")
    value = s.shot_speed_rel_sd;
  else if (metric == "falls_per_episode")
    value = s.falls_per_episode;
  else
    value = static_cast<double>(s.episodes);
  if (!value) {
    failures.push_back(where + ": no value (too few shots)");
  } else if (*value < lo || *value > hi) {
    std::snprintf(buf, sizeof buf, "%s = %g outside [%g, %g]", where.c_str(), *value, lo, hi);
    failures.push_back(buf);
  }
}

// Checks the bounds of SCENARIOS on the stats IN_BLOCK accepts.
template <typename InBlock>
void check_block(const std::vector<ScenarioStats>& stats, YamlMap& scenarios, InBlock in_block,
                 std::vector<std::string>& failures, std::vector<std::string>* not_checked) {
  for (const std::string& name : scenarios.keys()) {
    YamlMap metrics = scenarios.at(name).as_map();
    const auto found = std::find_if(stats.begin(), stats.end(), [&](const ScenarioStats& s) {
      return s.scenario == name && in_block(s);
    });
    for (const std::string& metric : metrics.keys()) {
      YamlMap bound = metrics.at(metric).as_map();
      if (!known_metric(metric)) bound.fail("unknown metric '" + metric + "'");
      // A rate is a fraction: a bound outside 0..1 is a typo, not a bound that never holds.
      const bool is_rate = is_rate_metric(metric);
      const double b_lo = is_rate ? 0.0 : -1e300, b_hi = is_rate ? 1.0 : 1e300;
      // An absent bound is an infinite one.
      const double lo = bound.maybe("min") ? bound.get_double("min", 0, b_lo, b_hi) : -INFINITY;
      const double hi = bound.maybe("max") ? bound.get_double("max", 0, b_lo, b_hi) : INFINITY;
      bound.finish();
      // A scenario without episodes here is not checked, but its bounds are still read.
      if (found != stats.end()) check_bound(*found, metric, lo, hi, failures);
    }
    metrics.finish();
    if (found == stats.end() && not_checked) not_checked->push_back(name);
  }
  scenarios.finish();
}

}  // namespace

std::vector<std::string> check_expectations(const std::vector<ScenarioStats>& stats,
                                            const std::string& expect_file,
                                            std::vector<std::string>* not_checked) {
  const YamlDocument doc = YamlDocument::load(expect_file);
  YamlMap top = doc.root_map();
  std::vector<std::string> failures;
  // The profiles with a block of their own; every other profile's episodes are the
  // top-level block's.
  std::set<std::string> own_block;
  std::optional<YamlMap> profiles;
  if (std::optional<YamlValue> v = top.maybe("profiles")) {
    profiles = v->as_map();
    for (const std::string& p : profiles->keys()) own_block.insert(p);
  }
  // A block none of whose profiles is in STATS is validated but not listed as unchecked.
  const auto listed = [&](const auto& in_block) {
    return std::any_of(stats.begin(), stats.end(), in_block) ? not_checked : nullptr;
  };
  YamlMap top_scenarios = top.at("scenarios").as_map();
  const auto top_block = [&](const ScenarioStats& s) { return own_block.count(s.profile) == 0; };
  check_block(stats, top_scenarios, top_block, failures, listed(top_block));
  if (profiles) {
    for (const std::string& p : profiles->keys()) {
      YamlMap block = profiles->at(p).as_map();
      YamlMap scenarios = block.at("scenarios").as_map();
      const auto in_block = [&](const ScenarioStats& s) { return s.profile == p; };
      check_block(stats, scenarios, in_block, failures, listed(in_block));
      block.finish();
    }
    profiles->finish();
  }
  top.finish();
  return failures;
}

nlohmann::ordered_json stats_to_json(const std::vector<ScenarioStats>& stats) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  j["interval"] = "Wilson score, 95%";
  j["scenarios"] = nlohmann::ordered_json::array();
  for (const ScenarioStats& s : stats) {
    nlohmann::ordered_json e;
    e["scenario"] = s.scenario;
    e["episodes"] = s.episodes;
    for (const std::string& o : outcome_names()) {
      const double rate = s.episodes ? static_cast<double>(s.counts.at(o)) / s.episodes : 0.0;
      e[o] = {{"count", s.counts.at(o)},
              {"rate", rate},
              {"ci95", {s.intervals.at(o).lo, s.intervals.at(o).hi}}};
    }
    e["median_time_to_shot_s"] = s.median_time_to_shot_s
                                     ? nlohmann::ordered_json(*s.median_time_to_shot_s)
                                     : nlohmann::ordered_json(nullptr);
    e["mean_shot_speed_mps"] = s.mean_shot_speed_mps
                                   ? nlohmann::ordered_json(*s.mean_shot_speed_mps)
                                   : nlohmann::ordered_json(nullptr);
    const auto or_null = [](const std::optional<double>& v) {
      return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
    };
    e["profile"] = s.profile;
    e["kick_direction_sd_deg"] = or_null(s.kick_direction_sd_deg);
    e["shot_speed_rel_sd"] = or_null(s.shot_speed_rel_sd);
    e["falls_per_episode"] = s.falls_per_episode;
    j["scenarios"].push_back(e);
  }
  return j;
}

std::string stats_to_csv(const std::vector<ScenarioStats>& stats) {
  // RFC 4180: a field with a comma, quote or line break goes in quotes, quotes doubled.
  const auto field = [](const std::string& f) {
    if (f.find_first_of(",\"\n\r") == std::string::npos) return f;
    std::string q = "\"";
    for (char c : f) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  std::ostringstream out;
  out << "scenario,episodes";
  for (const std::string& o : outcome_names()) out << "," << o << "," << o << "_lo," << o << "_hi";
  out << ",median_time_to_shot_s,mean_shot_speed_mps,profile,kick_direction_sd_deg,"
         "shot_speed_rel_sd,falls_per_episode\n";
  for (const ScenarioStats& s : stats) {
    out << field(s.scenario) << "," << s.episodes;
    for (const std::string& o : outcome_names())
      out << "," << s.counts.at(o) << "," << s.intervals.at(o).lo << "," << s.intervals.at(o).hi;
    out << ",";
    if (s.median_time_to_shot_s) out << *s.median_time_to_shot_s;
    out << ",";
    if (s.mean_shot_speed_mps) out << *s.mean_shot_speed_mps;
    out << "," << field(s.profile) << ",";
    if (s.kick_direction_sd_deg) out << *s.kick_direction_sd_deg;
    out << ",";
    if (s.shot_speed_rel_sd) out << *s.shot_speed_rel_sd;
    out << "," << s.falls_per_episode << "\n";
  }
  return out.str();
}

std::string stats_to_table(const std::vector<ScenarioStats>& stats) {
  std::ostringstream out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-22s %5s  %-17s %-17s %-17s %-17s %-17s %7s %6s %6s %5s %5s\n",
                "scenario", "n", "goal", "save", "miss", "out", "timeout", "t_shot", "v_shot",
                "dir_sd", "v_rsd", "falls");
  out << buf;
  for (const ScenarioStats& s : stats) {
    std::snprintf(buf, sizeof buf, "%-22s %5lld ", s.scenario.c_str(), s.episodes);
    out << buf;
    for (const char* o : {"goal", "save", "miss", "out", "timeout"}) {
      const double rate = s.episodes ? static_cast<double>(s.counts.at(o)) / s.episodes : 0.0;
      std::snprintf(buf, sizeof buf, " %3.0f%% [%3.0f,%3.0f]   ", 100 * rate,
                    100 * s.intervals.at(o).lo, 100 * s.intervals.at(o).hi);
      out << buf;
    }
    // No shot at all: no median and no mean, shown as '-'.
    if (s.median_time_to_shot_s)
      std::snprintf(buf, sizeof buf, "%6.1fs %5.2f", *s.median_time_to_shot_s,
                    *s.mean_shot_speed_mps);
    else
      std::snprintf(buf, sizeof buf, "%7s %5s", "-", "-");
    out << buf;
    // The realised kick: direction sd (deg) and relative speed sd; falls per episode.
    if (s.kick_direction_sd_deg)
      std::snprintf(buf, sizeof buf, " %6.2f", *s.kick_direction_sd_deg);
    else
      std::snprintf(buf, sizeof buf, " %6s", "-");
    out << buf;
    if (s.shot_speed_rel_sd)
      std::snprintf(buf, sizeof buf, " %5.3f", *s.shot_speed_rel_sd);
    else
      std::snprintf(buf, sizeof buf, " %5s", "-");
    out << buf;
    std::snprintf(buf, sizeof buf, " %5.2f\n", s.falls_per_episode);
    out << buf;
    if (s.counts.at("error")) out << "  (" << s.counts.at("error") << " episodes ended in error)\n";
  }
  out << "rates with Wilson 95% intervals; t_shot = median time to shot, v_shot = mean shot "
         "speed (m/s), dir_sd = sd of the kick's direction error (deg), v_rsd = shot speed sd / "
         "mean, falls = per episode\n";
  return out.str();
}

}  // namespace spotkick::sim
