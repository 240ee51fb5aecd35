#include "sim/batch.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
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
#include "sim/episode.hpp"
#include "sim/result_json.hpp"
#include "sim/shot_map.hpp"
#include "sim/stats.hpp"

namespace spotkick::sim {

namespace {

struct Task {
  size_t scenario;  // index into the models
  long long index;
};

// Reads the lines already in PATH, cutting a torn last line (a run killed mid-write).
std::vector<EpisodeRecord> read_existing(const std::string& path) {
  std::vector<EpisodeRecord> out;
  std::ifstream in(path, std::ios::binary);
  if (!in) return out;
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  const size_t last_newline = text.find_last_of('\n');
  const size_t keep = last_newline == std::string::npos ? 0 : last_newline + 1;
  if (keep != text.size()) {
    if (::truncate(path.c_str(), static_cast<off_t>(keep)) != 0)
      throw InputError(path + ": cannot cut the torn last line");
    text.resize(keep);
  }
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
  return mix64(mix64(seed) ^ fnv1a64(name) ^ mix64(0x5eed0000ULL + static_cast<std::uint64_t>(index)));
}

std::pair<int, int> shard_from_environment(int shards_for_kubernetes) {
  const char* slurm_id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* slurm_n = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (slurm_id && slurm_n) return {std::atoi(slurm_id), std::atoi(slurm_n)};
  const char* k8s = std::getenv("JOB_COMPLETION_INDEX");
  if (k8s && shards_for_kubernetes > 0) return {std::atoi(k8s), shards_for_kubernetes};
  return {0, 1};
}

BatchReport run_batch(const BatchOptions& opt) {
  if (opt.shard_count < 1 || opt.shard_index < 0 || opt.shard_index >= opt.shard_count)
    throw InputError("--shard: need 0 <= K < N, got " + std::to_string(opt.shard_index) + "/" +
                     std::to_string(opt.shard_count));
  if (opt.episodes < 0) throw InputError("--episodes must not be negative");
  if (opt.jobs < 1) throw InputError("--jobs must be at least 1");
  std::vector<std::unique_ptr<EpisodeModel>> models;
  std::set<std::string> names;
  for (const std::string& file : opt.scenario_files) {
    models.push_back(std::make_unique<EpisodeModel>(EpisodeModel::load(file, opt.behavior_table)));
    if (!names.insert(models.back()->scenario.name).second)
      throw InputError(file + ": scenario name '" + models.back()->scenario.name +
                       "' is used twice in this batch");
  }
  ::mkdir(opt.out_dir.c_str(), 0755);
  struct stat st {};
  if (::stat(opt.out_dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw InputError(opt.out_dir + ": cannot create the output directory");
  const std::string jsonl = opt.out_dir + "/episodes.jsonl";

  std::set<std::pair<std::string, long long>> done;
  for (const EpisodeRecord& r : read_existing(jsonl)) done.insert({r.scenario, r.index});
  BatchReport report;
  std::vector<Task> tasks;
  for (size_t s = 0; s < models.size(); ++s)
    for (long long i = opt.shard_index; i < opt.episodes; i += opt.shard_count) {
      if (done.count({models[s]->scenario.name, i})) ++report.skipped;
      else tasks.push_back({s, i});
    }

  const int fd = ::open(jsonl.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd < 0) throw InputError(jsonl + ": cannot open for writing");
  std::mutex write_mutex;
  std::atomic<size_t> next{0};
  std::atomic<long long> errors{0};
  Progress progress(static_cast<long long>(tasks.size()), opt.progress_bar);
  std::string context_error;

  const auto worker = [&]() {
    std::unique_ptr<EglContext> context;
    try {
      context = EglContext::create();
    } catch (const RenderError& e) {
      std::lock_guard<std::mutex> lock(write_mutex);
      context_error = e.what();
      return;
    }
    for (size_t t = next++; t < tasks.size(); t = next++) {
      const Task& task = tasks[t];
      const EpisodeModel& model = *models[task.scenario];
      const std::uint64_t seed = episode_seed(opt.seed, model.scenario.name, task.index);
      const auto t0 = std::chrono::steady_clock::now();
      nlohmann::ordered_json line;
      line["scenario"] = model.scenario.name;
      line["index"] = task.index;
      try {
        const EpisodeResult result = run_episode(model, seed, *context);
        const nlohmann::ordered_json fields = result_to_json(result);
        for (const auto& [key, value] : fields.items())
          if (key != "scenario") line[key] = value;
        if (result.outcome == Outcome::error) ++errors;
      } catch (const std::exception& e) {
        // One bad episode never aborts the batch: it is recorded with its reason.
        line["seed"] = seed;
        line["outcome"] = "error";
        line["time_to_shot_s"] = nullptr;
        line["error"] = e.what();
        ++errors;
      }
      line["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const std::string text = line.dump() + "\n";
      {
        std::lock_guard<std::mutex> lock(write_mutex);
        // One write() per line with O_APPEND: a kill leaves at most one torn line.
        if (::write(fd, text.data(), text.size()) != static_cast<ssize_t>(text.size()))
          context_error = jsonl + ": write failed";
      }
      progress.done(line["outcome"].get<std::string>());
    }
  };
  std::vector<std::thread> threads;
  const int n_threads = std::max(1, std::min<int>(opt.jobs, static_cast<int>(tasks.size())));
  for (int j = 0; j < n_threads && !tasks.empty(); ++j) threads.emplace_back(worker);
  for (std::thread& th : threads) th.join();
  ::close(fd);
  if (!context_error.empty()) throw RenderError(context_error);
  report.ran = static_cast<long long>(tasks.size());
  report.errors = errors;

  // Summary over everything in the file (this shard's lines and any earlier ones).
  const std::vector<EpisodeRecord> records = read_existing(jsonl);
  const std::vector<ScenarioStats> stats = summarize(records);
  std::ofstream(opt.out_dir + "/summary.json") << stats_to_json(stats).dump(2) << "\n";
  std::ofstream(opt.out_dir + "/summary.csv") << stats_to_csv(stats);
  const Scenario& first = models.front()->scenario;
  write_shot_map(records, first.goal.width_m, first.goal.height_m, opt.out_dir + "/shotmap.png",
                 "spotkick shot map: " + std::to_string(records.size()) + " episodes");
  return report;
}

}  // namespace spotkick::sim
