#include <sys/stat.h>

#include <cmath>
// `spotkick vision IMAGE`: the vision core on one image. Prints every region (kept or not)
// in class order, then raster order; with a camera, the percepts too.
//
// Colours: --colors FILE, else the scenario's colour file (--scenario), else the shipped
// colors/default.yaml (sim/episode/asset_dir.hpp: $SPOTKICK_ASSETS, the source tree, or the
// install).
//
// Camera file (--camera): a JSON object like `spotkick render --json`'s "camera":
//   {"width": 320, "height": 240, "fx": 277.1, "fy": 277.1, "cx": 159.5, "cy": 119.5,
//    "world_from_camera": [16 numbers, row-major 4x4, OpenCV camera axes]}
// Percepts are then in the frame the pose is given in (the field frame for render's output;
// give a robot-frame pose to get robot-frame percepts). The whole render output (with
// "camera" as a key) is accepted too. --scenario instead takes the head camera of the
// scenario's kicker at its start posture, in the robot frame.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "app/commands.hpp"
#include "app/image_files.hpp"
#include "app/overlay.hpp"
#include "common/error.hpp"
#include "common/input_file.hpp"
#include "common/rng.hpp"
#include "robot/gait_player.hpp"
#include "robot/kinematics.hpp"
#include "sim/episode/asset_dir.hpp"
#include "sim/episode/episode.hpp"
#include "sim/episode/scenario.hpp"
#include "vision/pipeline.hpp"

namespace spotkick::app {

namespace {

using nlohmann::ordered_json;

// The shipped default colour file (see sim/episode/asset_dir.hpp for where assets are found).
std::string default_colors() { return sim::asset_dir() + "/colors/default.yaml"; }

// A camera file (see the file comment); errors name the file and the key.
vision::CameraModel read_camera(const std::string& path) {
  check_input_file(path);
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read camera file");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not JSON: " + e.what());
  }
  if (j.contains("camera")) j = j["camera"];
  vision::CameraModel cam;
  const auto number = [&](const char* key) {
    if (!j.contains(key) || !j[key].is_number())
      throw_input_error(path, 0, key, "missing or not a number");
    return j[key].get<double>();
  };
  const auto size = [&](const char* key) {
    const double v = number(key);
    if (!(v >= 1 && v <= 16384) || v != std::floor(v))
      throw_input_error(path, 0, key,
                        "must be a whole number of pixels in 1..16384, got " + std::to_string(v));
    return static_cast<int>(v);
  };
  cam.intrinsics.width = size("width");
  cam.intrinsics.height = size("height");
  cam.intrinsics.fx = number("fx");
  cam.intrinsics.fy = number("fy");
  cam.intrinsics.cx = number("cx");
  cam.intrinsics.cy = number("cy");
  // Lens coefficients in OpenCV's order; absent: an undistorted pinhole (older files).
  if (j.contains("distortion")) {
    const nlohmann::json& d = j["distortion"];
    if (!d.is_array() || d.size() != 5)
      throw_input_error(path, 0, "distortion", "expected 5 numbers [k1, k2, p1, p2, k3]");
    double k[5];
    for (size_t i = 0; i < 5; ++i) {
      if (!d[i].is_number() || !std::isfinite(d[i].get<double>()) ||
          std::abs(d[i].get<double>()) > 2.0)
        throw_input_error(path, 0, "distortion",
                          "element " + std::to_string(i) + " is not a number in -2..2");
      k[i] = d[i].get<double>();
    }
    cam.intrinsics.distortion = {k[0], k[1], k[2], k[3], k[4]};
  }
  const nlohmann::json& m =
      j.contains("world_from_camera") ? j["world_from_camera"] : nlohmann::json();
  if (!m.is_array() || m.size() != 16)
    throw_input_error(path, 0, "world_from_camera", "expected 16 numbers (row-major 4x4)");
  Eigen::Matrix4d pose;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      if (!m[4 * r + c].is_number())
        throw_input_error(path, 0, "world_from_camera", "not a number");
      pose(r, c) = m[4 * r + c].get<double>();
    }
  cam.parent_from_camera.matrix() = pose;
  return cam;
}

// The head camera of SCENARIO's kicker at its start posture, in the robot frame.
vision::CameraModel scenario_camera(const sim::Scenario& s) {
  const robot::RobotModel kicker = robot::RobotModel::load(s.kicker.urdf);
  const robot::GaitPlayer gait(kicker, s.kicker.gait, s.kicker.start, Rng::split(1, "gait_slip"));
  const std::vector<Eigen::Isometry3d> links =
      robot::forward_kinematics(kicker, gait.joint_angles(), gait.robot_from_root());
  vision::CameraModel cam;
  cam.intrinsics = s.camera.intrinsics();
  cam.parent_from_camera = sim::optical_from_link_pose(links[kicker.link_index("camera")]);
  return cam;
}

ordered_json xy(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

ordered_json percepts_json(const vision::Percepts& p) {
  using vision::SeenStatus;
  const auto seen = [](SeenStatus s) { return s == SeenStatus::seen; };
  ordered_json ball = {{"seen", seen(p.ball.status)}};
  if (seen(p.ball.status)) {
    ball["position_m"] = xy(p.ball.position_m);
    ball["image_center_px"] = xy(p.ball.image_center_px);
    ball["image_radius_px"] = p.ball.image_radius_px;
    ball["confidence"] = p.ball.confidence;
  }
  ordered_json goal = ordered_json::object();
  if (seen(p.goal.left_post)) goal["left_post_m"] = xy(p.goal.left_post_m);
  if (seen(p.goal.right_post)) goal["right_post_m"] = xy(p.goal.right_post_m);
  if (seen(p.goal.unknown_post)) goal["unknown_post_m"] = xy(p.goal.unknown_post_m);
  ordered_json keeper = {{"seen", seen(p.keeper.status)}};
  if (seen(p.keeper.status)) {
    keeper["position_m"] = xy(p.keeper.position_m);
    keeper["half_width_m"] = p.keeper.half_width_m;
  }
  return {{"ball", ball}, {"goal", goal}, {"keeper", keeper}};
}

// The same content as --json, for people: one row per region, then the percepts.
std::string readable_table(const std::string& image, const cv::Mat& rgb,
                           const vision::VisionResult& result, const vision::ColorSpec& spec,
                           bool with_percepts) {
  std::ostringstream out;
  int kept = 0;
  for (const vision::Region& r : result.regions) kept += r.kept;
  out << image << ": " << rgb.cols << "x" << rgb.rows << ", " << result.regions.size()
      << " regions, " << kept << " kept\n";
  char buf[200];
  std::snprintf(buf, sizeof buf, "%-10s %-4s %8s %8s %7s  %-21s %s\n", "class", "kept", "n_loose",
                "n_strict", "lambda", "bbox x0,y0-x1,y1", "centroid");
  out << buf;
  for (const vision::Region& r : result.regions) {
    std::snprintf(buf, sizeof buf, "%-10s %-4s %8d %8d %7.3f  %4d,%-4d - %4d,%-4d  %.1f,%.1f\n",
                  spec.classes[r.class_index].name.c_str(), r.kept ? "yes" : "no", r.n_loose,
                  r.n_strict, r.lambda, r.x0, r.y0, r.x1, r.y1, r.cx, r.cy);
    out << buf;
  }
  if (!with_percepts) {
    out << "(no --camera or --scenario: no percepts)\n";
    return out.str();
  }
  const vision::Percepts& p = result.percepts;
  const auto seen = [](vision::SeenStatus st) { return st == vision::SeenStatus::seen; };
  const auto at = [&](const Eigen::Vector2d& v) {
    std::snprintf(buf, sizeof buf, "(%.3f, %.3f) m", v.x(), v.y());
    return std::string(buf);
  };
  out << "ball:   " << (seen(p.ball.status) ? "seen at " + at(p.ball.position_m) : "not seen")
      << "\n";
  out << "keeper: " << (seen(p.keeper.status) ? "seen at " + at(p.keeper.position_m) : "not seen")
      << "\n";
  out << "posts: ";
  if (seen(p.goal.left_post)) out << " left " << at(p.goal.left_post_m);
  if (seen(p.goal.right_post)) out << " right " << at(p.goal.right_post_m);
  if (seen(p.goal.unknown_post)) out << " unknown side " << at(p.goal.unknown_post_m);
  if (!seen(p.goal.left_post) && !seen(p.goal.right_post) && !seen(p.goal.unknown_post))
    out << " none seen";
  out << "\n";
  return out.str();
}

}  // namespace

int cmd_vision(const VisionArgs& args) {
  if (!args.camera.empty() && !args.scenario.empty())
    throw InputError("vision: give --camera or --scenario, not both (both name a camera)");
  if (!args.overlay_png.empty()) check_png_output("--overlay", args.overlay_png);
  std::optional<sim::Scenario> scenario;
  if (!args.scenario.empty()) scenario = sim::load_scenario(args.scenario);
  const std::string colors = !args.colors.empty() ? args.colors
                             : scenario           ? scenario->colors_file
                                                  : default_colors();
  vision::SceneGeometry geometry;
  if (scenario) geometry.ball_radius_m = scenario->ball.radius_m;
  const vision::Pipeline pipeline(vision::load_color_spec(colors), geometry);

  cv::Mat bgr = read_image(args.image);
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);

  std::optional<vision::CameraModel> camera;
  if (!args.camera.empty())
    camera = read_camera(args.camera);
  else if (scenario)
    camera = scenario_camera(*scenario);
  if (camera && (camera->intrinsics.width != rgb.cols || camera->intrinsics.height != rgb.rows))
    throw InputError(args.image + ": image is " + std::to_string(rgb.cols) + "x" +
                     std::to_string(rgb.rows) + " but the camera is " +
                     std::to_string(camera->intrinsics.width) + "x" +
                     std::to_string(camera->intrinsics.height));

  const vision::VisionResult result =
      pipeline.process(rgb, camera ? *camera : vision::CameraModel{}, 0.0);
  const vision::ColorSpec& spec = pipeline.spec();

  if (!args.overlay_png.empty()) {
    draw_regions(bgr, result.regions, spec);
    write_png("--overlay", args.overlay_png, bgr);
  }

  if (args.json) {
    ordered_json regions = ordered_json::array();
    for (const vision::Region& r : result.regions)
      regions.push_back({{"class", spec.classes[r.class_index].name},
                         {"n_loose", r.n_loose},
                         {"n_strict", r.n_strict},
                         {"lambda", r.lambda},
                         {"kept", r.kept},
                         {"bbox", {r.x0, r.y0, r.x1, r.y1}},
                         {"centroid", {r.cx, r.cy}}});
    ordered_json out = {{"width", rgb.cols}, {"height", rgb.rows}, {"regions", regions}};
    if (camera) out["percepts"] = percepts_json(result.percepts);
    std::cout << out.dump() << std::endl;
  } else {
    std::cout << readable_table(args.image, rgb, result, spec, camera.has_value());
  }
  return 0;
}

}  // namespace spotkick::app
