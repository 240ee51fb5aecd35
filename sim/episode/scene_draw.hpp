// Builds the GL-free draw list of the world: the static field (carpet, lines, goal) once
// per episode, and each frame the ball, the kicker's link visuals and the keeper's (the same
// model, every visual in the keeper colour).
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "robot/robot_model.hpp"
#include "sim/episode/scenario.hpp"
#include "sim/render/render_scene.hpp"

namespace spotkick::sim {

/// Albedos of the scene (the colour files in assets/colors/ are calibrated on these).
struct SceneColors {
  Eigen::Vector3f field{0.02f, 0.50f, 0.06f};
  Eigen::Vector3f line{0.95f, 0.95f, 0.95f};
  Eigen::Vector3f ball{1.0f, 0.45f, 0.05f};
  Eigen::Vector3f goal{0.95f, 0.85f, 0.10f};
  Eigen::Vector3f keeper{0.05f, 0.20f, 0.90f};
  /// The kicker's own body: its URDF colours when empty.
  std::optional<Eigen::Vector3f> kicker;
  /// Every venue item (boards, walls, spectators, the cone): their own colours when empty.
  std::optional<Eigen::Vector3f> venue;
  /// A label image's colours: the field look is off (flat labels, no texture or shadow).
  bool labels = false;
};

/// The colours of SCENARIO's scene: the defaults, with white goals when scene.goals says so.
SceneColors scene_colors(const Scenario& scenario);

/// The scene coloured by label instead of albedo, for label images: each object's colour is
/// (1 + index of its class in CLASS_NAMES) / 255 in red, 0 where no class is ("field",
/// "line", "ball", "goal", "keeper"; the kicker's body, the venue and the background are
/// 0). Goal colour and field look do not matter to a label image. Drawn
/// with flat_lighting(), every pixel's red value is its label.
SceneColors label_colors(const std::vector<std::string>& class_names);
/// Light that draws every albedo exactly: ambient 1, no sun, no spot, no tint.
Lighting flat_lighting();

/// The light of a lighting profile and colour temperature.
Lighting make_lighting(const Scenario& scenario);

/// The field look of SCENARIO (off under the plain look and for label colours); the shadows
/// are added per frame by build_draw_list.
SurfaceLook surface_look(const Scenario& scenario, const SceneColors& colors);

/// Carpet, lines and goal of SCENARIO, and the venue around them under the realistic look
/// (built once per episode).
std::vector<DrawItem> static_scene(const Scenario& scenario, const SceneColors& colors = {});

/// What moves, appended to a copy of the static items.
struct DynamicScene {
  Eigen::Vector3d ball_position = Eigen::Vector3d::Zero();
  const robot::RobotModel* model = nullptr;  ///< the humanoid both robots are
  const std::vector<Eigen::Isometry3d>* kicker_links = nullptr;
  int skip_link = -1;  ///< a kicker link not to draw (its own head, for the head camera)
  const std::vector<Eigen::Isometry3d>* keeper_links = nullptr;  ///< null or empty: no keeper
  int keeper_skip_link = -1;  ///< a keeper link not to draw (its head, for its own camera)
};

/// The full draw list for one frame; under the field look with a soft shadow under the ball
/// and under each robot's feet and body (the sun's direction of the scenario's light).
DrawList build_draw_list(const Scenario& scenario, const std::vector<DrawItem>& static_items,
                         const DynamicScene& dynamic, const SceneColors& colors = {});

}  // namespace spotkick::sim
