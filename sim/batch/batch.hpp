// Batch episodes: several scenarios x N seeded episodes on J worker threads, each thread
// with its own EGL context and each episode with its own Bullet world. Results go to
// DIR/episodes.jsonl, one line per episode, written and flushed as each ends; a second run
// with the same DIR skips what is there (resumable, also after SIGKILL: a torn last line
// is cut off), re-runs episodes that ended in `error`, and refuses lines of another
// experiment (each line carries its provenance: batch seed, input digests, code version). Each
// episode's seed depends only on (seed, scenario name, index), so job counts and shards give the
// same episodes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/episode/scenario.hpp"

namespace spotkick::sim {

struct BatchOptions {
  std::vector<std::string> scenario_files;
  ScenarioOverrides overrides;  ///< replace every scenario's table, params or robot profile
  long long episodes = 100;     ///< per scenario
  int jobs = 1;                 ///< workers
  /// When set and jobs > 1, each worker is a process started with this command (plus
  /// "--worker-id J" after its first two words; it must
  /// end in serve_batch_worker with the same scenarios, behaviour table and seed) instead of
  /// a thread: the spotkick program sets it (see worker_process.hpp for why). Library users
  /// whose policies are registered in their own program keep threads.
  std::vector<std::string> worker_command;
  std::uint64_t seed = 1;
  std::string out_dir = "results";
  int shard_index = 0;  ///< this process runs indices i with i % shard_count == shard_index
  int shard_count = 1;
  bool progress_bar = false;  ///< redraw one line (terminal) instead of periodic lines
};

/// The most episodes per scenario one batch accepts: at a few episodes per second and core
/// more would not end (and a typo of a few digits must not look like a hang).
constexpr long long kMaxEpisodes = 100'000'000;

/// Seed of episode INDEX of scenario NAME in a batch seeded with SEED.
std::uint64_t episode_seed(std::uint64_t seed, const std::string& name, long long index);

struct BatchReport {
  long long ran = 0;      ///< episodes run now
  long long skipped = 0;  ///< already in episodes.jsonl
  long long errors = 0;   ///< episodes that ended in "error"
};

/// Runs the batch and writes episodes.jsonl, summary.json, summary.csv and shotmap.png.
/// Throws InputError for bad scenarios or an unwritable DIR.
BatchReport run_batch(const BatchOptions& options);

/// The worker side of BatchOptions::worker_command: loads the scenarios of OPTIONS, creates
/// an EGL context, says "ready" on stdout (or "error MESSAGE" and returns 2), then answers
/// each task line on stdin with the episode's result line until EOF; returns 0. WORKER_ID
/// is the worker's number (SPOTKICK_FAULT_EGL_WORKER=ID makes its context fail, for tests).
int serve_batch_worker(const BatchOptions& options, int worker_id);

/// Shard (K, N) from the environment: SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT (minus
/// SLURM_ARRAY_TASK_MIN, divided by SLURM_ARRAY_TASK_STEP), or JOB_COMPLETION_INDEX with
/// SHARDS (Kubernetes indexed jobs; -1: --shards not given); (0, 1) when neither is set.
/// Throws InputError naming the variable for a malformed or inconsistent value.
std::pair<int, int> shard_from_environment(int shards_for_kubernetes);

}  // namespace spotkick::sim
