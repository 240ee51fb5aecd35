// The spotkick subcommands. Each returns the process exit status: 0 done, 1 a gate or check
// failed, 2 bad input. main.cpp turns InputError / RenderError into status 2.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/episode/scenario.hpp"

namespace spotkick::app {

struct RunArgs {
  std::string scenario;
  std::uint64_t seed = 1;
  bool json = false;
  bool profile = false;
  std::string record_dir;
  sim::ScenarioOverrides overrides;  ///< --behavior, --params, --robot-profile
};
int cmd_run(const RunArgs& args);

struct RenderArgs {
  std::string scenario;
  std::uint64_t seed = 1;
  std::string out_png;
  std::string labels_png;  ///< label image: 1 + colour class index per pixel, 0 none
  bool json = false;
};
int cmd_render(const RenderArgs& args);

struct CalibrateArgs {
  std::vector<std::string> images;       ///< IMAGE LABELS pairs
  std::vector<std::string> scenarios;    ///< render labelled frames from these
  int frames = 40;                       ///< per scenario
  std::string colors;                    ///< base colour file (classes, kinds, lambda table)
  std::string out;                       ///< write the calibrated colour file here
  bool force = false;                    ///< replace an existing --out
  bool keep_a = false;                   ///< keep the base file's formula (2) a
  std::vector<std::string> same_colour;  ///< "A,B": classes of one colour (white goals, lines)
  std::string view = "kicker";           ///< --scenario frames of this camera: kicker | keeper
  bool json = false;
};
int cmd_calibrate(const CalibrateArgs& args);

struct VisionArgs {
  std::string image;
  std::string colors;    ///< colour file (default assets/colors/default.yaml)
  std::string camera;    ///< optional camera file, for percepts
  std::string scenario;  ///< optional scenario: its camera and colour file
  std::string overlay_png;
  bool json = false;
};
int cmd_vision(const VisionArgs& args);

struct GaitgenArgs {
  std::string out_dir;  ///< where the motion files go (default assets/motions)
  std::string urdf;     ///< robot model the motions are solved for
  bool check = false;   ///< compare with the files on disk instead of writing
};
int cmd_gaitgen(const GaitgenArgs& args);

struct BatchArgs {
  std::vector<std::string> scenarios;
  long long episodes = 100;
  int jobs = 1;
  std::uint64_t seed = 1;
  std::string out_dir = "results";
  std::string shard;                 ///< "K/N"; empty: from the environment
  int shards = -1;                   ///< N for Kubernetes' JOB_COMPLETION_INDEX (-1: not given)
  sim::ScenarioOverrides overrides;  ///< --behavior, --params, --robot-profile
  bool json = false;
  int worker_id = -1;  ///< batch-worker only: this worker's number
};
int cmd_batch(const BatchArgs& args);
/// The hidden `batch-worker` subcommand: one worker process of a batch (sim/batch/
/// worker_process.hpp), started by `batch` itself.
int cmd_batch_worker(const BatchArgs& args);

struct StatsArgs {
  std::vector<std::string> results;
  std::string expect_file;
  std::string plot_png;
  std::string baseline_file;        ///< compare with this regression baseline (exit 1 on a change)
  std::string write_baseline_file;  ///< write these results as the new baseline
  bool json = false;
  bool allow_gaps = false;   ///< one shard's file summarised on its own
  bool allow_mixed = false;  ///< merge episodes of different provenance
};
int cmd_stats(const StatsArgs& args);

struct MatchArgs {
  std::vector<std::string> teams;  ///< two team files
  std::string scenario;            ///< the venue (default: the shipped default scenario)
  std::string camera;              ///< the venue's camera model override
  std::uint64_t seed = 1;
  bool json = false;
  std::string record_dir;
};
int cmd_match(const MatchArgs& args);

struct TournamentArgs {
  std::vector<std::string> teams;
  std::string scenario;
  std::string camera;
  long long matches = 10;
  int jobs = 1;
  std::uint64_t seed = 1;
  std::string out_dir = "tournament";
  std::string shard;  ///< "K/N"; empty: from the environment
  int shards = -1;    ///< N for Kubernetes' JOB_COMPLETION_INDEX
  bool json = false;
  int worker_id = -1;  ///< tournament-worker only
};
int cmd_tournament(const TournamentArgs& args);
/// The hidden `tournament-worker` subcommand (started by `tournament --jobs J`).
int cmd_tournament_worker(const TournamentArgs& args);

struct StandingsArgs {
  std::vector<std::string> files;  ///< matches.jsonl of a tournament or its shards
  std::string out_dir;             ///< write standings.json, .csv, pairings.csv, win_matrix.png
  bool json = false;
};
int cmd_standings(const StandingsArgs& args);

int cmd_fsm_check(const std::string& table);
int cmd_fsm_run(const std::string& table, const std::string& word, bool json);

}  // namespace spotkick::app
