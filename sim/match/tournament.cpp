#include "sim/match/tournament.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

#include "common/error.hpp"
#include "common/rng.hpp"
#include "common/sha256.hpp"
#include "common/version.hpp"
#include "sim/batch/result_files.hpp"
#include "sim/batch/worker_process.hpp"
#include "sim/episode/result_json.hpp"
#include "sim/render/render_egl.hpp"

namespace spotkick::sim {

// ---------------------------------------------------------------------------------------
// The setup

TournamentSetup::TournamentSetup(const std::vector<std::string>& team_files,
                                 const std::string& venue_file, const ScenarioOverrides& overrides,
                                 std::uint64_t seed)
    : venue_file_(venue_file), seed_(seed) {
  if (team_files.size() < 2) throw InputError("need at least two team files");
  venue_ = load_scenario(venue_file, overrides);
  for (const std::string& f : team_files) {
    Team t = load_team(f);
    if (team_index(t.name) >= 0)
      throw InputError(f + ": team name '" + t.name + "' is used twice (also " +
                       teams_[team_index(t.name)].file + ")");
    teams_.push_back(std::move(t));
  }
  // Every trial's model now: a bad combination is an error before any match starts.
  const size_t n = teams_.size();
  models_.resize(n * n);
  for (size_t k = 0; k < n; ++k)
    for (size_t g = 0; g < n; ++g)
      if (k != g)
        models_[k * n + g] = std::make_unique<EpisodeModel>(
            EpisodeModel::from_scenario(trial_scenario(venue_, teams_[k], teams_[g]), venue_file_));
  // Hashed once: every match line carries its pairing's provenance.
  provenances_.resize(n * n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j)
      if (i != j) provenances_[i * n + j] = compute_provenance(i, j);
}

int TournamentSetup::team_index(const std::string& name) const {
  for (size_t i = 0; i < teams_.size(); ++i)
    if (teams_[i].name == name) return static_cast<int>(i);
  return -1;
}

const EpisodeModel& TournamentSetup::model(size_t kicking, size_t keeping) const {
  return *models_.at(kicking * teams_.size() + keeping);
}

Provenance TournamentSetup::provenance(size_t i, size_t j) const {
  return provenances_.at(i * teams_.size() + j);
}

Provenance TournamentSetup::compute_provenance(size_t i, size_t j) const {
  const Provenance trial = provenance_of(model(i, j), seed_);
  Provenance p = trial;
  // The kicker's files are the teams' (in their digests); the venue's and the body's stay.
  p.inputs = {{"scenario", sha256_file(venue_file_)},
              {"team " + teams_[i].name, team_digest(teams_[i])},
              {"team " + teams_[j].name, team_digest(teams_[j])}};
  for (const auto& [role, sha] : trial.inputs)
    if (role == "urdf" || role == "motions") p.inputs.push_back({role, sha});
  return p;
}

nlohmann::ordered_json TournamentSetup::run_trial(size_t kicking, size_t keeping,
                                                  std::uint64_t seed, EglContext& context) const {
  try {
    return result_to_json(run_episode(model(kicking, keeping), seed, context));
  } catch (const std::exception& e) {
    // One bad trial never aborts the tournament: it is recorded with its reason.
    nlohmann::ordered_json line;
    line["scenario"] = venue_.name;
    line["seed"] = seed;
    line["outcome"] = "error";
    line["error"] = e.what();
    return line;
  }
}

std::uint64_t match_seed(std::uint64_t seed, const std::string& a, const std::string& b,
                         long long m) {
  return mix64(mix64(seed) ^ fnv1a64(a) ^ mix64(fnv1a64(b) + 1) ^
               mix64(0x3a7c40000ULL + static_cast<std::uint64_t>(m)));
}

// ---------------------------------------------------------------------------------------
// Reading matches.jsonl

namespace {

struct MatchLine {
  std::string a, b;
  long long match = 0;
  nlohmann::ordered_json json;
  Provenance provenance;
  int line_no = 0;
  std::string file;
};

std::vector<MatchLine> parse_match_lines(const std::string& file) {
  std::vector<MatchLine> out;
  std::istringstream lines(read_whole_lines(file));
  std::string text;
  int n = 0;
  while (std::getline(lines, text)) {
    ++n;
    if (text.empty()) continue;
    MatchLine m;
    m.file = file;
    m.line_no = n;
    try {
      m.json = nlohmann::ordered_json::parse(text);
      m.a = m.json.at("teams").at(0).get<std::string>();
      m.b = m.json.at("teams").at(1).get<std::string>();
      m.match = m.json.at("match").get<long long>();
      m.json.at("winner");
    } catch (const std::exception& e) {
      throw_input_error(file, n, "teams", std::string("not a match line: ") + e.what());
    }
    m.provenance = provenance_from_line(m.json, file, n);
    out.push_back(std::move(m));
  }
  return out;
}

MatchOutcome outcome_of(const MatchLine& m) {
  MatchOutcome o{m.a, m.b, 0.5};
  const nlohmann::ordered_json& w = m.json.at("winner");
  if (w.is_string()) o.a_score = w.get<std::string>() == m.a ? 1.0 : 0.0;
  return o;
}

}  // namespace

std::vector<MatchOutcome> read_matches(const std::vector<std::string>& files, std::uint64_t& seed) {
  std::vector<MatchLine> all;
  for (const std::string& f : files) {
    if (!std::ifstream(f)) throw InputError(f + ": cannot read");
    for (MatchLine& m : parse_match_lines(f)) all.push_back(std::move(m));
  }
  if (all.empty())
    throw InputError(files.empty() ? "no matches files given" : files[0] + ": no matches");
  std::map<std::tuple<std::string, std::string, long long>, const MatchLine*> seen;
  std::map<std::pair<std::string, std::string>, const MatchLine*> pairing_first;
  for (const MatchLine& m : all) {
    const auto at = [&](const std::string& what) {
      throw_input_error(m.file, m.line_no, "provenance", what);
    };
    const std::vector<std::string> code =
        provenance_differences(m.provenance, all[0].provenance, false);
    if (!code.empty())
      at("match " + std::to_string(m.match) + " of " + m.a + " v " + m.b +
         " belongs to another tournament than " + all[0].file + " line " +
         std::to_string(all[0].line_no) + ": " + join(code));
    const auto [first, fresh] = pairing_first.insert({{m.a, m.b}, &m});
    if (!fresh) {
      const std::vector<std::string> d =
          provenance_differences(m.provenance, first->second->provenance);
      if (!d.empty())
        at("match " + std::to_string(m.match) + " of " + m.a + " v " + m.b +
           " was played with other inputs than line " + std::to_string(first->second->line_no) +
           " of " + first->second->file + ": " + join(d));
    }
    const auto [dup, added] = seen.insert({{m.a, m.b, m.match}, &m});
    if (!added)
      throw_input_error(m.file, m.line_no, "match",
                        "match " + std::to_string(m.match) + " of " + m.a + " v " + m.b +
                            " is also line " + std::to_string(dup->second->line_no) + " of " +
                            dup->second->file);
  }
  seed = all[0].provenance.batch_seed;
  std::vector<MatchOutcome> out;
  // In a fixed order (pairing, match), so the standings do not depend on file order.
  for (const auto& [key, m] : seen) out.push_back(outcome_of(*m));
  return out;
}

void write_standings(const Standings& s, const std::string& dir, const std::string& title) {
  write_file(dir + "/standings.json", standings_to_json(s).dump(2) + "\n");
  write_file(dir + "/standings.csv", teams_to_csv(s));
  write_file(dir + "/pairings.csv", pairings_to_csv(s));
  write_win_matrix(s, dir + "/win_matrix.png", title);
}

// ---------------------------------------------------------------------------------------
// Playing

namespace {

// One match of this shard: its pairing (team indices), its number and its state.
struct Slot {
  size_t i, j;
  long long m;
  MatchState state;
  bool busy = false;  // a trial is in flight
};

nlohmann::ordered_json match_line(const Slot& s, const Provenance& p) {
  nlohmann::ordered_json line;
  line["match"] = s.m;
  const nlohmann::ordered_json match = match_to_json(s.state);  // items() needs it alive
  for (const auto& [key, value] : match.items()) line[key] = value;
  line["provenance"] = provenance_to_json(p);
  return line;
}

struct Scheduler {
  Scheduler(const TournamentOptions& o, const TournamentSetup& su, std::vector<Slot>& sl,
            int out_fd, std::string file)
      : opt(o), setup(su), slots(sl), fd(out_fd), jsonl(std::move(file)) {}
  const TournamentOptions& opt;
  const TournamentSetup& setup;
  std::vector<Slot>& slots;
  int fd;
  std::string jsonl;
  std::mutex mutex;
  std::condition_variable changed;
  long long open_matches = 0, trials = 0, errors = 0, played = 0;
  std::vector<std::string> failures;
  std::string write_error;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();

  struct Task {
    size_t slot, kicking, keeping;
    std::uint64_t seed;
  };

  // The next trial of the first match that has none in flight; false when all are decided
  // (or a worker failed).
  bool take(Task& task) {
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      if (open_matches == 0 || !failures.empty()) return false;
      for (size_t k = 0; k < slots.size(); ++k) {
        Slot& s = slots[k];
        if (s.busy || s.state.decided()) continue;
        s.busy = true;
        const bool first_kicks = s.state.next_kicking_team() == 0;
        task = {k, first_kicks ? s.i : s.j, first_kicks ? s.j : s.i, s.state.next_seed()};
        return true;
      }
      changed.wait(lock);
    }
  }

  void done(const Task& task, nlohmann::ordered_json episode) {
    std::lock_guard<std::mutex> lock(mutex);
    Slot& s = slots[task.slot];
    ++trials;
    if (episode.value("outcome", "") == "error") ++errors;
    s.state.record(std::move(episode));
    s.busy = false;
    if (s.state.decided()) {
      --open_matches;
      ++played;
      const std::string text = match_line(s, setup.provenance(s.i, s.j)).dump() + "\n";
      if (::write(fd, text.data(), text.size()) != static_cast<ssize_t>(text.size()))
        write_error = jsonl + ": write failed: " + std::strerror(errno);
      if (opt.progress) {
        const double t =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const long long total = played + open_matches;
        std::fprintf(stderr, "tournament: %lld/%lld matches, %s %d-%d %s, eta %.0f s\n", played,
                     total, s.state.teams()[0].c_str(), s.state.rules().score()[0],
                     s.state.rules().score()[1], s.state.teams()[1].c_str(),
                     t / played * static_cast<double>(open_matches));
      }
    }
    changed.notify_all();
  }

  void fail(const std::string& why) {
    std::lock_guard<std::mutex> lock(mutex);
    failures.push_back(why);
    changed.notify_all();
  }

  void work_in_thread(int id) {
    std::unique_ptr<EglContext> context;
    try {
      context = EglContext::create();
    } catch (const RenderError& e) {
      return fail("worker " + std::to_string(id) +
                  " could not create its EGL context: " + e.what());
    }
    for (Task t; take(t);) done(t, setup.run_trial(t.kicking, t.keeping, t.seed, *context));
  }

  void work_in_process(int id) {
    try {
      WorkerProcess worker(opt.worker_command, id);
      const std::string failure = worker.handshake();
      if (!failure.empty()) return fail("worker " + std::to_string(id) + " " + failure);
      for (Task t; take(t);) {
        const std::optional<std::string> line =
            worker.run_task(std::to_string(t.kicking) + " " + std::to_string(t.keeping) + " " +
                            std::to_string(t.seed));
        if (!line) return fail("worker " + std::to_string(id) + " ended during a trial");
        nlohmann::ordered_json episode;
        try {
          episode = nlohmann::ordered_json::parse(*line);
        } catch (const std::exception& e) {
          return fail("worker " + std::to_string(id) +
                      " answered a line that is not a result: " + e.what());
        }
        done(t, std::move(episode));
      }
    } catch (const RenderError& e) {
      fail("worker " + std::to_string(id) + ": " + e.what());
    }
  }
};

}  // namespace

std::vector<ScheduledMatch> schedule_matches(size_t teams, long long matches, int shard_index,
                                             int shard_count) {
  std::vector<ScheduledMatch> out;
  long long g = 0;
  for (size_t i = 0; i < teams; ++i)
    for (size_t j = i + 1; j < teams; ++j)
      for (long long m = 0; m < matches; ++m, ++g)
        if (g % shard_count == shard_index) out.push_back({i, j, m, static_cast<int>(m % 2)});
  return out;
}

namespace {

void check_options(const TournamentOptions& opt) {
  if (opt.shard_count < 1 || opt.shard_index < 0 || opt.shard_index >= opt.shard_count)
    throw InputError("--shard: need 0 <= K < N, got " + std::to_string(opt.shard_index) + "/" +
                     std::to_string(opt.shard_count));
  if (opt.matches < 1 || opt.matches > kMaxMatches)
    throw InputError("--matches " + std::to_string(opt.matches) + ": need 1 .. " +
                     std::to_string(kMaxMatches) + " per pairing");
  if (opt.jobs < 1) throw InputError("--jobs must be at least 1");
}

}  // namespace

TournamentReport run_tournament(const TournamentOptions& opt) {
  check_options(opt);
  const TournamentSetup setup(opt.team_files, opt.venue_file, opt.overrides, opt.seed);
  const std::vector<Team>& teams = setup.teams();
  make_output_dir(opt.out_dir);
  const std::string jsonl = opt.out_dir + "/matches.jsonl";

  // Resume: what is there must be this tournament's.
  std::set<std::tuple<size_t, size_t, long long>> done;
  std::vector<MatchLine> existing = parse_match_lines(jsonl);
  for (const MatchLine& m : existing) {
    const int i = setup.team_index(m.a), j = setup.team_index(m.b);
    if (i < 0 || j < 0 || i >= j)
      throw_input_error(jsonl, m.line_no, "teams",
                        "match of " + m.a + " v " + m.b +
                            " is not a pairing of this tournament's teams (in this order). Use "
                            "another --out");
    const std::vector<std::string> d = provenance_differences(m.provenance, setup.provenance(i, j));
    if (!d.empty())
      throw_input_error(jsonl, m.line_no, "provenance",
                        "match " + std::to_string(m.match) + " of " + m.a + " v " + m.b +
                            " belongs to another tournament: " + join(d) +
                            ". Use another --out, or rerun with the same inputs");
    done.insert({static_cast<size_t>(i), static_cast<size_t>(j), m.match});
  }

  std::vector<Slot> slots;
  TournamentReport report;
  for (const ScheduledMatch& s :
       schedule_matches(teams.size(), opt.matches, opt.shard_index, opt.shard_count)) {
    if (done.count({s.i, s.j, s.m})) {
      ++report.skipped;
      continue;
    }
    const std::string &a = teams[s.i].name, &b = teams[s.j].name;
    slots.push_back(
        {s.i, s.j, s.m, MatchState({a, b}, match_seed(opt.seed, a, b, s.m), s.first), false});
  }

  const int fd = ::open(jsonl.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(jsonl + ": cannot open for writing: " + std::strerror(errno));
  Scheduler sched(opt, setup, slots, fd, jsonl);
  sched.open_matches = static_cast<long long>(slots.size());
  {
    const int n =
        static_cast<int>(std::max<long long>(1, std::min<long long>(opt.jobs, sched.open_matches)));
    const bool processes = n > 1 && !opt.worker_command.empty();
    std::vector<std::thread> threads;
    for (int k = 0; k < n && sched.open_matches > 0; ++k)
      threads.emplace_back([&sched, k, processes] {
        processes ? sched.work_in_process(k) : sched.work_in_thread(k);
      });
    for (std::thread& t : threads) t.join();
  }
  ::close(fd);
  if (!sched.write_error.empty()) throw InputError(sched.write_error);
  report.played = sched.played;
  report.trials = sched.trials;
  report.errors = sched.errors;

  // The file in pairing order (byte-identical for any job count), then the standings.
  std::vector<MatchLine> lines = parse_match_lines(jsonl);
  std::sort(lines.begin(), lines.end(), [&](const MatchLine& x, const MatchLine& y) {
    return std::make_tuple(setup.team_index(x.a), setup.team_index(x.b), x.match) <
           std::make_tuple(setup.team_index(y.a), setup.team_index(y.b), y.match);
  });
  std::string sorted;
  for (const MatchLine& m : lines) sorted += m.json.dump() + "\n";
  replace_file(jsonl, sorted);
  if (!lines.empty()) {
    std::uint64_t seed = 0;
    const std::vector<MatchOutcome> outcomes = read_matches({jsonl}, seed);  // sets seed
    report.standings = compute_standings(outcomes, seed);
    write_standings(report.standings, opt.out_dir,
                    "spotkick tournament: " + std::to_string(lines.size()) + " matches");
  }
  for (const std::string& e : sched.failures) std::cerr << "tournament: " << e << "\n";
  if (report.played < static_cast<long long>(slots.size()))
    throw RenderError(join(sched.failures) + "; " + std::to_string(report.played) + " of " +
                      std::to_string(slots.size()) +
                      " matches finished (standings written), rerun the same command to finish");
  return report;
}

int serve_tournament_worker(const TournamentOptions& opt, int worker_id) {
  const auto say = [](const std::string& text) {
    const std::string line = text + "\n";
    return ::write(STDOUT_FILENO, line.data(), line.size()) == static_cast<ssize_t>(line.size());
  };
  const TournamentSetup setup(opt.team_files, opt.venue_file, opt.overrides, opt.seed);
  std::unique_ptr<EglContext> context;
  try {
    context = EglContext::create();
  } catch (const RenderError& e) {
    say("error could not create its EGL context: " + std::string(e.what()));
    return 2;
  }
  (void)worker_id;
  if (!say("ready")) return 2;
  const size_t n = setup.teams().size();
  std::string task;
  for (int c = std::getchar(); c != EOF; c = std::getchar()) {
    if (c != '\n') {
      task.push_back(static_cast<char>(c));
      continue;
    }
    size_t kicking = 0, keeping = 0;
    unsigned long long seed = 0;
    char extra = 0;
    if (std::sscanf(task.c_str(), "%zu %zu %llu%c", &kicking, &keeping, &seed, &extra) != 3 ||
        kicking >= n || keeping >= n || kicking == keeping)
      throw InputError("tournament worker: bad task line '" + task + "'");
    task.clear();
    if (!say(setup.run_trial(kicking, keeping, seed, *context).dump())) return 2;
  }
  return 0;
}

}  // namespace spotkick::sim
