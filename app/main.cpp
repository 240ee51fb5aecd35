// spotkick: a headless penalty-kick bench for a kid-size humanoid. Thin: parse, call, print.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <thread>

#include "app/cli_values.hpp"
#include "app/commands.hpp"
#include "common/error.hpp"
#include "sim/render/render_egl.hpp"

namespace {

using namespace spotkick::app;

// Everything the command line fills in. Seeds are read as text and parsed strictly after
// parsing (CLI11 would wrap "-1").
struct Cli {
  CLI::App app{"spotkick: penalty-kick bench for a kid-size humanoid robot"};
  RunArgs run;
  RenderArgs render;
  BatchArgs batch;
  StatsArgs stats;
  VisionArgs vision;
  GaitgenArgs gaitgen;
  CalibrateArgs calibrate;
  MatchArgs match;
  TournamentArgs tournament;
  StandingsArgs standings;
  std::string run_seed = "1", render_seed = "1", batch_seed = "1", match_seed = "1",
              tournament_seed = "1";
  std::string table, word;
  bool fsm_json = false;
  CLI::App *run_cmd = nullptr, *render_cmd = nullptr, *batch_cmd = nullptr, *stats_cmd = nullptr,
           *vision_cmd = nullptr, *gaitgen_cmd = nullptr, *check_cmd = nullptr,
           *fsm_run_cmd = nullptr, *batch_worker_cmd = nullptr, *calibrate_cmd = nullptr,
           *match_cmd = nullptr, *tournament_cmd = nullptr, *tournament_worker_cmd = nullptr,
           *standings_cmd = nullptr;
};

// Options that replace part of every scenario a command runs (to compare variants).
void add_overrides(CLI::App* cmd, spotkick::sim::ScenarioOverrides& o) {
  cmd->add_option("--behavior", o.behavior_table, "Behaviour table replacing each scenario's");
  cmd->add_option("--params", o.params_file, "Behaviour parameters replacing kicker.params");
  cmd->add_option("--robot-profile", o.robot_profile,
                  "Robot profile replacing kicker.profile: ideal, kidsize or a .yaml file");
  cmd->add_option("--camera", o.camera_model,
                  "Camera model replacing camera.model: realistic or ideal (the colour file "
                  "follows where the scenario names one per model)");
}

void add_run(Cli& c) {
  CLI::App* cmd = c.run_cmd = c.app.add_subcommand("run", "Run one headless episode");
  cmd->add_option("scenario", c.run.scenario, "Scenario YAML file")->required();
  cmd->add_option("--seed", c.run_seed, "Episode seed (0 .. 2^64-1)");
  cmd->add_flag("--json", c.run.json, "Print one JSON object on stdout");
  cmd->add_flag("--profile", c.run.profile, "Add wall time per phase to the output");
  add_overrides(cmd, c.run.overrides);
  cmd->add_option("--record", c.run.record_dir,
                  "Write into this directory: camera.mp4 (head camera with the vision overlay "
                  "and FSM state), overview.mp4, trace.jsonl (one line per control tick), "
                  "camera_kick.png and overview_kick.png (the tick the kick starts)");
}

void add_render(Cli& c) {
  CLI::App* cmd = c.render_cmd =
      c.app.add_subcommand("render", "Render the head camera's first frame and its ground truth");
  cmd->add_option("scenario", c.render.scenario, "Scenario YAML file")->required();
  cmd->add_option("--seed", c.render_seed, "Episode seed (0 .. 2^64-1)");
  cmd->add_option("--out", c.render.out_png, "Write the frame to this PNG");
  cmd->add_option("--labels", c.render.labels_png,
                  "Write the frame's label image to this PNG (grey: 1 + the colour file's "
                  "class index per pixel, 0 for none), for spotkick calibrate");
  cmd->add_flag("--json", c.render.json, "Print the ground truth as JSON");
}

void add_batch(Cli& c) {
  CLI::App* cmd = c.batch_cmd =
      c.app.add_subcommand("batch", "Run many seeded episodes in parallel");
  cmd->add_option("scenarios", c.batch.scenarios, "Scenario YAML files")->required();
  cmd->add_option("--episodes", c.batch.episodes, "Episodes per scenario");
  // One worker per core: each rasterises on its own thread (LP_NUM_THREADS=0), so jobs
  // beyond the cores only add contention.
  c.batch.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  cmd->add_option("--jobs", c.batch.jobs,
                  "Worker processes, one episode at a time each (default: this machine's cores)");
  cmd->add_option("--seed", c.batch_seed, "Batch seed (0 .. 2^64-1)");
  cmd->add_option("--out", c.batch.out_dir, "Output directory (resumable)");
  cmd->add_option("--shard", c.batch.shard,
                  "K/N: run indices i with i % N == K (default: from SLURM_ARRAY_TASK_ID/"
                  "SLURM_ARRAY_TASK_COUNT or JOB_COMPLETION_INDEX with --shards)");
  cmd->add_option("--shards", c.batch.shards,
                  "N for Kubernetes' JOB_COMPLETION_INDEX (-1: not given)");
  add_overrides(cmd, c.batch.overrides);
  cmd->add_flag("--json", c.batch.json, "Print the summary as JSON");
  // What `batch --jobs J` starts J of (J > 1): not for people, so not in --help.
  CLI::App* worker = c.batch_worker_cmd = c.app.add_subcommand("batch-worker", "");
  worker->group("");
  worker->add_option("scenarios", c.batch.scenarios)->required();
  worker->add_option("--seed", c.batch_seed);
  add_overrides(worker, c.batch.overrides);
  worker->add_option("--worker-id", c.batch.worker_id)->required();
}

void add_stats(Cli& c) {
  CLI::App* cmd = c.stats_cmd =
      c.app.add_subcommand("stats", "Outcome statistics over episodes.jsonl files");
  cmd->add_option("results", c.stats.results, "episodes.jsonl files (shards are merged)")
      ->required();
  cmd->add_option("--expect", c.stats.expect_file, "Bounds per scenario: exit 1 when one fails");
  cmd->add_option("--plot", c.stats.plot_png, "Write a shot map PNG");
  cmd->add_option("--baseline", c.stats.baseline_file,
                  "Regression baseline (gate_baseline.json): exit 1 when a scenario's goal "
                  "rate, shot speed or time to shot differs significantly");
  cmd->add_option("--write-baseline", c.stats.write_baseline_file,
                  "Write these results as the regression baseline");
  cmd->add_flag("--allow-mixed", c.stats.allow_mixed,
                "Merge episodes of different provenance (seed, inputs, code)");
  cmd->add_flag("--json", c.stats.json, "Print JSON");
}

// The venue of matches: a scenario (its field, ball, light and camera) and its camera model.
void add_venue(CLI::App* cmd, std::string& scenario, std::string& camera) {
  cmd->add_option("--scenario", scenario,
                  "The venue: a scenario whose field, ball, light and camera the trials use "
                  "(default: the shipped default scenario)");
  cmd->add_option("--camera", camera, "Camera model replacing the venue's: realistic or ideal");
}

void add_matches(Cli& c) {
  CLI::App* match = c.match_cmd = c.app.add_subcommand(
      "match", "Play a penalty shoot-out between two teams (five kicks each, sudden death)");
  match->add_option("teams", c.match.teams, "Two team files (assets/teams/*.yaml)")
      ->required()
      ->expected(2);
  add_venue(match, c.match.scenario, c.match.camera);
  match->add_option("--seed", c.match_seed, "Match seed (0 .. 2^64-1)");
  match->add_flag("--json", c.match.json, "Print the match as one JSON object");
  match->add_option("--record", c.match.record_dir,
                    "Write each trial's videos and trace (trial_NN_TEAM/) and match.png here");

  CLI::App* t = c.tournament_cmd = c.app.add_subcommand(
      "tournament", "Every pairing of the teams plays M shoot-outs; standings and ratings");
  t->add_option("teams", c.tournament.teams, "Team files (at least two)")->required();
  add_venue(t, c.tournament.scenario, c.tournament.camera);
  t->add_option("--matches", c.tournament.matches, "Matches per pairing");
  c.tournament.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  t->add_option("--jobs", c.tournament.jobs, "Parallel workers (default: one per core)");
  t->add_option("--seed", c.tournament_seed, "Tournament seed (0 .. 2^64-1)");
  t->add_option("--out", c.tournament.out_dir, "Output directory (resumable)");
  t->add_option("--shard", c.tournament.shard,
                "K/N: play only matches g with g % N == K (default: from SLURM_ARRAY_* or "
                "JOB_COMPLETION_INDEX)");
  t->add_option("--shards", c.tournament.shards, "N for a Kubernetes indexed Job");
  t->add_flag("--json", c.tournament.json, "Print the standings as JSON");
  CLI::App* worker = c.tournament_worker_cmd = c.app.add_subcommand("tournament-worker", "");
  worker->group("");
  worker->add_option("teams", c.tournament.teams)->required();
  add_venue(worker, c.tournament.scenario, c.tournament.camera);
  worker->add_option("--seed", c.tournament_seed);
  worker->add_option("--worker-id", c.tournament.worker_id)->required();

  CLI::App* s = c.standings_cmd = c.app.add_subcommand(
      "standings", "Standings and ratings of matches.jsonl files (shards are merged)");
  s->add_option("matches", c.standings.files, "matches.jsonl files")->required();
  s->add_option("--out", c.standings.out_dir,
                "Write standings.json, standings.csv, pairings.csv and win_matrix.png here");
  s->add_flag("--json", c.standings.json, "Print JSON");
}

void add_vision_and_tools(Cli& c) {
  CLI::App* vision = c.vision_cmd =
      c.app.add_subcommand("vision", "Run the vision core on an image");
  vision->add_option("image", c.vision.image, "PNG or JPEG image (RGB)")->required();
  vision->add_option("--colors", c.vision.colors, "Colour file");
  vision->add_option("--camera", c.vision.camera, "Camera file (intrinsics + pose), for percepts");
  vision->add_option("--scenario", c.vision.scenario, "Take camera and colours from a scenario");
  vision->add_option("--overlay", c.vision.overlay_png, "Draw the kept regions into this PNG");
  vision->add_flag("--json", c.vision.json, "Print regions (and percepts) as JSON");

  CLI::App* cal = c.calibrate_cmd = c.app.add_subcommand(
      "calibrate", "Measure a colour file's boxes from labelled images (the paper's practice)");
  cal->add_option("images", c.calibrate.images,
                  "IMAGE LABELS pairs: an RGB image and a grey PNG of 1 + class index per "
                  "pixel (0: none), as spotkick render --labels writes");
  cal->add_option("--scenario", c.calibrate.scenarios,
                  "Render labelled frames of this scenario's episodes (repeatable)");
  cal->add_option("--frames", c.calibrate.frames, "Frames per --scenario")
      ->check(CLI::Range(1, 100000));
  cal->add_option("--colors", c.calibrate.colors,
                  "Base colour file: classes, kinds, lambda table (default: the first "
                  "scenario's, else assets/colors/default.yaml)");
  cal->add_option("--out", c.calibrate.out, "Write the calibrated colour file here");
  cal->add_flag("--force", c.calibrate.force, "Replace an existing --out file");
  cal->add_flag("--keep-a", c.calibrate.keep_a, "Keep the base file's a (formula 2)");
  cal->add_option("--same-colour", c.calibrate.same_colour,
                  "A,B: two classes of one colour (white goals and lines); neither box is "
                  "cut away from it (repeatable)");
  cal->add_option("--view", c.calibrate.view,
                  "Whose camera --scenario frames come from: kicker, or keeper (the agent "
                  "keeper's own camera)")
      ->check(CLI::IsMember({"kicker", "keeper"}));
  cal->add_flag("--json", c.calibrate.json, "Print the recall and precision as JSON");

  CLI::App* gaitgen = c.gaitgen_cmd =
      c.app.add_subcommand("gaitgen", "Generate the keyframe motion files off-line (leg IK)");
  gaitgen->add_option("--out", c.gaitgen.out_dir, "Output folder (default assets/motions)");
  gaitgen->add_option("--urdf", c.gaitgen.urdf, "Robot model (default assets/robot/kicker.urdf)");
  gaitgen->add_flag("--check", c.gaitgen.check, "Exit 1 if the files on disk differ");

  CLI::App* fsm = c.app.add_subcommand("fsm", "Check or run an automaton table");
  fsm->require_subcommand(1);
  c.check_cmd = fsm->add_subcommand("check", "Validate a table");
  c.check_cmd->add_option("table", c.table, "Automaton YAML")->required();
  c.fsm_run_cmd = fsm->add_subcommand("run", "Read a word, print the state path");
  c.fsm_run_cmd->add_option("table", c.table, "Automaton YAML")->required();
  c.fsm_run_cmd->add_option("--word", c.word, "Letters, comma separated (w1,w3,...)")->required();
  c.fsm_run_cmd->add_flag("--json", c.fsm_json, "Print JSON");
}

// Runs the chosen command; InputError and RenderError propagate (exit 2 in main).
int dispatch(Cli& c) {
  c.run.seed = parse_seed("--seed", c.run_seed);
  c.render.seed = parse_seed("--seed", c.render_seed);
  c.batch.seed = parse_seed("--seed", c.batch_seed);
  c.match.seed = parse_seed("--seed", c.match_seed);
  c.tournament.seed = parse_seed("--seed", c.tournament_seed);
  if (*c.run_cmd) return cmd_run(c.run);
  if (*c.render_cmd) return cmd_render(c.render);
  if (*c.batch_cmd) return cmd_batch(c.batch);
  if (*c.batch_worker_cmd) return cmd_batch_worker(c.batch);
  if (*c.stats_cmd) return cmd_stats(c.stats);
  if (*c.match_cmd) return cmd_match(c.match);
  if (*c.tournament_cmd) return cmd_tournament(c.tournament);
  if (*c.tournament_worker_cmd) return cmd_tournament_worker(c.tournament);
  if (*c.standings_cmd) return cmd_standings(c.standings);
  if (*c.vision_cmd) return cmd_vision(c.vision);
  if (*c.gaitgen_cmd) return cmd_gaitgen(c.gaitgen);
  if (*c.calibrate_cmd) return cmd_calibrate(c.calibrate);
  if (*c.check_cmd) return cmd_fsm_check(c.table);
  if (*c.fsm_run_cmd) return cmd_fsm_run(c.table, c.word, c.fsm_json);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Cli cli;
  cli.app.require_subcommand(1);
  cli.app.option_defaults()->always_capture_default();  // --help shows every default
  add_run(cli);
  add_render(cli);
  add_batch(cli);
  add_stats(cli);
  add_matches(cli);
  add_vision_and_tools(cli);
  try {
    cli.app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    return dispatch(cli);
  } catch (const spotkick::InputError& e) {
    std::cerr << "spotkick: error: " << e.what() << "\n";
    return 2;
  } catch (const spotkick::sim::RenderError& e) {
    std::cerr << "spotkick: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "spotkick: internal error: " << e.what() << "\n";
    return 1;
  }
}
