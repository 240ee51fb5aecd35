#include <chrono>
#include <cstdio>
#include <fstream>
#include <future>
#include <iostream>

#include "app/commands.hpp"
#include "app/recorder.hpp"
#include "common/error.hpp"
#include "sim/episode/episode.hpp"
#include "sim/episode/result_json.hpp"

namespace spotkick::app {

int cmd_run(const RunArgs& args) {
  // Start-up: everything before the first tick (model and colour files, colour cube, EGL
  // and driver, episode set-up), from here; the loader's share before main() is apart.
  const auto start = std::chrono::steady_clock::now();
  // The graphics driver loads (most of EGL's start, ~60 ms on llvmpipe) while the model
  // files are read. The scenario is read first so that a bad one fails before any driver
  // work; a later load error waits for the driver thread before it is reported.
  sim::load_scenario(args.scenario, args.overrides);
  std::future<std::unique_ptr<sim::EglContext>> egl = std::async(std::launch::async, [] {
    std::unique_ptr<sim::EglContext> c = sim::EglContext::create();
    c->release_current();
    return c;
  });
  const sim::EpisodeModel model = sim::EpisodeModel::load(args.scenario, args.overrides);
  std::unique_ptr<sim::EglContext> context = egl.get();
  sim::EpisodeOptions options;
  std::unique_ptr<Recorder> recorder;
  if (!args.record_dir.empty()) {
    recorder = std::make_unique<Recorder>(args.record_dir, model.scenario.camera.rate_hz,
                                          model.pipeline.spec());
    options.overview_width = Recorder::kOverviewWidth;
    options.overview_height = Recorder::kOverviewHeight;
    options.on_frame = [&](const sim::FrameInfo& f) { recorder->add(f); };
    options.keep_trace = true;  // for the agent keeper's trace
  }
  sim::Episode episode(model, args.seed, context.get(), options);
  const double startup_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  while (!episode.done()) episode.step();
  const sim::EpisodeResult result = episode.result();
  if (recorder && !result.keeper_trace.empty()) {
    // The agent keeper's automaton, one line per its camera tick (the kicker's: trace.jsonl).
    std::ofstream out(args.record_dir + "/keeper_trace.jsonl");
    for (const behavior::TraceEntry& e : result.keeper_trace)
      out << sim::trace_to_json(e).dump() << "\n";
    if (!out) throw InputError(args.record_dir + "/keeper_trace.jsonl: cannot write");
  }
  nlohmann::ordered_json j = sim::result_to_json(result);
  const sim::PhaseProfile& p = result.profile;
  const std::pair<const char*, double> phases[] = {
      {"render", p.render_s},
      {"camera", p.camera_s},
      {"vision", p.vision_s},
      {"behavior", p.behavior_s},
      {"gait", p.gait_s},
      {"keeper", p.keeper_s},
      {"physics", p.physics_s},
      {"referee", p.referee_s},
      // The agent keeper's own camera and vision (zero for a scripted keeper).
      {"keeper_render", result.keeper_profile.render_s + result.keeper_profile.camera_s},
      {"keeper_vision", result.keeper_profile.vision_s}};
  if (args.profile) {
    j["profile_s"] = nlohmann::ordered_json::object();
    for (const auto& [name, sec] : phases) j["profile_s"][name] = sec;
    j["profile_s"]["startup"] = startup_s;
    j["profile_s"]["renderer"] = context->renderer();
  }
  if (args.json) {
    std::cout << j.dump() << std::endl;
  } else {
    std::cout << result.scenario << " seed " << result.seed << ": "
              << sim::to_string(result.outcome) << " after " << result.sim_time_s << " s";
    if (result.shot.crossing)
      std::cout << ", crossing y=" << result.shot.crossing->x()
                << " z=" << result.shot.crossing->y();
    std::cout << ", shot " << result.shot.shot_speed_mps << " m/s\n";
    if (args.profile) {
      const double total = p.total_s() + result.keeper_profile.total_s();
      std::printf("start-up before the first tick: %.3f s\n", startup_s);
      std::printf("wall time per phase (%s):\n", context->renderer().c_str());
      for (const auto& [name, sec] : phases)
        std::printf("  %-9s %8.3f s  %5.1f%%\n", name, sec, total > 0 ? 100 * sec / total : 0.0);
    }
  }
  return 0;
}

}  // namespace spotkick::app
