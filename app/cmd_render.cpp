#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <iostream>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/image_files.hpp"
#include "common/error.hpp"
#include "sim/episode/episode.hpp"

namespace spotkick::app {

int cmd_render(const RenderArgs& args) {
  if (!args.out_png.empty()) check_png_output("--out", args.out_png);
  if (!args.labels_png.empty()) check_png_output("--labels", args.labels_png);
  const sim::EpisodeModel model = sim::EpisodeModel::load(args.scenario);
  std::unique_ptr<sim::EglContext> context = sim::EglContext::create();
  sim::EpisodeOptions options;
  options.max_ticks = 1;
  options.labels = !args.labels_png.empty();
  cv::Mat labels;
  nlohmann::ordered_json truth;
  cv::Mat first;
  options.on_frame = [&](const sim::FrameInfo& f) {
    f.image->copyTo(first);
    if (f.labels) f.labels->copyTo(labels);
    const Eigen::Matrix4d m = f.world_from_camera.matrix();
    nlohmann::ordered_json pose = nlohmann::ordered_json::array();
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) pose.push_back(m(r, c));
    truth["camera"] = {{"width", f.intrinsics.width},
                       {"height", f.intrinsics.height},
                       {"fx", f.intrinsics.fx},
                       {"fy", f.intrinsics.fy},
                       {"cx", f.intrinsics.cx},
                       {"cy", f.intrinsics.cy},
                       {"distortion", f.intrinsics.distortion.coefficients()},
                       {"world_from_camera", pose}};
    truth["ball"] = {{"position", {f.ball_position.x(), f.ball_position.y(), f.ball_position.z()}},
                     {"radius", model.scenario.ball.radius_m}};
    truth["keeper"] = {
        {"position", {f.keeper_position.x(), f.keeper_position.y(), f.keeper_position.z()}}};
    const sim::Scenario& s = model.scenario;
    const double px = s.goal_line_x() + 0.5 * s.goal.post_diameter_m;
    const double py = 0.5 * (s.goal.width_m + s.goal.post_diameter_m);
    truth["goal"] = {{"left_post", {px, py}}, {"right_post", {px, -py}}};
  };
  sim::run_episode(model, args.seed, *context, options);
  if (!args.out_png.empty()) {
    cv::Mat bgr;
    cv::cvtColor(first, bgr, cv::COLOR_RGB2BGR);
    write_png("--out", args.out_png, bgr);
  }
  if (!args.labels_png.empty()) write_png("--labels", args.labels_png, labels);
  if (args.json)
    std::cout << truth.dump() << std::endl;
  else
    std::cerr << "rendered " << first.cols << "x" << first.rows << " on " << context->renderer()
              << " (" << context->platform() << ")\n";
  return 0;
}

}  // namespace spotkick::app
