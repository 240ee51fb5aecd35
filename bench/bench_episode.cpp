// Episode speed: real-time factor of one episode (320x240 head camera at 30 Hz, one
// thread) with the wall time split by phase, for the ideal camera, the shipped realistic one
// and the realistic one less each feature (docs/perception.md, cost of each feature); and
// batch throughput with 1 and 2 jobs, as threads and as worker processes. The baselines
// printed beside them: real time (factor 1) and the ideal camera's episode for the episodes,
// the 1-job batch for the 2-job batches.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <string>

#include "sim/batch/batch.hpp"
#include "sim/episode/episode.hpp"
#include "tests/support/source_paths.hpp"

namespace {

const std::string kScenario = std::string(SPOTKICK_SOURCE_DIR) + "/assets/scenarios/default.yaml";

// The default scenario with its camera changed: the ideal camera (the baseline every
// realism feature is priced against, in the same run; its look is the plain one), the
// shipped realistic camera, and the realistic camera with one feature turned off (what that
// feature costs) or JPEG on; then two take the field look's parts away; the last two put
// the scripted diving keeper and the agent keeper (a second camera per tick) side by side.
struct CameraVariant {
  const char* name;
  const char* camera;        // the scenario's camera: section
  const char* scene = "{}";  // and its scene: section
  const char* keeper = "{script: sway, amplitude_m: 0.5, period_s: 5.0}";
};
const std::string kKeeperColors = std::string(SPOTKICK_SOURCE_DIR) + "/assets/colors/keeper.yaml";
constexpr CameraVariant kVariants[] = {
    {"ideal (baseline)", "{model: ideal}"},
    {"realistic (shipped)", "{}"},
    {"realistic, no lens", "{distortion: [0, 0, 0, 0, 0], render_scale: 1.0}"},
    {"realistic, lens rendered at full focal length", "{render_scale: 1.0}"},
    {"realistic, 1 sub-frame (no blur, no rolling shutter)", "{subframes: 1}"},
    {"realistic, 3 sub-frames", "{subframes: 3}"},
    {"realistic, no auto white balance", "{auto_white_balance: false}"},
    {"realistic + JPEG q80", "{jpeg_quality: 80}"},
    {"realistic, plain look (no turf, venue, shadows)", "{}", "{look: plain}"},
    {"realistic, no venue", "{}", "{venue: false}"},
    {"realistic, scripted dive keeper", "{}", "{}",
     "{script: dive, reaction_delay_s: 0.2, reaction_jitter_s: 0.05, dive_speed_mps: 1.2}"},
    {"realistic, agent keeper (its own camera at 30 Hz)", "{}", "{}", "{policy: agent, colors: @}"},
};

std::string variant_file(int v) {
  const std::string path = "/tmp/spotkick_bench_camera_" + std::to_string(v) + ".yaml";
  std::string keeper = kVariants[v].keeper;
  if (const size_t at = keeper.find('@'); at != std::string::npos)
    keeper.replace(at, 1, kKeeperColors);
  std::ofstream(path) << "name: default\nkeeper: " << keeper << "\n"
                      << "camera: " << kVariants[v].camera << "\nscene: " << kVariants[v].scene
                      << "\n";
  return path;
}

void BM_Episode(benchmark::State& state) {
  const int v = static_cast<int>(state.range(0));
  state.SetLabel(kVariants[v].name);
  const spotkick::sim::EpisodeModel model = spotkick::sim::EpisodeModel::load(variant_file(v));
  auto context = spotkick::sim::EglContext::create();
  double sim_s = 0, wall_s = 0;
  spotkick::sim::PhaseProfile total;
  double keeper_camera_s = 0;  // the agent keeper's render and sensor
  std::uint64_t seed = 1;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const spotkick::sim::EpisodeResult r = spotkick::sim::run_episode(model, seed++, *context);
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    sim_s += r.sim_time_s;
    total.render_s += r.profile.render_s;
    total.camera_s += r.profile.camera_s;
    total.vision_s += r.profile.vision_s;
    total.behavior_s += r.profile.behavior_s;
    total.gait_s += r.profile.gait_s;
    total.keeper_s += r.profile.keeper_s;
    total.physics_s += r.profile.physics_s;
    total.referee_s += r.profile.referee_s;
    keeper_camera_s += r.keeper_profile.render_s + r.keeper_profile.camera_s;
  }
  state.counters["real_time_factor"] = sim_s / wall_s;
  state.counters["baseline_real_time"] = 1.0;
  state.counters["render_pct"] = 100 * total.render_s / wall_s;
  state.counters["camera_pct"] = 100 * total.camera_s / wall_s;
  state.counters["vision_pct"] = 100 * total.vision_s / wall_s;
  state.counters["physics_pct"] = 100 * total.physics_s / wall_s;  // Bullet substeps only
  const double ticks = sim_s * 30.0;
  state.counters["ms_per_tick"] = 1000 * wall_s / ticks;
  state.counters["ms_per_tick_render"] = 1000 * total.render_s / ticks;
  state.counters["ms_per_tick_camera"] = 1000 * total.camera_s / ticks;
  state.counters["ms_per_tick_vision"] = 1000 * total.vision_s / ticks;
  state.counters["ms_per_tick_keeper_camera"] = 1000 * keeper_camera_s / ticks;
}
BENCHMARK(BM_Episode)->DenseRange(0, 11)->Unit(benchmark::kMillisecond)->Iterations(4);

/// Batch of 16 episodes with JOBS workers, threads or (PROCESSES) copies of the spotkick
/// program started as batch-workers (what `spotkick batch` uses for --jobs > 1).
void batch(benchmark::State& state, bool processes) {
  const int jobs = static_cast<int>(state.range(0));
  const long long episodes = 16;
  double wall_s = 0;
  int run = 0;
  for (auto _ : state) {
    spotkick::sim::BatchOptions opt;
    opt.scenario_files = {kScenario};
    opt.episodes = episodes;
    opt.jobs = jobs;
    if (processes)
      opt.worker_command = {SPOTKICK_BIN, "batch-worker", "--seed", "1", "--", kScenario};
    opt.out_dir = "/tmp/spotkick_bench_batch_" + std::to_string(jobs) + "_" + std::to_string(run++);
    std::system(("rm -rf " + opt.out_dir).c_str());
    const auto t0 = std::chrono::steady_clock::now();
    spotkick::sim::run_batch(opt);
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::system(("rm -rf " + opt.out_dir).c_str());
  }
  state.counters["episodes_per_s"] = episodes * state.iterations() / wall_s;
  state.counters["episodes_per_s_per_job"] = episodes * state.iterations() / wall_s / jobs;
}
/// Threads; one job is the baseline of both.
void BM_Batch(benchmark::State& state) { batch(state, false); }
void BM_BatchProcesses(benchmark::State& state) { batch(state, true); }
BENCHMARK(BM_Batch)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_BatchProcesses)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
