#include "sim/episode/scene_draw.hpp"

#include "sim/camera/illuminant.hpp"

#include <algorithm>
#include <array>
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

// An upright cylinder standing on z = BASE at XY.
DrawItem upright(double radius, double base, double length, const Eigen::Vector2d& xy,
                 const Eigen::Vector3f& rgb) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() << xy, base + 0.5 * length;
  return cylinder(radius, length, p, rgb);
}

// The venue around the field: what a head camera sees beyond the carpet in a hall. A fixed
// layout relative to the field (no randomness: every episode sees the same hall), with
// colours picked to test the colour classes: white, red and blue boards, a grey-beige wall,
// spectators with skin tones and shirts (one yellow, the goal's hue), and an orange cone of
// the ball's hue beside the goal, on the carpet border.
void append_venue(const Scenario& s, const SceneColors& c, std::vector<DrawItem>& items) {
  const FieldDef& f = s.field;
  const double ex = 0.5 * f.length_m + f.border_m, ey = 0.5 * f.width_m + f.border_m;
  const auto rgb = [&](float r, float g, float b) {
    return c.venue ? *c.venue : Eigen::Vector3f(r, g, b);
  };
  const std::array<Eigen::Vector3f, 4> boards = {rgb(0.90f, 0.90f, 0.88f), rgb(0.08f, 0.15f, 0.45f),
                                                 rgb(0.70f, 0.08f, 0.08f),
                                                 rgb(0.35f, 0.35f, 0.37f)};
  constexpr double kBoardHeight = 0.5, kBoardThick = 0.04, kPanel = 2.0;
  int k = 0;
  // Behind the attacked goal, then along both touch lines' half of the attacked end.
  for (double y = -ey; y < ey - 1e-9; y += kPanel, ++k) {
    const double len = std::min(kPanel, ey - y);
    items.push_back(box({kBoardThick, len, kBoardHeight},
                        {ex + 0.5 * kBoardThick, y + 0.5 * len, 0.5 * kBoardHeight},
                        boards[static_cast<size_t>(k) % boards.size()]));
  }
  for (int side : {-1, 1})
    for (double x = -ex; x < ex - 1e-9; x += kPanel, ++k) {
      const double len = std::min(kPanel, ex - x);
      items.push_back(box({len, kBoardThick, kBoardHeight},
                          {x + 0.5 * len, side * (ey + 0.5 * kBoardThick), 0.5 * kBoardHeight},
                          boards[static_cast<size_t>(k) % boards.size()]));
    }
  // Walls: 3 m behind the boards, 3 m high; the floor between them.
  constexpr double kWallGap = 3.0, kWallHeight = 3.0;
  const Eigen::Vector3f wall = rgb(0.55f, 0.52f, 0.47f), floor = rgb(0.30f, 0.30f, 0.32f);
  const double wx = ex + kWallGap, wy = ey + kWallGap;
  items.push_back(box({0.2, 2 * wy, kWallHeight}, {wx + 0.1, 0, 0.5 * kWallHeight}, wall));
  for (int side : {-1, 1})
    items.push_back(
        box({2 * wx, 0.2, kWallHeight}, {0, side * (wy + 0.1), 0.5 * kWallHeight}, wall));
  items.push_back(box({2 * wx, 2 * wy, 0.02}, {0, 0, -0.03}, floor));  // below the carpet
  // Spectators behind the end boards: legs, shirt, head.
  struct Person {
    double x, y;
    Eigen::Vector3f shirt, skin;
  };
  const Eigen::Vector3f trousers = rgb(0.12f, 0.12f, 0.16f);
  const std::array<Person, 6> people = {{
      {ex + 1.0, -3.4, rgb(0.75f, 0.10f, 0.12f), rgb(0.87f, 0.67f, 0.53f)},
      {ex + 1.6, -1.9, rgb(0.92f, 0.92f, 0.92f), rgb(0.55f, 0.38f, 0.26f)},
      {ex + 1.2, -0.7, rgb(0.20f, 0.25f, 0.60f), rgb(0.95f, 0.80f, 0.69f)},
      {ex + 2.0, 0.6, rgb(0.93f, 0.80f, 0.12f), rgb(0.78f, 0.57f, 0.42f)},  // the yellow shirt
      {ex + 1.1, 2.0, rgb(0.40f, 0.40f, 0.42f), rgb(0.42f, 0.28f, 0.20f)},
      {ex + 1.7, 3.3, rgb(0.10f, 0.40f, 0.35f), rgb(0.90f, 0.72f, 0.60f)},
  }};
  for (const Person& p : people) {
    const Eigen::Vector2d xy(p.x, p.y);
    items.push_back(upright(0.13, 0.0, 0.85, xy, trousers));
    items.push_back(upright(0.19, 0.85, 0.60, xy, p.shirt));
    DrawItem head;
    head.kind = ShapeKind::sphere;
    head.size = Eigen::Vector3d::Constant(0.11);
    head.world_from_shape.translation() << xy, 1.58;
    head.rgb = p.skin;
    items.push_back(head);
  }
  // The orange cone (a 0.3 m training cone as two cylinders) on the border beside the goal.
  const Eigen::Vector2d cone(0.5 * f.length_m + 0.5, -(0.5 * s.goal.width_m + 1.2));
  const Eigen::Vector3f orange = rgb(1.0f, 0.40f, 0.04f);
  items.push_back(upright(0.10, 0.0, 0.15, cone, orange));
  items.push_back(upright(0.05, 0.15, 0.15, cone, orange));
}

// The ground shadow of a point at height H above XY, cast along the light's direction.
Eigen::Vector2d shadow_of(const Eigen::Vector2d& xy, double h, const Eigen::Vector3d& to_sun) {
  const Eigen::Vector3d l = to_sun.normalized();
  return l.z() > 0.05 ? Eigen::Vector2d(xy - h * l.head<2>() / l.z()) : xy;
}

// A robot's shadows: one under each of its two lowest links (the feet: a contact shadow)
// and one cast by its links' mean position (the body).
void robot_shadows(const std::vector<Eigen::Isometry3d>& links, const Eigen::Vector3d& to_sun,
                   std::vector<GroundShadow>& out) {
  if (links.empty()) return;
  std::vector<size_t> order(links.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::partial_sort(
      order.begin(), order.begin() + std::min<size_t>(2, order.size()), order.end(),
      [&](size_t a, size_t b) { return links[a].translation().z() < links[b].translation().z(); });
  for (size_t i = 0; i < std::min<size_t>(2, order.size()); ++i)
    out.push_back({links[order[i]].translation().head<2>(), 0.09});
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Isometry3d& l : links) mean += l.translation();
  mean /= static_cast<double>(links.size());
  out.push_back({shadow_of(mean.head<2>(), mean.z(), to_sun), 0.16});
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
  items.back().material = Material::turf;
  const size_t first_line = items.size();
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
  for (size_t i = first_line; i < items.size(); ++i) items[i].material = Material::paint;
  // The attacked goal: posts and crossbar, behind the goal line.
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
  if (s.scene.realistic && s.scene.venue) append_venue(s, c, items);
  return items;
}

SceneColors scene_colors(const Scenario& s) {
  SceneColors c;
  if (s.scene.white_goals) c.goal = Eigen::Vector3f(0.95f, 0.95f, 0.95f);  // as the lines
  return c;
}

SurfaceLook surface_look(const Scenario& s, const SceneColors& c) {
  SurfaceLook look;
  look.enabled = s.scene.realistic && !c.labels;
  if (!look.enabled) return look;
  const SceneDef& d = s.scene;
  look.grain = static_cast<float>(d.turf_grain);
  look.patches = static_cast<float>(d.turf_patches);
  look.stripes = static_cast<float>(d.stripe_contrast);
  look.stripe_width_m = static_cast<float>(d.stripe_width_m);
  look.line_wear = static_cast<float>(d.line_wear);
  look.worn_rgb = c.field;
  look.shadow_depth = static_cast<float>(d.shadow_depth);
  return look;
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
  c.venue = Eigen::Vector3f(0.0f, 0.0f, 0.0f);
  c.labels = true;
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
  list.look = surface_look(s, c);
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
    append_robot(*d.model, *d.keeper_links, d.keeper_skip_link, &c.keeper, list);
  if (list.look.enabled) {
    const Eigen::Vector3d& sun = list.light.to_sun;
    list.look.shadows.push_back(
        {shadow_of(d.ball_position.head<2>(), d.ball_position.z(), sun), 1.3 * s.ball.radius_m});
    if (d.kicker_links) robot_shadows(*d.kicker_links, sun, list.look.shadows);
    if (d.keeper_links) robot_shadows(*d.keeper_links, sun, list.look.shadows);
  }
  return list;
}

}  // namespace spotkick::sim
