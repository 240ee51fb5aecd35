#include <cstdio>
#include <fstream>
#include <iostream>

#include "app/commands.hpp"
#include "app/recorder.hpp"
#include "common/error.hpp"
#include "sim/episode/episode.hpp"
#include "sim/episode/result_json.hpp"

namespace spotkick::app {

int cmd_run(const RunArgs& args) {
  const sim::EpisodeModel model = sim::EpisodeModel::load(args.scenario);
  std::unique_ptr<sim::EglContext> context = sim::EglContext::create();
  sim::EpisodeOptions options;
  std::unique_ptr<Recorder> recorder;
  if (!args.record_dir.empty()) {
    recorder = std::make_unique<Recorder>(args.record_dir, model.scenario.camera.rate_hz,
                                          model.pipeline.spec());
    options.overview_width = Recorder::kOverviewWidth;
    options.overview_height = Recorder::kOverviewHeight;
    options.on_frame = [&](const sim::FrameInfo& f) { recorder->add(f); };
  }
  const sim::EpisodeResult result = sim::run_episode(model, args.seed, *context, options);
  nlohmann::ordered_json j = sim::result_to_json(result);
  const sim::PhaseProfile& p = result.profile;
  const std::pair<const char*, double> phases[] = {
      {"render", p.render_s},  {"vision", p.vision_s}, {"behavior", p.behavior_s},
      {"gait", p.gait_s},      {"keeper", p.keeper_s}, {"physics", p.physics_s},
      {"referee", p.referee_s}};
  if (args.profile) {
    j["profile_s"] = nlohmann::ordered_json::object();
    for (const auto& [name, sec] : phases) j["profile_s"][name] = sec;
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
      const double total = p.total_s();
      std::printf("wall time per phase (%s):\n", context->renderer().c_str());
      for (const auto& [name, sec] : phases)
        std::printf("  %-9s %8.3f s  %5.1f%%\n", name, sec, total > 0 ? 100 * sec / total : 0.0);
    }
  }
  return 0;
}

}  // namespace spotkick::app
