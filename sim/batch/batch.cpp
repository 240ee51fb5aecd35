#include "sim/batch/batch.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "common/error.hpp"
#include "common/rng.hpp"
#include "sim/analysis/shot_map.hpp"
#include "sim/analysis/stats.hpp"
#include "sim/batch/provenance.hpp"
#include "sim/batch/result_files.hpp"
#include "sim/batch/worker_process.hpp"
#include "sim/episode/episode.hpp"
#include "sim/episode/result_json.hpp"

namespace spotkick::sim {

namespace {

struct Task {
  size_t scenario;  // index into the models
  long long index;
};

// Reads the lines already in PATH, cutting a torn last line (a run killed mid-write).
std::vector<EpisodeRecord> read_existing(const std::string& path) {
  std::vector<EpisodeRecord> out;
  const std::string text = read_whole_lines(path);
  std::istringstream lines(text);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    ++n;
    if (!line.empty()) out.push_back(parse_record(line, path, n));
  }
  return out;
}

// Progress on stderr: a redrawn bar on a terminal, else a line every 10%. Hand-written
// because it is 20 lines and no Debian C++ library does exactly this.
class Progress {
 public:
  Progress(long long total, bool bar) : total_(total), bar_(bar), start_(Clock::now()) {}
  void done(const std::string& outcome) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++n_;
    ++counts_[outcome];
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const double eta = n_ ? elapsed / n_ * (total_ - n_) : 0.0;
    std::ostringstream counts;
    for (const auto& [name, c] : counts_) counts << " " << name << " " << c;
    if (bar_) {
      const int width = 30, filled = static_cast<int>(width * n_ / std::max(1LL, total_));
      std::fprintf(stderr, "\r[%s%s] %lld/%lld%s  eta %.0fs   ", std::string(filled, '#').c_str(),
                   std::string(width - filled, '.').c_str(), n_, total_, counts.str().c_str(), eta);
      if (n_ == total_) std::fprintf(stderr, "\n");
    } else if (n_ == total_ || (n_ * 10) / total_ != ((n_ - 1) * 10) / total_) {
      std::fprintf(stderr, "batch: %lld/%lld episodes%s, eta %.0f s\n", n_, total_,
                   counts.str().c_str(), eta);
    }
  }

 private:
  using Clock = std::chrono::steady_clock;
  long long total_, n_ = 0;
  bool bar_;
  Clock::time_point start_;
  std::map<std::string, long long> counts_;
  std::mutex mutex_;
};

}  // namespace

std::uint64_t episode_seed(std::uint64_t seed, const std::string& name, long long index) {
  return mix64(mix64(seed) ^ fnv1a64(name) ^
               mix64(0x5eed0000ULL + static_cast<std::uint64_t>(index)));
}

namespace {

// A whole decimal number from the environment variable NAME, or an error naming it.
long long env_int(const char* name, const char* text) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text, &end, 10);
  if (*text == '\0' || *end != '\0' || errno == ERANGE || v < 0 || v > 1000000000)
    throw InputError(std::string(name) + "='" + text + "': expected a whole number 0 .. 10^9");
  return v;
}

}  // namespace

std::pair<int, int> shard_from_environment(int shards_for_kubernetes) {
  const char* slurm_id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* slurm_n = std::getenv("SLURM_ARRAY_TASK_COUNT");
  const char* k8s = std::getenv("JOB_COMPLETION_INDEX");
  if (shards_for_kubernetes == 0 || shards_for_kubernetes < -1)
    throw InputError("--shards " + std::to_string(shards_for_kubernetes) + ": need at least 1");
  if (slurm_id) {
    if (!slurm_n)
      throw InputError(std::string("SLURM_ARRAY_TASK_ID=") + slurm_id +
                       " without SLURM_ARRAY_TASK_COUNT: cannot tell the shard count");
    // Arrays need not start at 0 (--array=1-10) nor step by 1 (--array=0-20:2).
    const char* min_text = std::getenv("SLURM_ARRAY_TASK_MIN");
    const char* step_text = std::getenv("SLURM_ARRAY_TASK_STEP");
    const long long id = env_int("SLURM_ARRAY_TASK_ID", slurm_id);
    const long long n = env_int("SLURM_ARRAY_TASK_COUNT", slurm_n);
    const long long min = min_text ? env_int("SLURM_ARRAY_TASK_MIN", min_text) : 0;
    const long long step = step_text ? env_int("SLURM_ARRAY_TASK_STEP", step_text) : 1;
    if (n < 1 || step < 1 || id < min || (id - min) % step != 0 || (id - min) / step >= n)
      throw InputError("SLURM_ARRAY_TASK_ID=" + std::to_string(id) + " is not one of the " +
                       std::to_string(n) + " tasks from SLURM_ARRAY_TASK_MIN=" +
                       std::to_string(min) + " in steps of " + std::to_string(step));
    return {static_cast<int>((id - min) / step), static_cast<int>(n)};
  }
  if (k8s) {
    if (shards_for_kubernetes < 0)
      throw InputError(
          std::string("JOB_COMPLETION_INDEX=") + k8s +
          " is set (a Kubernetes indexed Job): give --shards N, the Job's completions");
    const long long k = env_int("JOB_COMPLETION_INDEX", k8s);
    if (k >= shards_for_kubernetes)
      throw InputError("JOB_COMPLETION_INDEX=" + std::to_string(k) + " is not below --shards " +
                       std::to_string(shards_for_kubernetes));
    return {static_cast<int>(k), shards_for_kubernetes};
  }
  if (shards_for_kubernetes > 0)
    throw InputError(
        "--shards " + std::to_string(shards_for_kubernetes) +
        " needs JOB_COMPLETION_INDEX (a Kubernetes indexed Job); elsewhere use --shard K/N");
  return {0, 1};
}

namespace {

// The scenarios of a batch, each with the provenance its lines carry.
struct BatchModel {
  std::unique_ptr<EpisodeModel> model;
  Provenance provenance;
};

std::vector<BatchModel> load_models(const BatchOptions& opt) {
  std::vector<BatchModel> models;
  std::set<std::string> names;
  for (const std::string& file : opt.scenario_files) {
    BatchModel m;
    m.model = std::make_unique<EpisodeModel>(EpisodeModel::load(file, opt.overrides));
    if (!names.insert(m.model->scenario.name).second)
      throw InputError(file + ": scenario name '" + m.model->scenario.name +
                       "' is used twice in this batch");
    m.provenance = provenance_of(*m.model, opt.seed);
    models.push_back(std::move(m));
  }
  return models;
}

// What a resume keeps of JSONL: the (scenario, index) pairs already done. Lines whose
// provenance differs from this batch's are refused (another experiment); `error` lines are
// dropped from the file so that their episodes run again.
std::set<std::pair<std::string, long long>> resume(const std::string& jsonl,
                                                   const std::vector<BatchModel>& models) {
  const std::vector<EpisodeRecord> existing = read_existing(jsonl);
  std::set<std::pair<std::string, long long>> done;
  std::string kept;
  bool dropped = false;
  int line_no = 0;
  for (const EpisodeRecord& r : existing) {
    ++line_no;
    const Provenance recorded = provenance_from_line(r.line, jsonl, line_no);
    const auto same = std::find_if(models.begin(), models.end(), [&](const BatchModel& m) {
      return m.model->scenario.name == r.scenario;
    });
    const Provenance& now = same != models.end() ? same->provenance : models.front().provenance;
    const std::vector<std::string> diff =
        provenance_differences(recorded, now, same != models.end());
    if (!diff.empty())
      throw_input_error(jsonl, line_no, "provenance",
                        "episode " + std::to_string(r.index) + " of scenario '" + r.scenario +
                            "' belongs to another experiment: " + join(diff) +
                            ". Use another --out, or rerun with the same inputs");
    if (r.outcome == "error") {
      dropped = true;
      continue;
    }
    done.insert({r.scenario, r.index});
    kept += r.line.dump() + "\n";
  }
  if (dropped) {
    replace_file(jsonl, kept);  // renamed over the old file: a kill leaves one or the other
  }
  return done;
}

// The tasks of this shard, enumerated lazily (a huge --episodes must not fill memory first).
struct TaskSpace {
  long long per_scenario = 0;  ///< indices of this shard per scenario
  long long total = 0;
  int shard_index = 0, shard_count = 1;
  Task at(long long t) const {
    return {static_cast<size_t>(t / per_scenario), shard_index + (t % per_scenario) * shard_count};
  }
};

nlohmann::ordered_json run_one(const BatchModel& m, const BatchOptions& opt, long long index,
                               EglContext& context) {
  const EpisodeModel& model = *m.model;
  const std::uint64_t seed = episode_seed(opt.seed, model.scenario.name, index);
  const auto t0 = std::chrono::steady_clock::now();
  nlohmann::ordered_json line;
  line["scenario"] = model.scenario.name;
  line["index"] = index;
  try {
    const EpisodeResult result = run_episode(model, seed, context);
    const nlohmann::ordered_json fields = result_to_json(result);
    for (const auto& [key, value] : fields.items())
      if (key != "scenario") line[key] = value;
  } catch (const std::exception& e) {
    // One bad episode never aborts the batch: it is recorded with its reason.
    line["seed"] = seed;
    line["outcome"] = "error";
    line["time_to_shot_s"] = nullptr;
    line["error"] = e.what();
  }
  line["provenance"] = provenance_to_json(m.provenance);
  line["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return line;
}

void write_summary(const BatchOptions& opt, const std::vector<BatchModel>& models,
                   const std::string& jsonl) {
  // Over everything in the file (this shard's lines and any earlier ones).
  const std::vector<EpisodeRecord> records = read_existing(jsonl);
  const std::vector<ScenarioStats> stats = summarize(records);
  nlohmann::ordered_json summary = stats_to_json(stats);
  summary["provenance"] = nlohmann::ordered_json::object();
  for (const BatchModel& m : models)
    summary["provenance"][m.model->scenario.name] = provenance_to_json(m.provenance);
  write_file(opt.out_dir + "/summary.json", summary.dump(2) + "\n");
  write_file(opt.out_dir + "/summary.csv", stats_to_csv(stats));
  const Scenario& first = models.front().model->scenario;
  write_shot_map(records, first.goal.width_m, first.goal.height_m, opt.out_dir + "/shotmap.png",
                 "spotkick shot map: " + std::to_string(records.size()) + " episodes");
}

void check_options(const BatchOptions& opt) {
  if (opt.shard_count < 1 || opt.shard_index < 0 || opt.shard_index >= opt.shard_count)
    throw InputError("--shard: need 0 <= K < N, got " + std::to_string(opt.shard_index) + "/" +
                     std::to_string(opt.shard_count));
  if (opt.episodes < 0) throw InputError("--episodes must not be negative");
  if (opt.episodes > kMaxEpisodes)
    throw InputError("--episodes " + std::to_string(opt.episodes) + ": at most " +
                     std::to_string(kMaxEpisodes) +
                     " per scenario in one batch (split it into shards)");
  if (opt.jobs < 1) throw InputError("--jobs must be at least 1");
  if (opt.scenario_files.empty()) throw InputError("batch: no scenario files given");
}

TaskSpace task_space(const BatchOptions& opt, size_t scenarios) {
  TaskSpace space;
  space.shard_index = opt.shard_index;
  space.shard_count = opt.shard_count;
  space.per_scenario =
      opt.episodes > opt.shard_index
          ? (opt.episodes - opt.shard_index + opt.shard_count - 1) / opt.shard_count
          : 0;
  space.total = space.per_scenario * static_cast<long long>(scenarios);
  return space;
}

// Episodes of this shard that an earlier run already wrote.
long long count_done(const std::set<std::pair<std::string, long long>>& done,
                     const std::vector<BatchModel>& models, const BatchOptions& opt) {
  long long n = 0;
  for (const auto& [name, index] : done)
    for (const BatchModel& m : models)
      if (m.model->scenario.name == name && index < opt.episodes &&
          index % opt.shard_count == opt.shard_index)
        ++n;
  return n;
}

// The workers: each takes the next task, runs it on its own EGL context (in this process,
// or in a worker process that a thread here feeds) and appends its line to the open results
// file FD.
struct WorkerPool {
  WorkerPool(const BatchOptions& o, const std::vector<BatchModel>& m, const TaskSpace& s,
             const std::set<std::pair<std::string, long long>>& d, const std::string& file,
             int out_fd, Progress& p)
      : opt(o), models(m), space(s), done(d), jsonl(file), fd(out_fd), progress(p) {}
  const BatchOptions& opt;
  const std::vector<BatchModel>& models;
  const TaskSpace& space;
  const std::set<std::pair<std::string, long long>>& done;
  const std::string& jsonl;
  int fd;
  Progress& progress;
  std::mutex write_mutex;
  std::atomic<long long> next{0}, errors{0}, ran{0};
  std::string write_error;
  std::vector<std::string> worker_errors;
  // Test hook: SPOTKICK_FAULT_EGL_WORKER=J makes worker J fail to create its context, so
  // the tests can show what a batch does when one worker cannot render.
  const char* fault = std::getenv("SPOTKICK_FAULT_EGL_WORKER");

  /// The next task of this shard not done yet, or false when none is left.
  bool next_task(Task& task) {
    for (long long t = next++; t < space.total; t = next++) {
      task = space.at(t);
      if (!done.count({models[task.scenario].model->scenario.name, task.index})) return true;
    }
    return false;
  }

  /// Appends one result line and counts it.
  void record(const std::string& line, const std::string& outcome) {
    const std::string text = line + "\n";
    ++ran;
    if (outcome == "error") ++errors;
    {
      std::lock_guard<std::mutex> lock(write_mutex);
      // One write() per line with O_APPEND: a kill leaves at most one torn line.
      if (::write(fd, text.data(), text.size()) != static_cast<ssize_t>(text.size()))
        write_error = jsonl + ": write failed: " + std::strerror(errno);
    }
    progress.done(outcome);
  }

  void fail(const std::string& message) {
    std::lock_guard<std::mutex> lock(write_mutex);
    worker_errors.push_back(message);
  }

  // A worker thread: its own EGL context, episodes run here.
  void work_in_thread(int id) {
    std::unique_ptr<EglContext> context;
    try {
      if (fault && std::to_string(id) == fault)
        throw RenderError("injected by SPOTKICK_FAULT_EGL_WORKER");
      context = EglContext::create();
    } catch (const RenderError& e) {
      fail("worker " + std::to_string(id) + " could not create its EGL context: " + e.what());
      return;
    }
    for (Task task; next_task(task);) {
      const nlohmann::ordered_json line = run_one(models[task.scenario], opt, task.index, *context);
      record(line.dump(), line["outcome"].get<std::string>());
    }
  }

  // A thread that feeds one worker process (worker_process.hpp) and records its answers.
  void work_in_process(int id) {
    try {
      WorkerProcess worker(opt.worker_command, id);
      const std::string failure = worker.handshake();
      if (!failure.empty()) return fail("worker " + std::to_string(id) + " " + failure);
      for (Task task; next_task(task);) {
        const std::optional<std::string> line = worker.run(task.scenario, task.index);
        if (!line)
          return fail("worker " + std::to_string(id) + " ended during episode " +
                      std::to_string(task.index) + " of scenario '" +
                      models[task.scenario].model->scenario.name + "'");
        std::string outcome = "error";
        try {
          outcome = nlohmann::json::parse(*line).at("outcome").get<std::string>();
        } catch (const std::exception& e) {
          return fail("worker " + std::to_string(id) +
                      " answered a line that is not a result: " + e.what());
        }
        record(*line, outcome);
      }
    } catch (const RenderError& e) {
      fail("worker " + std::to_string(id) + ": " + e.what());
    }
  }

  void run(long long to_run) {
    std::vector<std::thread> threads;
    const int n_threads = static_cast<int>(std::max(1LL, std::min<long long>(opt.jobs, to_run)));
    const bool processes = n_threads > 1 && !opt.worker_command.empty();
    for (int j = 0; j < n_threads && to_run > 0; ++j)
      threads.emplace_back(
          [this, j, processes] { processes ? work_in_process(j) : work_in_thread(j); });
    for (std::thread& th : threads) th.join();
  }
};

}  // namespace

BatchReport run_batch(const BatchOptions& opt) {
  check_options(opt);
  const std::vector<BatchModel> models = load_models(opt);
  make_output_dir(opt.out_dir);
  const std::string jsonl = opt.out_dir + "/episodes.jsonl";
  const std::set<std::pair<std::string, long long>> done = resume(jsonl, models);
  const TaskSpace space = task_space(opt, models.size());
  BatchReport report;
  report.skipped = count_done(done, models, opt);
  const long long to_run = space.total - report.skipped;

  const int fd = ::open(jsonl.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(jsonl + ": cannot open for writing: " + std::strerror(errno));
  Progress progress(to_run, opt.progress_bar);
  WorkerPool pool(opt, models, space, done, jsonl, fd, progress);
  pool.run(to_run);
  ::close(fd);
  if (!pool.write_error.empty()) throw InputError(pool.write_error);
  report.ran = pool.ran;
  report.errors = pool.errors;
  // The summary holds whatever ran, also when a worker failed.
  write_summary(opt, models, jsonl);
  for (const std::string& e : pool.worker_errors) std::cerr << "batch: " << e << "\n";
  if (report.ran < to_run)
    throw RenderError(join(pool.worker_errors) + "; " + std::to_string(report.ran) + " of " +
                      std::to_string(to_run) +
                      " episodes ran (summary written), rerun the same command to finish");
  return report;
}

int serve_batch_worker(const BatchOptions& opt, int worker_id) {
  const std::vector<BatchModel> models = load_models(opt);
  std::unique_ptr<EglContext> context;
  const auto say = [](const std::string& text) {
    const std::string line = text + "\n";
    return ::write(STDOUT_FILENO, line.data(), line.size()) == static_cast<ssize_t>(line.size());
  };
  try {
    const char* fault = std::getenv("SPOTKICK_FAULT_EGL_WORKER");
    if (fault && std::to_string(worker_id) == fault)
      throw RenderError("injected by SPOTKICK_FAULT_EGL_WORKER");
    context = EglContext::create();
  } catch (const RenderError& e) {
    say("error could not create its EGL context: " + std::string(e.what()));
    return 2;
  }
  if (!say("ready")) return 2;
  // Test hook: SPOTKICK_FAULT_WORKER_EXIT=ID makes this worker die on its first task, as a
  // crash or a kill would.
  const char* quit = std::getenv("SPOTKICK_FAULT_WORKER_EXIT");
  const bool dies = quit && std::to_string(worker_id) == quit;
  std::string task;
  for (int c = std::getchar(); c != EOF; c = std::getchar()) {
    if (dies) std::_Exit(3);
    if (c != '\n') {
      task.push_back(static_cast<char>(c));
      continue;
    }
    size_t scenario = 0;
    long long index = -1;
    char extra = 0;
    if (std::sscanf(task.c_str(), "%zu %lld%c", &scenario, &index, &extra) != 2 ||
        scenario >= models.size() || index < 0)
      throw InputError("batch worker: bad task line '" + task + "'");
    task.clear();
    if (!say(run_one(models[scenario], opt, index, *context).dump())) return 2;
  }
  return 0;
}

}  // namespace spotkick::sim
