// The whole pipeline on synthetic images: a tiny ray caster shades boxes, a sphere and the
// ground with the renderer's albedos (sim/scene_draw.hpp) and uniform lighting formula
// (albedo * (0.45 + 0.55 max(0, n.l)), sun toward (-0.4, 0.3, 1)), so the percepts can be
// checked against the scene that made them. Real rendered frames: rendered_frames_test.cpp.
#include "vision/pipeline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

namespace spotkick::vision {
namespace {

const Eigen::Vector3d kField(0.02, 0.50, 0.06), kBall(1.0, 0.45, 0.05),
    kGoal(0.95, 0.85, 0.10), kKeeper(0.05, 0.20, 0.90), kSky(0.55, 0.60, 0.65);

struct Box { Eigen::Vector3d lo, hi, albedo; };
struct Sphere { Eigen::Vector3d c; double r; Eigen::Vector3d albedo; };

struct Scene {
  std::vector<Box> boxes;
  std::optional<Sphere> ball;
};

// Camera DIST_M above the ground at the robot origin, looking along x, pitched down.
CameraModel camera(double height_m, double pitch_rad, int width = 320, int height = 240) {
  CameraModel cam;
  cam.intrinsics = CameraIntrinsics::from_hfov(width, height, 60.0 * M_PI / 180.0);
  Eigen::Matrix3d optical_to_parent;
  optical_to_parent << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  cam.parent_from_camera.linear() =
      Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()).toRotationMatrix() *
      optical_to_parent;
  cam.parent_from_camera.translation() = Eigen::Vector3d(0, 0, height_m);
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
cv::Mat render(const Scene& scene, const CameraModel& cam, double light_scale = 1.0) {
  const Eigen::Vector3d to_sun = Eigen::Vector3d(-0.4, 0.3, 1.0).normalized();
  cv::Mat img(cam.intrinsics.height, cam.intrinsics.width, CV_8UC3);
  const Eigen::Vector3d o = cam.parent_from_camera.translation();
  for (int v = 0; v < img.rows; ++v)
    for (int u = 0; u < img.cols; ++u) {
      const Eigen::Vector3d d = cam.ray(Eigen::Vector2d(u, v));
      double best = 1e9;
      Eigen::Vector3d albedo = kSky, n = Eigen::Vector3d::Zero();
      bool lit = false;
      if (d.z() < 0) best = -o.z() / d.z(), albedo = kField, n = Eigen::Vector3d::UnitZ(), lit = true;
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
  const CameraModel cam = camera(0.5, 30.0 * M_PI / 180.0);
  for (const Eigen::Vector2d& truth : {Eigen::Vector2d(1.5, 0.2), Eigen::Vector2d(0.9, -0.25),
                                      Eigen::Vector2d(2.5, 0.4)}) {
    Scene scene;
    scene.ball = Sphere{Eigen::Vector3d(truth.x(), truth.y(), 0.07), 0.07, kBall};
    const VisionResult out = pipeline.process(render(scene, cam), cam, 1.25);
    const BallPercept& ball = out.percepts.ball;
    ASSERT_EQ(ball.status, SeenStatus::seen) << truth.transpose();
    EXPECT_LT((ball.position_m - truth).norm(), 0.03 * truth.norm()) << ball.position_m.transpose();
    const Eigen::Vector2d px = *cam.project(Eigen::Vector3d(truth.x(), truth.y(), 0.07));
    EXPECT_LT((ball.image_center_px - px).norm(), 1.5);
    const double d = (Eigen::Vector3d(truth.x(), truth.y(), 0.07) - Eigen::Vector3d(0, 0, 0.5)).norm();
    EXPECT_NEAR(ball.image_radius_px, cam.intrinsics.fx * 0.07 / d, 1.5);
    EXPECT_GT(ball.confidence, 0.8);
    EXPECT_TRUE(out.percepts.verify());
    EXPECT_DOUBLE_EQ(out.percepts.time_s, 1.25);
    EXPECT_EQ(out.percepts.keeper.status, SeenStatus::not_seen);
  }
}

// Posts and crossbar 0.1 m square, goal 2.6 m wide at GOAL_X_M, keeper box in front.
Scene goal_scene(double goal_x, bool with_keeper) {
  Scene s;
  const double w = 0.05;
  s.boxes.push_back({{goal_x - w, 1.3 - w, 0}, {goal_x + w, 1.3 + w, 1.2}, kGoal});
  s.boxes.push_back({{goal_x - w, -1.3 - w, 0}, {goal_x + w, -1.3 + w, 1.2}, kGoal});
  s.boxes.push_back({{goal_x - w, -1.3 - w, 1.2 - 2 * w}, {goal_x + w, 1.3 + w, 1.2}, kGoal});
  if (with_keeper) s.boxes.push_back({{goal_x - 0.4, -0.45, 0}, {goal_x - 0.25, -0.15, 0.5}, kKeeper});
  return s;
}

TEST(Pipeline, GoalPostsAndKeeperInTheRobotFrame) {
  const Pipeline pipeline = default_pipeline();
  const CameraModel cam = camera(0.45, 5.0 * M_PI / 180.0);
  const VisionResult out = pipeline.process(render(goal_scene(3.5, true), cam), cam, 0);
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
  const CameraModel cam = camera(0.45, 5.0 * M_PI / 180.0);
  // A humanoid from the front at x = 3.1..3.2, centred on y = 0.2: two legs with a gap,
  // a torso on them and two arms hanging clear of the torso (separate regions in the image).
  Scene scene;
  const double x0 = 3.1, x1 = 3.2, yc = 0.2;
  scene.boxes.push_back({{x0, yc + 0.02, 0}, {x1, yc + 0.07, 0.23}, kKeeper});   // left leg
  scene.boxes.push_back({{x0, yc - 0.07, 0}, {x1, yc - 0.02, 0.23}, kKeeper});   // right leg
  scene.boxes.push_back({{x0, yc - 0.07, 0.23}, {x1, yc + 0.07, 0.45}, kKeeper});  // torso
  scene.boxes.push_back({{x0, yc + 0.09, 0.25}, {x1, yc + 0.12, 0.42}, kKeeper});  // left arm
  scene.boxes.push_back({{x0, yc - 0.12, 0.25}, {x1, yc - 0.09, 0.42}, kKeeper});  // right arm
  // A blue thing far to the right (more than a keeper height away in the image).
  scene.boxes.push_back({{x0, -1.1, 0}, {x1, -1.0, 0.1}, kKeeper});
  const VisionResult out = pipeline.process(render(scene, cam), cam, 0);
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
  CameraModel cam = camera(0.45, 5.0 * M_PI / 180.0);
  cam.parent_from_camera.linear() =
      Eigen::AngleAxisd(25.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
      cam.parent_from_camera.linear();
  const VisionResult out = pipeline.process(render(goal_scene(3.5, false), cam), cam, 0);
  const GoalPercept& goal = out.percepts.goal;
  ASSERT_EQ(goal.left_post, SeenStatus::seen);
  EXPECT_EQ(goal.right_post, SeenStatus::not_seen);
  EXPECT_EQ(goal.unknown_post, SeenStatus::not_seen);
  EXPECT_NEAR(goal.left_post_m.y(), 1.3, 0.06);
  EXPECT_TRUE(goal.verify());
}

TEST(Pipeline, MissingClassesAndEmptyImagesSeeNothing) {
  ColorSpec spec = load_color_spec(std::string(SPOTKICK_SOURCE_DIR) + "/assets/colors/default.yaml");
  spec.classes.erase(spec.classes.begin() + 2);  // no keeper class
  const Pipeline pipeline(spec, SceneGeometry{});
  const CameraModel cam = camera(0.45, 5.0 * M_PI / 180.0);
  const VisionResult out = pipeline.process(render(goal_scene(3.5, true), cam), cam, 0);
  EXPECT_EQ(out.percepts.keeper.status, SeenStatus::not_seen);
  EXPECT_EQ(out.percepts.goal.left_post, SeenStatus::seen);
  const cv::Mat black(240, 320, CV_8UC3, cv::Scalar::all(0));
  const VisionResult none = default_pipeline().process(black, cam, 0);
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
