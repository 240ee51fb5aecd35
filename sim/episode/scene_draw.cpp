#include "sim/episode/scene_draw.hpp"

#include "sim/camera/illuminant.hpp"

#include <algorithm>
#include <cmath>

namespace spotkick::sim {

namespace {

constexpr double kLineHeight = 0.002;  // lines sit this high above the carpet top (z = 0)

DrawItem box(const Eigen::Vector3d& size, const Eigen::Vector3d& centre, const Eigen::Vector3f& rgb,
             double yaw = 0.0) {
  DrawItem d;
  d.kind = ShapeKind::box;
  d.size = size;
  d.world_from_shape.translation() = centre;
  d.world_from_shape.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  d.rgb = rgb;
  return d;
}

// A painted line segment from A to B on the carpet.
DrawItem line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width,
              const Eigen::Vector3f& rgb) {
  const Eigen::Vector2d d = b - a;
  const Eigen::Vector2d c = 0.5 * (a + b);
  return box({d.norm() + width, width, kLineHeight}, {c.x(), c.y(), kLineHeight / 2}, rgb,
             std::atan2(d.y(), d.x()));
}

DrawItem cylinder(double radius, double length, const Eigen::Isometry3d& pose,
                  const Eigen::Vector3f& rgb) {
  DrawItem d;
  d.kind = ShapeKind::cylinder;
  d.size = {radius, radius, length};
  d.world_from_shape = pose;
  d.rgb = rgb;
  return d;
}

// Every visual of MODEL at WORLD_FROM_LINK except link SKIP, in its own colour or in RGB.
void append_robot(const robot::RobotModel& model,
                  const std::vector<Eigen::Isometry3d>& world_from_link, int skip,
                  const Eigen::Vector3f* rgb, DrawList& list) {
  const auto& links = model.links();
  for (size_t i = 0; i < links.size(); ++i) {
    if (static_cast<int>(i) == skip) continue;
    for (const robot::Shape& v : links[i].visuals) {
      DrawItem item;
      item.kind = v.type == robot::ShapeType::box      ? ShapeKind::box
                  : v.type == robot::ShapeType::sphere ? ShapeKind::sphere
                                                       : ShapeKind::cylinder;
      item.size = v.size;
      item.world_from_shape = world_from_link[i] * v.link_from_shape;
      item.rgb = rgb ? *rgb : v.rgb;
      list.items.push_back(item);
    }
  }
}

}  // namespace

Lighting make_lighting(const Scenario& s) {
  Lighting l;
  const std::string& p = s.lighting.profile;
  if (p == "bright") {
    l.ambient = 0.60f;
    l.diffuse = 0.70f;
  } else if (p == "dim") {
    l.ambient = 0.22f;
    l.diffuse = 0.28f;
  } else if (p == "spot") {
    l.ambient = 0.50f;
    l.diffuse = 0.60f;
    l.spot_center = s.ball.spot;
    l.spot_radius_m = 4.0;
    l.spot_strength = 0.5f;
  }
  const cv::Vec3d tint = illuminant_rgb(s.lighting.color_temperature_k);
  l.tint = Eigen::Vector3f(static_cast<float>(tint[0]), static_cast<float>(tint[1]),
                           static_cast<float>(tint[2]));
  return l;
}

std::vector<DrawItem> static_scene(const Scenario& s, const SceneColors& c) {
  std::vector<DrawItem> items;
  const FieldDef& f = s.field;
  const double hx = 0.5 * f.length_m, hy = 0.5 * f.width_m, w = f.line_width_m;
  // Carpet with its top face at z = 0.
  items.push_back(
      box({f.length_m + 2 * f.border_m, f.width_m + 2 * f.border_m, 0.02}, {0, 0, -0.01}, c.field));
  // Outer lines, halfway line.
  items.push_back(line({-hx, -hy}, {hx, -hy}, w, c.line));
  items.push_back(line({-hx, hy}, {hx, hy}, w, c.line));
  items.push_back(line({-hx, -hy}, {-hx, hy}, w, c.line));
  items.push_back(line({hx, -hy}, {hx, hy}, w, c.line));
  items.push_back(line({0, -hy}, {0, hy}, w, c.line));
  // Centre circle as 24 chords.
  const double rc = 0.5 * f.centre_circle_diameter_m;
  for (int i = 0; rc > 0 && i < 24; ++i) {
    const double a0 = 2 * M_PI * i / 24, a1 = 2 * M_PI * (i + 1) / 24;
    items.push_back(line({rc * std::cos(a0), rc * std::sin(a0)},
                         {rc * std::cos(a1), rc * std::sin(a1)}, w, c.line));
  }
  // Goal areas and penalty marks at both ends.
  for (double side : {-1.0, 1.0}) {
    const double gx = side * hx, ax = side * (hx - f.goal_area_depth_m);
    const double ay = 0.5 * f.goal_area_width_m;
    if (f.goal_area_depth_m > 0 && ay > 0) {
      items.push_back(line({ax, -ay}, {ax, ay}, w, c.line));
      items.push_back(line({gx, -ay}, {ax, -ay}, w, c.line));
      items.push_back(line({gx, ay}, {ax, ay}, w, c.line));
    }
    const double px = side * (hx - f.penalty_mark_m);
    items.push_back(line({px - 0.05, 0}, {px + 0.05, 0}, w, c.line));
    items.push_back(line({px, -0.05}, {px, 0.05}, w, c.line));
  }
  // The attacked goal: posts and crossbar (yellow), behind the goal line.
  const double gx = hx, r = 0.5 * s.goal.post_diameter_m;
  const double top = s.goal.height_m + s.goal.post_diameter_m;
  for (int side : {-1, 1}) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.translation() << post_axis_xy(s.field, s.goal, side), 0.5 * top;
    items.push_back(cylinder(r, top, p, c.goal));
  }
  Eigen::Isometry3d bar = Eigen::Isometry3d::Identity();
  bar.translation() = Eigen::Vector3d(gx + r, 0, s.goal.height_m + r);
  bar.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  items.push_back(cylinder(r, s.goal.width_m + 4 * r, bar, c.goal));
  return items;
}

SceneColors label_colors(const std::vector<std::string>& class_names) {
  const auto label = [&](const char* name) {
    for (size_t i = 0; i < class_names.size(); ++i)
      if (class_names[i] == name)
        return Eigen::Vector3f(static_cast<float>(i + 1) / 255.0f, 0.0f, 0.0f);
    return Eigen::Vector3f(0.0f, 0.0f, 0.0f);
  };
  SceneColors c;
  c.field = label("field");
  c.line = label("line");
  c.ball = label("ball");
  c.goal = label("goal");
  c.keeper = label("keeper");
  c.kicker = Eigen::Vector3f(0.0f, 0.0f, 0.0f);
  return c;
}

Lighting flat_lighting() {
  Lighting l;
  l.ambient = 1.0f;
  l.diffuse = 0.0f;
  l.spot_strength = 0.0f;
  l.tint = Eigen::Vector3f::Ones();
  return l;
}

DrawList build_draw_list(const Scenario& s, const std::vector<DrawItem>& static_items,
                         const DynamicScene& d, const SceneColors& c) {
  DrawList list;
  list.light = make_lighting(s);
  list.items = static_items;
  list.static_count = static_items.size();
  DrawItem ball;
  ball.kind = ShapeKind::sphere;
  ball.size = Eigen::Vector3d::Constant(s.ball.radius_m);
  ball.world_from_shape.translation() = d.ball_position;
  ball.rgb = c.ball;
  list.items.push_back(ball);
  if (d.model && d.kicker_links)
    append_robot(*d.model, *d.kicker_links, d.skip_link, c.kicker ? &*c.kicker : nullptr, list);
  if (d.model && d.keeper_links && !d.keeper_links->empty())
    append_robot(*d.model, *d.keeper_links, -1, &c.keeper, list);
  return list;
}

}  // namespace spotkick::sim
