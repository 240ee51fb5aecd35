#include "sim/analysis/baseline_gate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "common/rng.hpp"

namespace spotkick::sim {

namespace {

// log of n choose k, exact enough for the tail sums below (n up to millions).
double log_choose(long long n, long long k) {
  return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0);
}

double rate(const GateSample& s, const char* outcome) {
  const auto it = s.counts.find(outcome);
  return s.episodes && it != s.counts.end() ? static_cast<double>(it->second) / s.episodes : 0.0;
}

long long count(const GateSample& s, const char* outcome) {
  const auto it = s.counts.find(outcome);
  return it == s.counts.end() ? 0 : it->second;
}

}  // namespace

std::vector<GateSample> gate_samples(const std::vector<EpisodeRecord>& records) {
  std::map<std::string, std::vector<const EpisodeRecord*>> by_scenario;
  for (const EpisodeRecord& r : records) by_scenario[r.scenario].push_back(&r);
  std::vector<GateSample> out;
  for (auto& [name, list] : by_scenario) {
    std::sort(list.begin(), list.end(),
              [](const EpisodeRecord* a, const EpisodeRecord* b) { return a->index < b->index; });
    GateSample s;
    s.scenario = name;
    s.episodes = static_cast<long long>(list.size());
    for (const std::string& o : outcome_names()) s.counts[o] = 0;
    std::vector<double> times, speeds;
    std::uint64_t digest = 0xcbf29ce484222325ULL;
    for (const EpisodeRecord* r : list) {
      ++s.counts[r->outcome];
      if (r->time_to_shot_s) {
        times.push_back(*r->time_to_shot_s);
        speeds.push_back(r->shot_speed_mps);
      }
      const std::string seed = r->line.contains("seed") ? r->line["seed"].dump() : "none";
      digest = fnv1a64(std::to_string(r->index) + ":" + seed + ";", digest);
      // The inputs' digests too (not the code version: the gate exists to compare code).
      if (r->line.contains("provenance") && r->line["provenance"].contains("inputs"))
        digest = fnv1a64(r->line["provenance"]["inputs"].dump(), digest);
    }
    s.time_to_shot_s = sample_moments(times);
    s.shot_speed_mps = sample_moments(speeds);
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(digest));
    s.seeds_digest = hex;
    out.push_back(s);
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// The file: JSON, one object per scenario, so a re-baseline's diff reads scenario by scenario.

namespace {

// Seven significant digits: far finer than any test here resolves, and a re-baseline's diff
// stays readable.
double rounded(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.7g", x);
  return std::strtod(buf, nullptr);
}

nlohmann::ordered_json moments_to_json(const SampleMoments& m) {
  return {{"n", m.n}, {"mean", rounded(m.mean)}, {"sd", rounded(m.sd)}};
}

}  // namespace

nlohmann::ordered_json baseline_to_json(const Baseline& b) {
  nlohmann::ordered_json j;
  j["about"] =
      "Regression baseline of the statistics gate (scripts/stats_gate.sh). Re-baseline with "
      "scripts/stats_gate.sh --rebaseline and review the diff.";
  j["scenarios"] = nlohmann::ordered_json::object();
  for (const GateSample& s : b.scenarios) {
    nlohmann::ordered_json e;
    e["episodes"] = s.episodes;
    e["seeds_digest"] = s.seeds_digest;
    e["counts"] = nlohmann::ordered_json::object();
    for (const std::string& o : outcome_names()) e["counts"][o] = count(s, o.c_str());
    e["time_to_shot_s"] = moments_to_json(s.time_to_shot_s);
    e["shot_speed_mps"] = moments_to_json(s.shot_speed_mps);
    j["scenarios"][s.scenario] = e;
  }
  return j;
}

namespace {

// Strict reader: every key known, every value of its type and range; errors name the path
// of the key and its value.
class BaselineReader {
 public:
  explicit BaselineReader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& msg) const {
    throw InputError(path_ + ": key '" + key + "': " + msg);
  }

  const nlohmann::json& member(const nlohmann::json& obj, const std::string& where,
                               const char* name) const {
    if (!obj.is_object()) fail(where, "expected an object, got '" + obj.dump() + "'");
    if (!obj.contains(name)) fail(where + "." + name, "missing required key");
    return obj[name];
  }

  void only(const nlohmann::json& obj, const std::string& where,
            std::initializer_list<const char*> keys) const {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      const std::string k = it.key();
      if (std::find_if(keys.begin(), keys.end(), [&](const char* n) { return k == n; }) ==
          keys.end())
        fail(where + "." + k, "unknown key");
    }
  }

  double number(const nlohmann::json& v, const std::string& where, double lo) const {
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < lo)
      fail(where, "expected a finite number >= " + std::to_string(lo) + ", got '" + v.dump() + "'");
    return v.get<double>();
  }

  long long integer(const nlohmann::json& v, const std::string& where) const {
    if (!v.is_number_integer() || v.get<long long>() < 0)
      fail(where, "expected a count (integer >= 0), got '" + v.dump() + "'");
    return v.get<long long>();
  }

  SampleMoments read_moments(const nlohmann::json& v, const std::string& where) const {
    only(v, where, {"n", "mean", "sd"});
    SampleMoments m;
    m.n = integer(member(v, where, "n"), where + ".n");
    m.mean = number(member(v, where, "mean"), where + ".mean", -1e300);
    m.sd = number(member(v, where, "sd"), where + ".sd", 0.0);
    return m;
  }

  GateSample read_scenario(const std::string& name, const nlohmann::json& v) const {
    const std::string where = "scenarios." + name;
    only(v, where, {"episodes", "seeds_digest", "counts", "time_to_shot_s", "shot_speed_mps"});
    GateSample s;
    s.scenario = name;
    s.episodes = integer(member(v, where, "episodes"), where + ".episodes");
    const nlohmann::json& digest = member(v, where, "seeds_digest");
    if (!digest.is_string())
      fail(where + ".seeds_digest", "expected a string, got '" + digest.dump() + "'");
    s.seeds_digest = digest.get<std::string>();
    const nlohmann::json& counts = member(v, where, "counts");
    if (!counts.is_object())
      fail(where + ".counts", "expected an object, got '" + counts.dump() + "'");
    long long total = 0;
    for (const auto& [o, c] : counts.items()) {
      const auto& names = outcome_names();
      if (std::find(names.begin(), names.end(), o) == names.end())
        fail(where + ".counts." + o, "unknown outcome");
      s.counts[o] = integer(c, where + ".counts." + o);
      total += s.counts[o];
    }
    if (total != s.episodes)
      fail(where + ".counts", "counts add up to " + std::to_string(total) + ", not episodes " +
                                  std::to_string(s.episodes));
    s.time_to_shot_s = read_moments(member(v, where, "time_to_shot_s"), where + ".time_to_shot_s");
    s.shot_speed_mps = read_moments(member(v, where, "shot_speed_mps"), where + ".shot_speed_mps");
    return s;
  }

 private:
  std::string path_;
};

}  // namespace

Baseline load_baseline(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the baseline file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not JSON: " + e.what());
  }
  const BaselineReader reader(path);
  reader.only(j, "", {"about", "scenarios"});
  const nlohmann::json& scenarios = reader.member(j, "", "scenarios");
  if (!scenarios.is_object()) reader.fail("scenarios", "expected an object");
  Baseline b;
  for (const auto& [name, v] : scenarios.items())
    b.scenarios.push_back(reader.read_scenario(name, v));
  return b;
}

// ---------------------------------------------------------------------------------------
// The tests.

FisherTails fisher_tails(long long k1, long long n1, long long k2, long long n2) {
  // Under equal rates with the margins fixed, k2 ~ Hypergeometric(N = n1 + n2, K = k1 + k2,
  // draws n2): P(k) = C(K, k) C(N - K, n2 - k) / C(N, n2).
  const long long N = n1 + n2, K = k1 + k2;
  const long long lo = std::max(0LL, n2 - (N - K)), hi = std::min(K, n2);
  const double log_total = log_choose(N, n2);
  FisherTails t{0.0, 0.0};
  for (long long k = lo; k <= hi; ++k) {
    const double p = std::exp(log_choose(K, k) + log_choose(N - K, n2 - k) - log_total);
    if (k <= k2) t.low += p;
    if (k >= k2) t.high += p;
  }
  t.low = std::min(1.0, t.low);
  t.high = std::min(1.0, t.high);
  return t;
}

double binomial_cdf(long long k, long long n, double p) {
  if (k < 0) return 0.0;
  if (k >= n) return 1.0;
  if (p <= 0.0) return 1.0;
  if (p >= 1.0) return 0.0;
  double sum = 0.0;
  for (long long i = 0; i <= k; ++i)
    sum += std::exp(log_choose(n, i) + i * std::log(p) + (n - i) * std::log1p(-p));
  return std::min(1.0, sum);
}

double detectable_rate_below(long long k1, long long n1, long long n2, double alpha, double power) {
  // The largest count of N2 that the two-sided test (alpha / 2 per tail) calls a drop.
  long long k_star = -1;
  for (long long k = 0; k <= n2; ++k) {
    if (fisher_tails(k1, n1, k, n2).low <= alpha / 2)
      k_star = k;
    else
      break;  // the low tail grows with k
  }
  if (k_star < 0) return -1.0;
  // P(drop detected | true rate p) = P(Bin(n2, p) <= k_star) falls as p rises: bisect.
  double lo = 0.0, hi = static_cast<double>(k1) / n1;
  if (binomial_cdf(k_star, n2, hi) >= power) return hi;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (binomial_cdf(k_star, n2, mid) >= power ? lo : hi) = mid;
  }
  return lo;
}

double normal_quantile(double p) {
  // Bisection on the CDF 0.5 erfc(-x / sqrt 2): 80 halvings of [-40, 40] reach 1e-22.
  double lo = -40.0, hi = 40.0;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double detectable_shift(const SampleMoments& base, long long n2, double alpha, double power) {
  if (base.n < 2 || n2 < 2) return -1.0;
  const double se = base.sd * std::sqrt(1.0 / base.n + 1.0 / n2);
  return (normal_quantile(1.0 - alpha / 2) + normal_quantile(power)) * se;
}

double welch_p_value(const SampleMoments& a, const SampleMoments& b) {
  if (a.n < 1 || b.n < 1) return 1.0;
  const double var = (a.n > 1 ? a.sd * a.sd / a.n : 0.0) + (b.n > 1 ? b.sd * b.sd / b.n : 0.0);
  const double diff = std::abs(a.mean - b.mean);
  if (var <= 0.0) return diff <= 1e-9 ? 1.0 : 0.0;
  return std::erfc(diff / std::sqrt(var) / std::sqrt(2.0));
}

namespace {

// One scenario's row: goal rate (Fisher exact), means (Welch) and what each test can detect.
GateRow compare_scenario(const GateSample& s, const GateSample& b, const GateReport& report,
                         const GateLevels& levels) {
  GateRow row;
  row.scenario = s.scenario;
  row.episodes = s.episodes;
  row.baseline_episodes = b.episodes;
  row.goal_rate = rate(s, "goal");
  row.baseline_goal_rate = rate(b, "goal");
  const FisherTails tails =
      fisher_tails(count(b, "goal"), b.episodes, count(s, "goal"), s.episodes);
  row.goal_p = std::min(1.0, 2.0 * std::min(tails.low, tails.high));
  const double detectable = detectable_rate_below(count(b, "goal"), b.episodes, s.episodes,
                                                  report.rate_level, levels.power);
  row.detectable_drop = detectable < 0 ? -1.0 : row.baseline_goal_rate - detectable;
  row.speed = s.shot_speed_mps;
  row.baseline_speed = b.shot_speed_mps;
  row.time = s.time_to_shot_s;
  row.baseline_time = b.time_to_shot_s;
  row.speed_shift =
      detectable_shift(b.shot_speed_mps, s.shot_speed_mps.n, report.mean_level, levels.power);
  row.time_shift =
      detectable_shift(b.time_to_shot_s, s.time_to_shot_s.n, report.mean_level, levels.power);
  row.speed_p = welch_p_value(row.speed, row.baseline_speed);
  row.time_p = welch_p_value(row.time, row.baseline_time);
  return row;
}

// The failures ROW shows at the report's levels, one message each.
void add_failures(const GateRow& row, GateReport& report) {
  char buf[320];
  const char* name = row.scenario.c_str();
  if (row.goal_p <= report.rate_level) {
    std::snprintf(
        buf, sizeof buf,
        "%s goal rate %.3f differs from the baseline's %.3f (Fisher exact p = %.2g <= %.2g)", name,
        row.goal_rate, row.baseline_goal_rate, row.goal_p, report.rate_level);
    report.failures.push_back(buf);
  }
  if (row.speed_p <= report.mean_level) {
    std::snprintf(buf, sizeof buf,
                  "%s mean shot speed %.3f m/s differs from the baseline's %.3f (sd %.3f / %.3f, "
                  "Welch p = %.2g <= %.2g)",
                  name, row.speed.mean, row.baseline_speed.mean, row.speed.sd,
                  row.baseline_speed.sd, row.speed_p, report.mean_level);
    report.failures.push_back(buf);
  }
  if (row.time_p <= report.mean_level) {
    std::snprintf(buf, sizeof buf,
                  "%s mean time to shot %.2f s differs from the baseline's %.2f (sd %.2f / %.2f, "
                  "Welch p = %.2g <= %.2g)",
                  name, row.time.mean, row.baseline_time.mean, row.time.sd, row.baseline_time.sd,
                  row.time_p, report.mean_level);
    report.failures.push_back(buf);
  }
}

}  // namespace

GateReport compare_with_baseline(const std::vector<GateSample>& run, const Baseline& baseline,
                                 const GateLevels& levels) {
  GateReport report;
  const double m = std::max<size_t>(1, run.size());
  report.rate_level = levels.alpha_rates / m;
  report.mean_level = levels.alpha_means / (2.0 * m);
  for (const GateSample& base : baseline.scenarios)
    if (std::none_of(run.begin(), run.end(),
                     [&](const GateSample& s) { return s.scenario == base.scenario; }))
      report.not_checked.push_back(base.scenario);
  for (const GateSample& s : run) {
    const auto base_it =
        std::find_if(baseline.scenarios.begin(), baseline.scenarios.end(),
                     [&](const GateSample& b) { return b.scenario == s.scenario; });
    if (base_it == baseline.scenarios.end()) {
      report.failures.push_back(s.scenario + ": no baseline for this scenario (re-baseline)");
      continue;
    }
    const GateSample& b = *base_it;
    if (b.episodes != s.episodes || b.seeds_digest != s.seeds_digest) {
      char buf[320];
      std::snprintf(buf, sizeof buf,
                    "%s: the baseline holds other episodes (%lld episodes, seeds %s; this run "
                    "%lld, seeds %s): a stale baseline or another seed, re-baseline",
                    s.scenario.c_str(), b.episodes, b.seeds_digest.c_str(), s.episodes,
                    s.seeds_digest.c_str());
      report.failures.push_back(buf);
      continue;
    }
    report.rows.push_back(compare_scenario(s, b, report, levels));
    add_failures(report.rows.back(), report);
  }
  return report;
}

std::string gate_report_table(const GateReport& report) {
  std::ostringstream out;
  char buf[320];
  std::snprintf(buf, sizeof buf, "%-22s %5s %6s %6s %7s %8s  %-22s %-22s\n", "scenario", "n",
                "goal", "base", "p", "detects", "v_shot now/base (+-)", "t_shot now/base (+-)");
  out << buf;
  for (const GateRow& r : report.rows) {
    char drop[32];
    if (r.detectable_drop < 0)
      std::snprintf(drop, sizeof drop, "none");
    else
      std::snprintf(drop, sizeof drop, "-%.0f pts", 100 * r.detectable_drop);
    std::snprintf(
        buf, sizeof buf,
        "%-22s %5lld %5.0f%% %5.0f%% %7.2g %8s  %5.3f/%5.3f (%5.3f)  %5.2f/%5.2f (%4.2f)\n",
        r.scenario.c_str(), r.episodes, 100 * r.goal_rate, 100 * r.baseline_goal_rate, r.goal_p,
        drop, r.speed.mean, r.baseline_speed.mean, r.speed_shift, r.time.mean, r.baseline_time.mean,
        r.time_shift);
    out << buf;
  }
  std::snprintf(buf, sizeof buf,
                "goal rate: two-sided Fisher exact test at %.2g per scenario; 'detects' = the "
                "smallest goal-rate drop caught with 95%% power; means (m/s, s): Welch z test at "
                "%.2g, (+-) = the shift caught with 95%% power\n",
                report.rate_level, report.mean_level);
  out << buf;
  for (const std::string& n : report.not_checked)
    out << "not checked (not in this run): " << n << "\n";
  return out.str();
}

}  // namespace spotkick::sim
