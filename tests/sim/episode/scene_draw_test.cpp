#include "sim/episode/scene_draw.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "robot/kinematics.hpp"
#include "tests/support/source_paths.hpp"

namespace spotkick::sim {
namespace {

std::vector<DrawItem> with_rgb(const std::vector<DrawItem>& items, const Eigen::Vector3f& rgb) {
  std::vector<DrawItem> out;
  for (const DrawItem& d : items)
    if (d.rgb == rgb) out.push_back(d);
  return out;
}

TEST(SceneDraw, GoalPostsStandOnThePostAxesAndTheCrossbarAtTheScenariosHeight) {
  Scenario s;
  s.goal.width_m = 2.0;
  s.goal.height_m = 0.9;
  s.goal.post_diameter_m = 0.12;
  const double r = 0.06;
  const std::vector<DrawItem> goal = with_rgb(static_scene(s), SceneColors{}.goal);
  ASSERT_EQ(goal.size(), 3u);  // two posts and the crossbar
  for (int i = 0; i < 2; ++i) {
    const DrawItem& post = goal[i];
    const Eigen::Vector2d axis = post_axis_xy(s.field, s.goal, i == 0 ? -1 : 1);
    EXPECT_EQ(post.kind, ShapeKind::cylinder);
    EXPECT_LT((post.world_from_shape.translation().head<2>() - axis).norm(), 1e-12);
    EXPECT_DOUBLE_EQ(post.size.x(), r);
    // Upright, from the ground to the crossbar's top (height + diameter).
    EXPECT_NEAR((post.world_from_shape.linear() * Eigen::Vector3d::UnitZ()).z(), 1.0, 1e-12);
    EXPECT_NEAR(post.world_from_shape.translation().z() - 0.5 * post.size.z(), 0.0, 1e-12);
    EXPECT_NEAR(post.world_from_shape.translation().z() + 0.5 * post.size.z(), 0.9 + 0.12, 1e-12);
  }
  // Posts at x = 4.5 + r, y = +-(1.0 + r): the axes the field defines.
  EXPECT_NEAR(goal[1].world_from_shape.translation().y(), 1.06, 1e-12);
  EXPECT_NEAR(goal[0].world_from_shape.translation().x(), 4.56, 1e-12);
  const DrawItem& bar = goal[2];
  EXPECT_EQ(bar.kind, ShapeKind::cylinder);
  // Lying along y above the post axes, its lower edge at height_m, spanning both posts'
  // outer sides: width + 2 diameters.
  const Eigen::Vector3d bar_axis = bar.world_from_shape.linear() * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(std::abs(bar_axis.y()), 1.0, 1e-12);
  EXPECT_NEAR(bar.world_from_shape.translation().z() - bar.size.x(), 0.9, 1e-12);
  EXPECT_NEAR(bar.world_from_shape.translation().x(), 4.56, 1e-12);
  EXPECT_NEAR(bar.world_from_shape.translation().y(), 0.0, 1e-12);
  EXPECT_NEAR(bar.size.z(), 2.0 + 2 * 0.12, 1e-12);
}

TEST(SceneDraw, FieldLinesLieFlatOnTheCarpetWithinTheOuterLines) {
  Scenario s;
  const std::vector<DrawItem> items = static_scene(s);
  const DrawItem& carpet = items.front();
  EXPECT_EQ(carpet.rgb, SceneColors{}.field);
  EXPECT_NEAR(carpet.world_from_shape.translation().z() + 0.5 * carpet.size.z(), 0.0, 1e-12);
  EXPECT_NEAR(carpet.size.x(), 9.0 + 2.0, 1e-12);
  EXPECT_NEAR(carpet.size.y(), 6.0 + 2.0, 1e-12);
  const std::vector<DrawItem> lines = with_rgb(items, SceneColors{}.line);
  // 4 outer + halfway, 24 centre-circle chords, per end 3 goal-area lines and a 2-stroke mark.
  EXPECT_EQ(lines.size(), 5u + 24u + 2u * (3u + 2u));
  const double hx = 4.5, hy = 3.0, w = 0.05;
  bool goal_line = false;
  for (const DrawItem& l : lines) {
    ASSERT_EQ(l.kind, ShapeKind::box);
    EXPECT_NEAR(l.size.y(), w, 1e-12);
    EXPECT_NEAR(l.world_from_shape.translation().z() - 0.5 * l.size.z(), 0.0, 1e-12);  // on z = 0
    // Every corner of the painted rectangle lies within the outer lines' outer edges.
    for (double sx : {-0.5, 0.5})
      for (double sy : {-0.5, 0.5}) {
        const Eigen::Vector3d c =
            l.world_from_shape * Eigen::Vector3d(sx * l.size.x(), sy * l.size.y(), 0);
        EXPECT_LE(std::abs(c.x()), hx + w / 2 + 1e-9);
        EXPECT_LE(std::abs(c.y()), hy + w / 2 + 1e-9);
      }
    const Eigen::Vector3d dir = l.world_from_shape.linear() * Eigen::Vector3d::UnitX();
    if (std::abs(l.world_from_shape.translation().x() - hx) < 1e-9 && std::abs(dir.x()) < 1e-9)
      goal_line = std::abs(l.size.x() - (2 * hy + w)) < 1e-9;
  }
  EXPECT_TRUE(goal_line) << "no line across the field at x = 4.5";
  s.field.centre_circle_diameter_m = 0;  // no circle: no chords
  EXPECT_EQ(with_rgb(static_scene(s), SceneColors{}.line).size(), 5u + 2u * (3u + 2u));
}

TEST(SceneDraw, LightingFollowsTheProfileTableAndTheColourTemperature) {
  Scenario s;
  // assets/scenarios/README.md: ambient / diffuse per profile.
  for (const auto& [profile, ambient, diffuse] :
       {std::tuple{"uniform", 0.45f, 0.55f}, std::tuple{"bright", 0.60f, 0.70f},
        std::tuple{"dim", 0.22f, 0.28f}, std::tuple{"spot", 0.50f, 0.60f}}) {
    s.lighting.profile = profile;
    const Lighting l = make_lighting(s);
    EXPECT_FLOAT_EQ(l.ambient, ambient) << profile;
    EXPECT_FLOAT_EQ(l.diffuse, diffuse) << profile;
    EXPECT_EQ(l.tint, Eigen::Vector3f::Ones()) << profile;  // 6500 K is white
    EXPECT_FLOAT_EQ(l.spot_strength, s.lighting.profile == "spot" ? 0.5f : 0.0f) << profile;
  }
  // Spot: centred on the ball spot, down to half (1 - 0.5 * 1^2) at 4 m.
  s.ball.spot = {2.5, -0.4};
  const Lighting spot = make_lighting(s);
  EXPECT_EQ(spot.spot_center, Eigen::Vector2d(2.5, -0.4));
  EXPECT_DOUBLE_EQ(spot.spot_radius_m, 4.0);
  // The linear fit in make_lighting: redder below 6500 K, bluer above.
  s.lighting.profile = "uniform";
  s.lighting.color_temperature_k = 3000;
  Lighting l = make_lighting(s);
  EXPECT_EQ(l.tint.x(), 1.0f);
  EXPECT_NEAR(l.tint.y(), 1 - 0.00006 * 3500, 1e-6);  // 0.79
  EXPECT_NEAR(l.tint.z(), 1 - 0.00014 * 3500, 1e-6);  // 0.51
  s.lighting.color_temperature_k = 10000;
  l = make_lighting(s);
  EXPECT_NEAR(l.tint.x(), 1 - 0.00004 * 3500, 1e-6);  // 0.86
  EXPECT_NEAR(l.tint.y(), 1 - 0.00002 * 3500, 1e-6);  // 0.93
  EXPECT_EQ(l.tint.z(), 1.0f);
}

TEST(SceneDraw, DrawListPutsTheBallAndEveryLinkVisualAtTheGivenPoses) {
  Scenario s;
  s.lighting.profile = "dim";
  const robot::RobotModel m =
      robot::RobotModel::load(std::string(SPOTKICK_SOURCE_DIR) + "/assets/robot/kicker.urdf");
  robot::JointAngles q(m.joints().size(), 0.0);
  q[m.joint_index("r_knee")] = 0.7;
  q[m.joint_index("head_pan")] = -0.4;
  Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
  root.translation() << 2.0, 0.3, 0.30;
  root.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const std::vector<Eigen::Isometry3d> kicker = robot::forward_kinematics(m, q, root);
  Eigen::Isometry3d keeper_root = Eigen::Isometry3d::Identity();
  keeper_root.translation() << 4.4, -0.2, 0.30;
  const std::vector<Eigen::Isometry3d> keeper = robot::forward_kinematics(m, q, keeper_root);
  const std::vector<DrawItem> fixed = static_scene(s);
  DynamicScene d;
  d.ball_position = {3.1, 0.2, 0.07};
  d.model = &m;
  d.kicker_links = &kicker;
  d.skip_link = m.link_index("head");
  d.keeper_links = &keeper;
  const DrawList list = build_draw_list(s, fixed, d);
  EXPECT_EQ(list.light.ambient, 0.22f);  // the scenario's (dim) light
  EXPECT_EQ(list.light.diffuse, 0.28f);
  // Static items first, then the ball, the kicker without its head, the keeper.
  const DrawItem& ball = list.items.at(fixed.size());
  EXPECT_EQ(ball.kind, ShapeKind::sphere);
  EXPECT_EQ(ball.size.x(), s.ball.radius_m);
  EXPECT_EQ(Eigen::Vector3d(ball.world_from_shape.translation()), d.ball_position);
  EXPECT_EQ(ball.rgb, SceneColors{}.ball);
  size_t at = fixed.size() + 1;
  for (const auto* links : {&kicker, &keeper}) {
    for (size_t i = 0; i < m.links().size(); ++i) {
      if (links == &kicker && static_cast<int>(i) == d.skip_link) continue;
      for (const robot::Shape& v : m.links()[i].visuals) {
        ASSERT_LT(at, list.items.size());
        const DrawItem& item = list.items[at++];
        const Eigen::Isometry3d want = (*links)[i] * v.link_from_shape;
        EXPECT_LT((item.world_from_shape.matrix() - want.matrix()).norm(), 1e-12)
            << m.links()[i].name;
        EXPECT_EQ(item.kind,
                  v.type == robot::ShapeType::box ? ShapeKind::box : ShapeKind::cylinder);
        EXPECT_EQ(item.size, v.size);
        EXPECT_EQ(item.rgb, links == &kicker ? v.rgb : SceneColors{}.keeper) << m.links()[i].name;
      }
    }
  }
  EXPECT_EQ(at, list.items.size());
  // No keeper links: no keeper items.
  size_t visuals = 0;
  for (const robot::Link& l : m.links()) visuals += l.visuals.size();
  d.keeper_links = nullptr;
  EXPECT_EQ(build_draw_list(s, fixed, d).items.size(), list.items.size() - visuals);
  // The shadows: the ball's cast along the sun from its centre's height, then for each robot
  // one under each of its two lowest links and one cast from its links' mean.
  const std::vector<GroundShadow>& shadows = list.look.shadows;
  ASSERT_EQ(shadows.size(), 7u);
  const Eigen::Vector3d l = list.light.to_sun.normalized();
  const Eigen::Vector2d ball_shadow = d.ball_position.head<2>() - 0.07 * l.head<2>() / l.z();
  EXPECT_LT((shadows[0].center - ball_shadow).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(shadows[0].radius_m, 1.3 * s.ball.radius_m);
  for (int robot = 0; robot < 2; ++robot) {
    const std::vector<Eigen::Isometry3d>& links = robot == 0 ? kicker : keeper;
    std::vector<double> z;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Eigen::Isometry3d& t : links)
      z.push_back(t.translation().z()), mean += t.translation();
    mean /= static_cast<double>(links.size());
    std::sort(z.begin(), z.end());
    for (int k = 0; k < 2; ++k) {
      const GroundShadow& foot = shadows[1 + 3 * robot + k];
      bool under_a_lowest_link = false;
      for (const Eigen::Isometry3d& t : links)
        under_a_lowest_link |=
            t.translation().z() <= z[1] && (t.translation().head<2>() - foot.center).norm() < 1e-12;
      EXPECT_TRUE(under_a_lowest_link) << robot << " " << k;
    }
    const Eigen::Vector2d body = mean.head<2>() - mean.z() * l.head<2>() / l.z();
    EXPECT_LT((shadows[3 + 3 * robot].center - body).norm(), 1e-12) << robot;
  }
  // No field look (the plain look, or label colours): no shadows.
  s.scene.realistic = false;
  EXPECT_FALSE(build_draw_list(s, fixed, d).look.enabled);
  EXPECT_TRUE(build_draw_list(s, fixed, d).look.shadows.empty());
}

// The realistic look adds the venue around the carpet (nothing of it on the field inside
// the lines; the carpet is turf and the lines paint under either look: the draw list's look
// decides); the plain look is the field alone; label colours draw the venue as background (0) and
// turn the look off.
TEST(SceneDraw, TheRealisticLookPutsAVenueAroundTheFieldAndTheLabelsSeeItAsBackground) {
  Scenario s;
  s.scene.realistic = false;
  const std::vector<DrawItem> plain = static_scene(s);  // materials too: the look is off there
  s.scene.realistic = true;
  const std::vector<DrawItem> real = static_scene(s);
  ASSERT_GT(real.size(), plain.size() + 20);  // boards, walls, floor, six people, the cone
  EXPECT_EQ(real[0].material, Material::turf);
  size_t painted = 0;
  for (size_t i = 0; i < plain.size(); ++i) {
    EXPECT_EQ(real[i].rgb, plain[i].rgb);  // the field itself is unchanged
    EXPECT_EQ(real[i].material, plain[i].material);
    painted += real[i].material == Material::paint;
    EXPECT_EQ(real[i].material == Material::paint, real[i].rgb == SceneColors{}.line) << i;
  }
  EXPECT_EQ(painted, with_rgb(plain, SceneColors{}.line).size());
  const double hx = 0.5 * s.field.length_m, hy = 0.5 * s.field.width_m;
  bool orange = false;
  for (size_t i = plain.size(); i < real.size(); ++i) {
    const Eigen::Vector3d c = real[i].world_from_shape.translation();
    EXPECT_TRUE(std::abs(c.x()) > hx || std::abs(c.y()) > hy || c.z() < -0.02) << i;
    EXPECT_EQ(real[i].material, Material::plain);
    orange |= real[i].rgb.x() > 0.9f && real[i].rgb.y() < 0.5f && real[i].rgb.z() < 0.1f;
  }
  EXPECT_TRUE(orange);  // the cone of the ball's hue
  s.scene.venue = false;
  EXPECT_EQ(static_scene(s).size(), plain.size());
  s.scene.venue = true;
  const SceneColors labels = label_colors({"field", "line", "ball", "goal", "keeper"});
  const std::vector<DrawItem> labelled = static_scene(s, labels);
  for (size_t i = plain.size(); i < labelled.size(); ++i)
    EXPECT_EQ(labelled[i].rgb, Eigen::Vector3f::Zero()) << i;
  EXPECT_FALSE(surface_look(s, labels).enabled);
  EXPECT_TRUE(surface_look(s, SceneColors{}).enabled);
  EXPECT_EQ(surface_look(s, SceneColors{}).worn_rgb, SceneColors{}.field);
}

TEST(SceneDraw, WhiteGoalsAreTheLinesWhite) {
  Scenario s;
  EXPECT_EQ(scene_colors(s).goal, SceneColors{}.goal);
  s.scene.white_goals = true;
  EXPECT_EQ(scene_colors(s).goal, SceneColors{}.line);
  EXPECT_EQ(with_rgb(static_scene(s, scene_colors(s)), SceneColors{}.line).size(),
            with_rgb(static_scene(s), SceneColors{}.line).size() + 3);  // two posts, one bar
}

}  // namespace
}  // namespace spotkick::sim
