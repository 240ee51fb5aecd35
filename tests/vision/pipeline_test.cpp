// The whole pipeline on synthetic images: a tiny ray caster shades boxes, a sphere and the
// ground with the renderer's albedos (sim/episode/scene_draw.hpp) and uniform lighting formula
// (albedo * (0.45 + 0.55 max(0, n.l)), sun toward (-0.4, 0.3, 1)), so the percepts can be
// checked against the scene that made them. Real rendered frames: rendered_frames_test.cpp.
// The ray caster and the expected pixels use the test's own pinhole (Pinhole below), not
// vision/camera_model.*, so a bug in the camera model under test (a mirrored or flipped
// axis, a wrong focal length or principal point) cannot cancel out between the image and
// its interpretation.
#include "vision/pipeline.hpp"
#include "tests/support/source_paths.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <optional>
#include <vector>

namespace spotkick::vision {
namespace {

const Eigen::Vector3d kField(0.02, 0.50, 0.06), kBall(1.0, 0.45, 0.05), kGoal(0.95, 0.85, 0.10),
    kKeeper(0.05, 0.20, 0.90), kSky(0.55, 0.60, 0.65);

struct Box {
  Eigen::Vector3d lo, hi, albedo;
};
struct Sphere {
  Eigen::Vector3d c;
  double r;
  Eigen::Vector3d albedo;
};

struct Scene {
  std::vector<Box> boxes;
  std::optional<Sphere> ball;
};

// A pinhole written from its definition: OpenCV camera axes (x right, y down, z forward),
// square pixels, focal length f = (width / 2) / tan(hfov / 2), principal point at the image
// centre ((width - 1) / 2, (height - 1) / 2: pixel centres on integers).
struct Pinhole {
  int width = 320, height = 240;
  double hfov = 60.0 * M_PI / 180.0;
  Eigen::Vector3d right, down, forward;  // camera axes in the parent frame
  Eigen::Vector3d centre;

  double f() const { return 0.5 * width / std::tan(0.5 * hfov); }
  double cx() const { return 0.5 * (width - 1); }
  double cy() const { return 0.5 * (height - 1); }
  // Unit ray through the centre of pixel (u, v), parent frame.
  Eigen::Vector3d ray(double u, double v) const {
    return ((u - cx()) / f() * right + (v - cy()) / f() * down + forward).normalized();
  }
  // Pixel of a point in front of the camera.
  Eigen::Vector2d pixel(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d d = p - centre;
    const double z = d.dot(forward);
    return {cx() + f() * d.dot(right) / z, cy() + f() * d.dot(down) / z};
  }
  // What the pipeline is given: the camera model under test with the same pose.
  CameraModel model() const {
    CameraModel cam;
    cam.intrinsics = CameraIntrinsics::from_hfov(width, height, hfov);
    cam.parent_from_camera.linear().col(0) = right;
    cam.parent_from_camera.linear().col(1) = down;
    cam.parent_from_camera.linear().col(2) = forward;
    cam.parent_from_camera.translation() = centre;
    return cam;
  }
};

// Camera HEIGHT_M above the ground at the robot origin, turned YAW_RAD to the left of x
// and pitched PITCH_RAD down.
Pinhole camera(double height_m, double pitch_rad, double yaw_rad = 0.0) {
  Pinhole cam;
  const double cp = std::cos(pitch_rad), sp = std::sin(pitch_rad);
  const double cyaw = std::cos(yaw_rad), syaw = std::sin(yaw_rad);
  cam.forward = Eigen::Vector3d(cp * cyaw, cp * syaw, -sp);
  cam.right = Eigen::Vector3d(syaw, -cyaw, 0.0);  // horizontal, to the camera's right
  cam.down = cam.forward.cross(cam.right);        // so that right x down = forward
  cam.centre = Eigen::Vector3d(0, 0, height_m);
  return cam;
}

// Ray-box slab test; returns the distance and the outward normal.
std::optional<std::pair<double, Eigen::Vector3d>> hit_box(const Box& b, const Eigen::Vector3d& o,
                                                          const Eigen::Vector3d& d) {
  double t0 = 0, t1 = 1e9;
  int axis = -1;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (o[k] < b.lo[k] || o[k] > b.hi[k]) return std::nullopt;
      continue;
    }
    double a = (b.lo[k] - o[k]) / d[k], c = (b.hi[k] - o[k]) / d[k];
    if (a > c) std::swap(a, c);
    if (a > t0) t0 = a, axis = k;
    t1 = std::min(t1, c);
    if (t0 > t1) return std::nullopt;
  }
  if (axis < 0) return std::nullopt;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  n[axis] = d[axis] > 0 ? -1 : 1;
  return std::make_pair(t0, n);
}

// Renders SCENE through CAM with one sample per pixel centre, 8-bit RGB.
cv::Mat render(const Scene& scene, const Pinhole& cam, double light_scale = 1.0) {
  const Eigen::Vector3d to_sun = Eigen::Vector3d(-0.4, 0.3, 1.0).normalized();
  cv::Mat img(cam.height, cam.width, CV_8UC3);
  const Eigen::Vector3d o = cam.centre;
  for (int v = 0; v < img.rows; ++v)
    for (int u = 0; u < img.cols; ++u) {
      const Eigen::Vector3d d = cam.ray(u, v);
      double best = 1e9;
      Eigen::Vector3d albedo = kSky, n = Eigen::Vector3d::Zero();
      bool lit = false;
      if (d.z() < 0)
        best = -o.z() / d.z(), albedo = kField, n = Eigen::Vector3d::UnitZ(), lit = true;
      for (const Box& b : scene.boxes)
        if (const auto h = hit_box(b, o, d); h && h->first < best)
          best = h->first, albedo = b.albedo, n = h->second, lit = true;
      if (scene.ball) {
        const Eigen::Vector3d oc = o - scene.ball->c;
        const double bq = oc.dot(d), cq = oc.squaredNorm() - scene.ball->r * scene.ball->r;
        const double disc = bq * bq - cq;
        if (disc >= 0 && -bq - std::sqrt(disc) < best) {
          best = -bq - std::sqrt(disc);
          albedo = scene.ball->albedo;
          n = (o + best * d - scene.ball->c).normalized();
          lit = true;
        }
      }
      const double shade = lit ? light_scale * (0.45 + 0.55 * std::max(0.0, n.dot(to_sun))) : 1.0;
      cv::Vec3b& p = img.at<cv::Vec3b>(v, u);
      for (int k = 0; k < 3; ++k)
        p[k] = static_cast<uchar>(std::floor(255 * std::min(1.0, albedo[k] * shade) + 0.5));
    }
  return img;
}

Pipeline default_pipeline() {
  return Pipeline(load_color_spec(std::string(SPOTKICK_SOURCE_DIR) + "/assets/colors/default.yaml"),
                  SceneGeometry{});
}

TEST(Pipeline, BallComesBackWithinAFewPercent) {
  const Pipeline pipeline = default_pipeline();
  const Pinhole cam = camera(0.5, 30.0 * M_PI / 180.0);
  for (const Eigen::Vector2d& truth :
       {Eigen::Vector2d(1.5, 0.2), Eigen::Vector2d(0.9, -0.25), Eigen::Vector2d(2.5, 0.4)}) {
    Scene scene;
    scene.ball = Sphere{Eigen::Vector3d(truth.x(), truth.y(), 0.07), 0.07, kBall};
    const VisionResult out = pipeline.process(render(scene, cam), cam.model(), 1.25);
    const BallPercept& ball = out.percepts.ball;
    ASSERT_EQ(ball.status, SeenStatus::seen) << truth.transpose();
    EXPECT_LT((ball.position_m - truth).norm(), 0.03 * truth.norm()) << ball.position_m.transpose();
    // A ball left of the axis (y > 0) lies left of the image centre, and the other way.
    const Eigen::Vector2d px = cam.pixel(Eigen::Vector3d(truth.x(), truth.y(), 0.07));
    EXPECT_EQ(px.x() < cam.cx(), truth.y() > 0);
    EXPECT_LT((ball.image_center_px - px).norm(), 1.5);
    const double d = (Eigen::Vector3d(truth.x(), truth.y(), 0.07) - cam.centre).norm();
    EXPECT_NEAR(ball.image_radius_px, cam.f() * 0.07 / d, 1.5);
    EXPECT_GT(ball.confidence, 0.8);
    EXPECT_TRUE(out.percepts.verify());
    EXPECT_DOUBLE_EQ(out.percepts.time_s, 1.25);
    EXPECT_EQ(out.percepts.keeper.status, SeenStatus::not_seen);
  }
}

// The root of a decreasing or increasing F on [LO, HI] by bisection.
double solve(const std::function<double(double)>& f, double lo, double hi) {
  const bool rising = f(hi) > f(lo);
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    ((f(mid) > 0) == rising ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

// A ball cut in half by the image's left, right or bottom edge: the centroid of what is
// left is biased by half a radius, so the centre is put one radius in from the opposite,
// unclipped edge (the file comment of vision/pipeline.cpp). Off axis a sphere's image is
// an ellipse, up to 0.5 f (tan(t + a) - tan(t - a)) in radius (t: angle off axis, a: the
// ball's angular radius), hence the pixel tolerances; the position must be within 3%.
TEST(Pipeline, ABallCutByTheImageEdgeIsCentredFromItsWholeEdge) {
  const Pipeline pipeline = default_pipeline();
  const Pinhole cam = camera(0.5, 30.0 * M_PI / 180.0);
  const auto ball_at = [](double x, double y) { return Eigen::Vector3d(x, y, 0.07); };
  std::vector<Eigen::Vector3d> centres;
  for (const double u : {0.0, cam.width - 1.0})  // left edge (y > 0), right edge (y < 0)
    centres.push_back(ball_at(
        1.2, solve([&](double y) { return cam.pixel(ball_at(1.2, y)).x() - u; }, -1.5, 1.5)));
  centres.push_back(
      ball_at(solve([&](double x) { return cam.pixel(ball_at(x, 0.1)).y() - (cam.height - 1.0); },
                    0.2, 1.0),
              0.1));
  for (const Eigen::Vector3d& c : centres) {
    Scene scene;
    scene.ball = Sphere{c, 0.07, kBall};
    const VisionResult out = pipeline.process(render(scene, cam), cam.model(), 0);
    const BallPercept& ball = out.percepts.ball;
    ASSERT_EQ(ball.status, SeenStatus::seen) << c.transpose();
    const double d = (c - cam.centre).norm();
    const double t = std::acos((c - cam.centre).dot(cam.forward) / d), a = std::asin(0.07 / d);
    const double r = cam.f() * std::tan(a);  // image radius on the axis
    const double r_max = 0.5 * cam.f() * (std::tan(t + a) - std::tan(t - a));
    EXPECT_GE(ball.image_radius_px, r - 1.0) << c.transpose();
    EXPECT_LE(ball.image_radius_px, r_max + 1.0) << c.transpose();
    EXPECT_LT((ball.image_center_px - cam.pixel(c)).norm(), r_max - r + 1.0) << c.transpose();
    EXPECT_LT((ball.position_m - c.head<2>()).norm(), 0.03 * c.head<2>().norm())
        << ball.position_m.transpose() << " vs " << c.transpose();
  }
}

// Posts and crossbar 0.1 m square, goal 2.6 m wide at GOAL_X_M, keeper box in front.
Scene goal_scene(double goal_x, bool with_keeper) {
  Scene s;
  const double w = 0.05;
  s.boxes.push_back({{goal_x - w, 1.3 - w, 0}, {goal_x + w, 1.3 + w, 1.2}, kGoal});
  s.boxes.push_back({{goal_x - w, -1.3 - w, 0}, {goal_x + w, -1.3 + w, 1.2}, kGoal});
  s.boxes.push_back({{goal_x - w, -1.3 - w, 1.2 - 2 * w}, {goal_x + w, 1.3 + w, 1.2}, kGoal});
  if (with_keeper)
    s.boxes.push_back({{goal_x - 0.4, -0.45, 0}, {goal_x - 0.25, -0.15, 0.5}, kKeeper});
  return s;
}

TEST(Pipeline, GoalPostsAndKeeperInTheRobotFrame) {
  const Pipeline pipeline = default_pipeline();
  const Pinhole cam = camera(0.45, 5.0 * M_PI / 180.0);
  const VisionResult out = pipeline.process(render(goal_scene(3.5, true), cam), cam.model(), 0);
  const GoalPercept& goal = out.percepts.goal;
  ASSERT_EQ(goal.left_post, SeenStatus::seen);
  ASSERT_EQ(goal.right_post, SeenStatus::seen);
  // The foot pixel sees the near face of the post: up to one post width short.
  EXPECT_NEAR(goal.left_post_m.x(), 3.45, 0.1);
  EXPECT_NEAR(goal.left_post_m.y(), 1.3, 0.06);
  EXPECT_NEAR(goal.right_post_m.x(), 3.45, 0.1);
  EXPECT_NEAR(goal.right_post_m.y(), -1.3, 0.06);
  const KeeperPercept& keeper = out.percepts.keeper;
  ASSERT_EQ(keeper.status, SeenStatus::seen);
  EXPECT_NEAR(keeper.position_m.x(), 3.1, 0.1);  // front face at x = 3.1
  EXPECT_NEAR(keeper.position_m.y(), -0.3, 0.03);
  EXPECT_NEAR(keeper.half_width_m, 0.15, 0.03);
  EXPECT_EQ(out.percepts.ball.status, SeenStatus::not_seen);
  EXPECT_TRUE(out.percepts.verify());
}

TEST(Pipeline, AKeeperSeenInPiecesIsOneKeeperAndAFarBlueThingIsNotPartOfIt) {
  const Pipeline pipeline = default_pipeline();
  const Pinhole cam = camera(0.45, 5.0 * M_PI / 180.0);
  // A humanoid from the front at x = 3.1..3.2, centred on y = 0.2: two legs with a gap,
  // a torso on them and two arms hanging clear of the torso (separate regions in the image).
  Scene scene;
  const double x0 = 3.1, x1 = 3.2, yc = 0.2;
  scene.boxes.push_back({{x0, yc + 0.02, 0}, {x1, yc + 0.07, 0.23}, kKeeper});     // left leg
  scene.boxes.push_back({{x0, yc - 0.07, 0}, {x1, yc - 0.02, 0.23}, kKeeper});     // right leg
  scene.boxes.push_back({{x0, yc - 0.07, 0.23}, {x1, yc + 0.07, 0.45}, kKeeper});  // torso
  scene.boxes.push_back({{x0, yc + 0.09, 0.25}, {x1, yc + 0.12, 0.42}, kKeeper});  // left arm
  scene.boxes.push_back({{x0, yc - 0.12, 0.25}, {x1, yc - 0.09, 0.42}, kKeeper});  // right arm
  // A blue thing far to the right (more than a keeper height away in the image).
  scene.boxes.push_back({{x0, -1.1, 0}, {x1, -1.0, 0.1}, kKeeper});
  const VisionResult out = pipeline.process(render(scene, cam), cam.model(), 0);
  int keeper_regions = 0;
  const int keeper_class = pipeline.spec().index_of("keeper");
  for (const Region& r : out.regions) keeper_regions += r.class_index == keeper_class && r.kept;
  ASSERT_GE(keeper_regions, 4);  // the arms and the far box are regions of their own
  const KeeperPercept& keeper = out.percepts.keeper;
  ASSERT_EQ(keeper.status, SeenStatus::seen);
  EXPECT_NEAR(keeper.position_m.x(), x0, 0.1);
  EXPECT_NEAR(keeper.position_m.y(), yc, 0.02);
  EXPECT_NEAR(keeper.half_width_m, 0.12, 0.02);  // arm to arm, not the torso alone
}

TEST(Pipeline, ALonePostTakesItsSideFromTheCrossbar) {
  const Pipeline pipeline = default_pipeline();
  // Turned 25 degrees left: only the left post (and the bar running right from it) in view.
  const Pinhole cam = camera(0.45, 5.0 * M_PI / 180.0, 25.0 * M_PI / 180.0);
  const VisionResult out = pipeline.process(render(goal_scene(3.5, false), cam), cam.model(), 0);
  const GoalPercept& goal = out.percepts.goal;
  ASSERT_EQ(goal.left_post, SeenStatus::seen);
  EXPECT_EQ(goal.right_post, SeenStatus::not_seen);
  EXPECT_EQ(goal.unknown_post, SeenStatus::not_seen);
  EXPECT_NEAR(goal.left_post_m.y(), 1.3, 0.06);
  EXPECT_TRUE(goal.verify());
}

// An orange thing larger in the image than the ball (an upright 0.2 x 0.2 x 0.4 m box of
// the ball's albedo, a training cone's colour) does not take the ball's place: its shape and
// its size at its distance are a ball's nowhere near, so its percept's confidence is lower.
TEST(Pipeline, AnOrangeThingOfTheWrongShapeLosesToTheSmallerBall) {
  const Pipeline pipeline = default_pipeline();
  const Pinhole cam = camera(0.5, 30.0 * M_PI / 180.0);
  Scene scene;
  const Eigen::Vector2d truth(1.5, 0.3);
  scene.ball = Sphere{Eigen::Vector3d(truth.x(), truth.y(), 0.07), 0.07, kBall};
  scene.boxes.push_back({{1.7, -0.6, 0.0}, {1.9, -0.4, 0.4}, kBall});
  const VisionResult out = pipeline.process(render(scene, cam), cam.model(), 0);
  const int ball_class = pipeline.spec().index_of("ball");
  std::vector<const Region*> kept;
  for (const Region& r : out.regions)
    if (r.class_index == ball_class && r.kept) kept.push_back(&r);
  ASSERT_EQ(kept.size(), 2u);
  const Region* larger = kept[0]->n_loose > kept[1]->n_loose ? kept[0] : kept[1];
  const BallPercept& ball = out.percepts.ball;
  ASSERT_EQ(ball.status, SeenStatus::seen);
  EXPECT_LT((ball.position_m - truth).norm(), 0.03 * truth.norm()) << ball.position_m.transpose();
  EXPECT_GT(std::abs(larger->cx - ball.image_center_px.x()), 20.0);  // the box is elsewhere
  EXPECT_GT(ball.confidence, 0.8);
}

// Lines of the goal's colour (white goals are the lines' white) touching the posts: the goal
// line along their feet and the goal area's lines 1 m in front, all one region with the
// goal. Each post's foot is where its run of goal pixels ends, on the goal line, not the
// goal area's front line below it in the same columns.
TEST(Pipeline, APostsFootIsWhereItsRunEndsNotALineBelowItOfTheSameColour) {
  const Pipeline pipeline = default_pipeline();
  // Higher than a head and with 0.2 m lines, so that each line is a few pixels deep; the
  // goal 4.5 m away, so that the goal area's corners are in view and join its lines.
  const Pinhole cam = camera(0.6, 10.0 * M_PI / 180.0);
  Scene scene = goal_scene(4.5, false);
  const double w = 0.2, ay = 1.5;
  scene.boxes.push_back({{4.45 - w, -ay, 0}, {4.45, ay, 0.002}, kGoal});  // goal line
  scene.boxes.push_back({{3.45 - w, -ay, 0}, {3.45, ay, 0.002}, kGoal});  // goal area front
  for (double y : {-ay, ay - w})
    scene.boxes.push_back({{3.45 - w, y, 0}, {4.45, y + w, 0.002}, kGoal});  // its sides
  const VisionResult out = pipeline.process(render(scene, cam), cam.model(), 0);
  // One region holds the goal and every line.
  int goal_regions = 0;
  const int goal_class = pipeline.spec().index_of("goal");
  for (const Region& r : out.regions) goal_regions += r.class_index == goal_class && r.kept;
  EXPECT_EQ(goal_regions, 1);
  const GoalPercept& goal = out.percepts.goal;
  ASSERT_EQ(goal.left_post, SeenStatus::seen);
  ASSERT_EQ(goal.right_post, SeenStatus::seen);
  // The run ends on the goal line's near edge (x = 4.25), a line width before the post's
  // face; the goal area's front line is 1 m nearer.
  EXPECT_NEAR(goal.left_post_m.x(), 4.3, 0.15);
  EXPECT_NEAR(goal.right_post_m.x(), 4.3, 0.15);
  EXPECT_NEAR(goal.left_post_m.y(), 1.3, 0.1);
  EXPECT_NEAR(goal.right_post_m.y(), -1.3, 0.1);
}

TEST(Pipeline, MissingClassesAndEmptyImagesSeeNothing) {
  ColorSpec spec =
      load_color_spec(std::string(SPOTKICK_SOURCE_DIR) + "/assets/colors/default.yaml");
  spec.classes.erase(spec.classes.begin() + 2);  // no keeper class
  const Pipeline pipeline(spec, SceneGeometry{});
  const Pinhole cam = camera(0.45, 5.0 * M_PI / 180.0);
  const VisionResult out = pipeline.process(render(goal_scene(3.5, true), cam), cam.model(), 0);
  EXPECT_EQ(out.percepts.keeper.status, SeenStatus::not_seen);
  EXPECT_EQ(out.percepts.goal.left_post, SeenStatus::seen);
  const cv::Mat black(240, 320, CV_8UC3, cv::Scalar::all(0));
  const VisionResult none = default_pipeline().process(black, cam.model(), 0);
  EXPECT_TRUE(none.regions.empty());
  EXPECT_EQ(none.percepts.ball.status, SeenStatus::not_seen);
  EXPECT_TRUE(none.percepts.verify());
}

TEST(Percepts, VerifyCatchesInconsistentData) {
  BallPercept ball;
  EXPECT_TRUE(ball.verify());
  ball.confidence = 0.5;  // confidence without a ball
  EXPECT_FALSE(ball.verify());
  ball.status = SeenStatus::seen;
  EXPECT_TRUE(ball.verify());
  ball.confidence = 1.5;
  EXPECT_FALSE(ball.verify());
  ball.confidence = 1.0;
  ball.position_m.x() = NAN;
  EXPECT_FALSE(ball.verify());
  GoalPercept goal;
  goal.left_post = goal.right_post = SeenStatus::seen;
  goal.left_post_m = Eigen::Vector2d(3, -1);
  goal.right_post_m = Eigen::Vector2d(3, 1);  // left must have the larger y
  EXPECT_FALSE(goal.verify());
  std::swap(goal.left_post_m, goal.right_post_m);
  EXPECT_TRUE(goal.verify());
  goal.unknown_post = SeenStatus::seen;
  EXPECT_FALSE(goal.verify());
  KeeperPercept keeper;
  keeper.status = SeenStatus::seen;
  EXPECT_FALSE(keeper.verify());  // seen keepers have a width
  keeper.half_width_m = 0.2;
  EXPECT_TRUE(keeper.verify());
}

}  // namespace
}  // namespace spotkick::vision
