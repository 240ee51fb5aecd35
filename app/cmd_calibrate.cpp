// spotkick calibrate: colour boxes from labelled images (vision/calibrate.hpp). Images come
// as IMAGE LABELS pairs (a team's venue photos, labelled with any tool) or are rendered from
// scenarios with their labels: frames every 15 ticks (0.5 s at 30 Hz) of seeded episodes of the
// scenario's own behaviour, so the kicker walks, turns and kicks through its camera's blur and
// exposure.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "app/commands.hpp"
#include "app/image_files.hpp"
#include "common/error.hpp"
#include "sim/episode/asset_dir.hpp"
#include "sim/episode/episode.hpp"
#include "vision/calibrate.hpp"

namespace spotkick::app {

namespace {

// FRAMES labelled frames of SCENARIO's episodes (seeds 1, 2, ...), one every 15 ticks.
void scenario_frames(const std::string& scenario, int frames, bool keeper_view,
                     std::vector<vision::LabeledImage>& out, std::string& colors_file) {
  const sim::EpisodeModel model = sim::EpisodeModel::load(scenario);
  if (keeper_view && model.scenario.keeper.script != sim::KeeperScript::agent)
    throw InputError(scenario + ": --view keeper needs the agent keeper (keeper.policy: agent)");
  if (colors_file.empty())
    colors_file = keeper_view ? model.scenario.keeper.colors_file : model.scenario.colors_file;
  std::unique_ptr<sim::EglContext> context = sim::EglContext::create();
  int taken = 0;
  for (std::uint64_t seed = 1; taken < frames && seed <= 1000; ++seed) {
    sim::EpisodeOptions options;
    options.labels = true;
    long long tick = 0;
    options.on_frame = [&](const sim::FrameInfo& f) {
      if (tick++ % 15 != 7 || taken >= frames) return;
      vision::LabeledImage im;
      im.name = scenario + " seed " + std::to_string(seed) + " t " + std::to_string(f.time_s);
      (keeper_view ? f.keeper_image : f.image)->copyTo(im.rgb);
      (keeper_view ? f.keeper_labels : f.labels)->copyTo(im.labels);
      out.push_back(std::move(im));
      ++taken;
    };
    sim::Episode episode(model, seed, context.get(), options);
    while (!episode.done() && taken < frames) episode.step();
  }
}

nlohmann::ordered_json quality_json(const std::vector<vision::ClassQuality>& q) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const vision::ClassQuality& c : q)
    out.push_back({{"class", c.name},
                   {"pixels", c.pixels},
                   {"strict_recall", c.strict_recall},
                   {"strict_precision", c.strict_precision},
                   {"loose_recall", c.loose_recall},
                   {"loose_precision", c.loose_precision}});
  return out;
}

void print_quality(const char* title, const std::vector<vision::ClassQuality>& q) {
  std::printf("%s\n  %-8s %9s %14s %14s %14s %14s\n", title, "class", "pixels", "strict recall",
              "strict prec.", "loose recall", "loose prec.");
  for (const vision::ClassQuality& c : q)
    std::printf("  %-8s %9lld %13.1f%% %13.1f%% %13.1f%% %13.1f%%\n", c.name.c_str(), c.pixels,
                100 * c.strict_recall, 100 * c.strict_precision, 100 * c.loose_recall,
                100 * c.loose_precision);
}

}  // namespace

int cmd_calibrate(const CalibrateArgs& args) {
  if (args.images.size() % 2 != 0)
    throw InputError("calibrate: images come in pairs, IMAGE LABELS (got " +
                     std::to_string(args.images.size()) + " paths)");
  if (args.images.empty() && args.scenarios.empty())
    throw InputError("calibrate: give IMAGE LABELS pairs or --scenario files");
  if (!args.out.empty() && std::ifstream(args.out).good() && !args.force)
    throw InputError("--out '" + args.out + "': exists (add --force to replace it)");
  std::vector<vision::LabeledImage> images;
  for (size_t i = 0; i < args.images.size(); i += 2) {
    vision::LabeledImage im;
    im.name = args.images[i];
    cv::cvtColor(read_image(args.images[i]), im.rgb, cv::COLOR_BGR2RGB);
    cv::extractChannel(read_image(args.images[i + 1]), im.labels, 2);  // red (= grey)
    if (im.rgb.size() != im.labels.size())
      throw InputError(args.images[i + 1] + ": labels are " + std::to_string(im.labels.cols) + "x" +
                       std::to_string(im.labels.rows) + " but " + args.images[i] + " is " +
                       std::to_string(im.rgb.cols) + "x" + std::to_string(im.rgb.rows));
    images.push_back(std::move(im));
  }
  std::string colors_file = args.colors;
  for (const std::string& s : args.scenarios)
    scenario_frames(s, args.frames, args.view == "keeper", images, colors_file);
  if (colors_file.empty()) colors_file = sim::asset_dir() + "/colors/default.yaml";
  const vision::ColorSpec base = vision::load_color_spec(colors_file);
  vision::CalibrationOptions options;
  options.fit_a = !args.keep_a;
  for (const std::string& pair : args.same_colour) {
    const size_t comma = pair.find(',');
    if (comma == std::string::npos || comma == 0 || comma + 1 == pair.size() ||
        pair.find(',', comma + 1) != std::string::npos)
      throw InputError("--same-colour: expected two class names as A,B, got '" + pair + "'");
    options.same_colour.emplace_back(pair.substr(0, comma), pair.substr(comma + 1));
  }
  const vision::ColorSpec fitted = vision::calibrate_colors(base, images, options);
  const std::vector<vision::ClassQuality> before = vision::evaluate_colors(base, images);
  const std::vector<vision::ClassQuality> after = vision::evaluate_colors(fitted, images);
  if (!args.out.empty()) {
    std::string comment =
        "Made by spotkick calibrate from " + std::to_string(images.size()) + " labelled images";
    for (const std::string& s : args.scenarios)
      comment += "\n  " + s + " (" + std::to_string(args.frames) + " frames)";
    for (size_t i = 0; i < args.images.size(); i += 2) comment += "\n  " + args.images[i];
    comment += "\nclasses and lambda table from " + colors_file + "; boxes hold " +
               std::to_string(options.strict_share) + " (strict) and " +
               std::to_string(options.loose_share) + " (loose) of each class's pixels.";
    for (const auto& [a, b] : options.same_colour)
      comment += "\n" + a + " and " + b +
                 " share a colour (--same-colour): neither box is cut "
                 "away from the other's pixels.";
    std::ofstream(args.out) << vision::color_spec_yaml(fitted, comment);
    vision::load_color_spec(args.out);  // what was written reads back
  }
  if (args.json) {
    nlohmann::ordered_json j;
    j["images"] = images.size();
    j["base"] = colors_file;
    j["a"] = fitted.a;
    j["before"] = quality_json(before);
    j["after"] = quality_json(after);
    std::cout << j.dump() << std::endl;
  } else {
    std::printf("%zu labelled images; a = %.2f (was %.2f)\n", images.size(), fitted.a, base.a);
    print_quality(("with " + colors_file + ":").c_str(), before);
    print_quality("with the calibrated boxes:", after);
    if (!args.out.empty()) std::printf("wrote %s\n", args.out.c_str());
  }
  return 0;
}

}  // namespace spotkick::app
