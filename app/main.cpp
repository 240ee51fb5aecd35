// spotkick: a headless penalty-kick bench for a kid-size humanoid. Thin: parse, call, print.
#include <CLI/CLI.hpp>

#include <iostream>

#include "app/cli_values.hpp"
#include "app/commands.hpp"
#include "common/error.hpp"
#include "sim/render/render_egl.hpp"

int main(int argc, char** argv) {
  using namespace spotkick::app;
  CLI::App app{"spotkick: penalty-kick bench for a kid-size humanoid robot"};
  app.require_subcommand(1);
  // --help shows every default.
  app.option_defaults()->always_capture_default();
  // Seeds are read as text and parsed strictly (CLI11 would wrap "-1").
  std::string run_seed = "1", render_seed = "1", batch_seed = "1";

  RunArgs run;
  CLI::App* run_cmd = app.add_subcommand("run", "Run one headless episode");
  run_cmd->add_option("scenario", run.scenario, "Scenario YAML file")->required();
  run_cmd->add_option("--seed", run_seed, "Episode seed (0 .. 2^64-1)");
  run_cmd->add_flag("--json", run.json, "Print one JSON object on stdout");
  run_cmd->add_flag("--profile", run.profile, "Add wall time per phase to the output");
  run_cmd->add_option("--record", run.record_dir,
                      "Write into this directory: camera.mp4 (head camera with the vision overlay "
                      "and FSM state), overview.mp4, trace.jsonl (one line per control tick), "
                      "camera_kick.png and overview_kick.png (the tick the kick starts)");

  RenderArgs render;
  CLI::App* render_cmd =
      app.add_subcommand("render", "Render the head camera's first frame and its ground truth");
  render_cmd->add_option("scenario", render.scenario, "Scenario YAML file")->required();
  render_cmd->add_option("--seed", render_seed, "Episode seed (0 .. 2^64-1)");
  render_cmd->add_option("--out", render.out_png, "Write the frame to this PNG");
  render_cmd->add_flag("--json", render.json, "Print the ground truth as JSON");

  BatchArgs batch;
  CLI::App* batch_cmd = app.add_subcommand("batch", "Run many seeded episodes in parallel");
  batch_cmd->add_option("scenarios", batch.scenarios, "Scenario YAML files")->required();
  batch_cmd->add_option("--episodes", batch.episodes, "Episodes per scenario");
  batch_cmd->add_option("--jobs", batch.jobs, "Worker threads");
  batch_cmd->add_option("--seed", batch_seed, "Batch seed (0 .. 2^64-1)");
  batch_cmd->add_option("--out", batch.out_dir, "Output directory (resumable)");
  batch_cmd->add_option("--shard", batch.shard,
                        "K/N: run indices i with i % N == K (default: from SLURM_ARRAY_TASK_ID/"
                        "SLURM_ARRAY_TASK_COUNT or JOB_COMPLETION_INDEX with --shards)");
  batch_cmd->add_option("--shards", batch.shards, "N for Kubernetes' JOB_COMPLETION_INDEX (-1: not given)");
  batch_cmd->add_option("--behavior", batch.behavior,
                        "Behaviour table replacing each scenario's (compare variants)");
  batch_cmd->add_flag("--json", batch.json, "Print the summary as JSON");

  StatsArgs stats;
  CLI::App* stats_cmd = app.add_subcommand("stats", "Outcome statistics over episodes.jsonl files");
  stats_cmd->add_option("results", stats.results, "episodes.jsonl files (shards are merged)")
      ->required();
  stats_cmd->add_option("--expect", stats.expect_file, "Bounds per scenario: exit 1 when one fails");
  stats_cmd->add_option("--plot", stats.plot_png, "Write a shot map PNG");
  stats_cmd->add_option("--baseline", stats.baseline_file,
                        "Regression baseline (gate_baseline.json): exit 1 when a scenario's goal "
                        "rate, shot speed or time to shot differs significantly");
  stats_cmd->add_option("--write-baseline", stats.write_baseline_file,
                        "Write these results as the regression baseline");
  stats_cmd->add_flag("--allow-mixed", stats.allow_mixed,
                      "Merge episodes of different provenance (seed, inputs, code)");
  stats_cmd->add_flag("--json", stats.json, "Print JSON");

  VisionArgs vision;
  CLI::App* vision_cmd = app.add_subcommand("vision", "Run the vision core on an image");
  vision_cmd->add_option("image", vision.image, "PNG or JPEG image (RGB)")->required();
  vision_cmd->add_option("--colors", vision.colors, "Colour file");
  vision_cmd->add_option("--camera", vision.camera, "Camera file (intrinsics + pose), for percepts");
  vision_cmd->add_option("--scenario", vision.scenario, "Take camera and colours from a scenario");
  vision_cmd->add_option("--overlay", vision.overlay_png, "Draw the kept regions into this PNG");
  vision_cmd->add_flag("--json", vision.json, "Print regions (and percepts) as JSON");

  GaitgenArgs gaitgen;
  CLI::App* gaitgen_cmd =
      app.add_subcommand("gaitgen", "Generate the keyframe motion files off-line (leg IK)");
  gaitgen_cmd->add_option("--out", gaitgen.out_dir, "Output folder (default assets/motions)");
  gaitgen_cmd->add_option("--urdf", gaitgen.urdf, "Robot model (default assets/robot/kicker.urdf)");
  gaitgen_cmd->add_flag("--check", gaitgen.check, "Exit 1 if the files on disk differ");

  CLI::App* fsm_cmd = app.add_subcommand("fsm", "Check or run an automaton table");
  fsm_cmd->require_subcommand(1);
  std::string table, word;
  bool fsm_json = false;
  CLI::App* check_cmd = fsm_cmd->add_subcommand("check", "Validate a table");
  check_cmd->add_option("table", table, "Automaton YAML")->required();
  CLI::App* fsm_run_cmd = fsm_cmd->add_subcommand("run", "Read a word, print the state path");
  fsm_run_cmd->add_option("table", table, "Automaton YAML")->required();
  fsm_run_cmd->add_option("--word", word, "Letters, comma separated (w1,w3,...)")->required();
  fsm_run_cmd->add_flag("--json", fsm_json, "Print JSON");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    run.seed = parse_seed("--seed", run_seed);
    render.seed = parse_seed("--seed", render_seed);
    batch.seed = parse_seed("--seed", batch_seed);
    if (*run_cmd) return cmd_run(run);
    if (*render_cmd) return cmd_render(render);
    if (*batch_cmd) return cmd_batch(batch);
    if (*stats_cmd) return cmd_stats(stats);
    if (*vision_cmd) return cmd_vision(vision);
    if (*gaitgen_cmd) return cmd_gaitgen(gaitgen);
    if (*check_cmd) return cmd_fsm_check(table);
    if (*fsm_run_cmd) return cmd_fsm_run(table, word, fsm_json);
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
  return 2;
}
