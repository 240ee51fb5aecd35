#include <unistd.h>

#include <iostream>
#include <string>
#include <vector>

#include "app/cli_values.hpp"
#include "app/commands.hpp"
#include "common/error.hpp"
#include "sim/analysis/stats.hpp"
#include "sim/batch/batch.hpp"

namespace spotkick::app {

namespace {

// This program again, as a batch-worker with the batch's scenarios, table and seed.
std::vector<std::string> worker_command(const BatchArgs& args) {
  std::vector<std::string> cmd = {"/proc/self/exe", "batch-worker", "--seed",
                                  std::to_string(args.seed)};
  const sim::ScenarioOverrides& o = args.overrides;
  if (!o.behavior_table.empty()) cmd.insert(cmd.end(), {"--behavior", o.behavior_table});
  if (!o.params_file.empty()) cmd.insert(cmd.end(), {"--params", o.params_file});
  if (!o.robot_profile.empty()) cmd.insert(cmd.end(), {"--robot-profile", o.robot_profile});
  if (!o.camera_model.empty()) cmd.insert(cmd.end(), {"--camera", o.camera_model});
  cmd.push_back("--");
  cmd.insert(cmd.end(), args.scenarios.begin(), args.scenarios.end());
  return cmd;
}

}  // namespace

int cmd_batch_worker(const BatchArgs& args) {
  sim::BatchOptions opt;
  opt.scenario_files = args.scenarios;
  opt.seed = args.seed;
  opt.overrides = args.overrides;
  return sim::serve_batch_worker(opt, args.worker_id);
}

int cmd_batch(const BatchArgs& args) {
  sim::BatchOptions opt;
  // Worker processes, not threads: llvmpipe serialises the threads' rasterisation.
  opt.worker_command = worker_command(args);
  opt.scenario_files = args.scenarios;
  opt.episodes = args.episodes;
  opt.jobs = args.jobs;
  opt.seed = args.seed;
  opt.out_dir = args.out_dir;
  opt.overrides = args.overrides;
  std::tie(opt.shard_index, opt.shard_count) =
      args.shard.empty() ? sim::shard_from_environment(args.shards) : parse_shard(args.shard);
  opt.progress_bar = ::isatty(STDERR_FILENO);
  const sim::BatchReport report = sim::run_batch(opt);
  std::cerr << "batch: ran " << report.ran << ", skipped " << report.skipped << " already in "
            << opt.out_dir << "/episodes.jsonl";
  if (opt.shard_count > 1)
    std::cerr << " (shard " << opt.shard_index << "/" << opt.shard_count << ")";
  std::cerr << "\n";
  // The summary of what the file holds now.
  StatsArgs stats;
  stats.results = {opt.out_dir + "/episodes.jsonl"};
  stats.json = args.json;
  stats.allow_gaps = opt.shard_count > 1;
  const int status = cmd_stats(stats);
  return report.errors > 0 ? 1 : status;
}

}  // namespace spotkick::app
