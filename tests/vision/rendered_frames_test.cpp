// The vision core on frames of the real renderer (tests/vision/testdata, made with
// `spotkick render`; README.md there): the table against brute force pixel for pixel, the
// fast path against the exact path region for region, each class against OpenCV's
// connected components, and the ball, keeper and post percepts against the renderer's
// ground truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <string>
#include <tuple>

#include "tests/support/source_paths.hpp"
#include "vision/pipeline.hpp"

namespace spotkick::vision {
namespace {

const std::filesystem::path kData =
    std::filesystem::path(SPOTKICK_SOURCE_DIR) / "tests/vision/testdata";
// Ball position error bound, as a fraction of the camera-to-ball ground distance
// (the goal; README.md in assets/colors has the measured figures).
constexpr double kBallErrorFraction = 0.03;

struct Frame {
  std::string name;
  cv::Mat rgb;
  nlohmann::json truth;
  CameraModel camera;  // parent = field frame
};

// Every frame of testdata with its ground truth.
std::vector<Frame> frames() {
  std::vector<Frame> out;
  for (const auto& e : std::filesystem::directory_iterator(kData)) {
    if (e.path().extension() != ".png") continue;
    Frame f;
    f.name = e.path().stem().string();
    cv::Mat bgr = cv::imread(e.path().string(), cv::IMREAD_COLOR);
    cv::cvtColor(bgr, f.rgb, cv::COLOR_BGR2RGB);
    std::ifstream in(e.path().parent_path() / (f.name + ".json"));
    in >> f.truth;
    const nlohmann::json& c = f.truth.at("camera");
    f.camera.intrinsics.width = c.at("width");
    f.camera.intrinsics.height = c.at("height");
    f.camera.intrinsics.fx = c.at("fx");
    f.camera.intrinsics.fy = c.at("fy");
    f.camera.intrinsics.cx = c.at("cx");
    f.camera.intrinsics.cy = c.at("cy");
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k) m(r, k) = c.at("world_from_camera").at(4 * r + k);
    f.camera.parent_from_camera.matrix() = m;
    out.push_back(std::move(f));
  }
  std::sort(out.begin(), out.end(), [](const Frame& a, const Frame& b) { return a.name < b.name; });
  return out;
}

ColorSpec spec_for(const Frame& f) {
  return load_color_spec(std::string(SPOTKICK_SOURCE_DIR) + "/assets/colors/" +
                         f.truth.at("colors").get<std::string>());
}

TEST(RenderedFrames, ThereAreFramesOfEveryProfileAtBothSizes) {
  std::set<std::string> seen;
  for (const Frame& f : frames()) {
    ASSERT_FALSE(f.rgb.empty()) << f.name;
    EXPECT_EQ(f.rgb.cols, f.camera.intrinsics.width) << f.name;
    seen.insert(f.truth.at("profile").get<std::string>() + "/" + std::to_string(f.rgb.cols));
  }
  for (const char* p : {"uniform", "bright", "dim", "spot"})
    for (const char* w : {"/320", "/640"}) EXPECT_TRUE(seen.count(std::string(p) + w)) << p << w;
}

TEST(RenderedFrames, TableAndCubeEqualBruteForcePixelForPixel) {
  for (const Frame& f : frames()) {
    const ColorSpec spec = spec_for(f);
    const Pipeline pipeline(spec, SceneGeometry{});
    ASSERT_NE(pipeline.cube(), nullptr);
    cv::Mat table_masks, cube_masks;
    pipeline.table().classify_image(f.rgb, table_masks);
    pipeline.cube()->classify_image(f.rgb, cube_masks);
    long bad = 0;
    for (int y = 0; y < f.rgb.rows; ++y)
      for (int x = 0; x < f.rgb.cols; ++x) {
        const cv::Vec3b p = f.rgb.at<cv::Vec3b>(y, x);
        const std::uint32_t want = classify_brute_force(spec, p[0], p[1], p[2]);
        bad += table_masks.at<std::uint32_t>(y, x) != want;
        bad += cube_masks.at<std::uint32_t>(y, x) != want;
      }
    EXPECT_EQ(bad, 0) << f.name;
  }
}

// Field-for-field equality of two region lists.
void expect_same_regions(const std::vector<Region>& a, const std::vector<Region>& b,
                         const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].class_index, b[k].class_index) << what << " region " << k;
    EXPECT_EQ(a[k].n_loose, b[k].n_loose) << what << " region " << k;
    EXPECT_EQ(a[k].n_strict, b[k].n_strict) << what << " region " << k;
    EXPECT_EQ(a[k].kept, b[k].kept) << what << " region " << k;
    EXPECT_EQ(std::tie(a[k].x0, a[k].y0, a[k].x1, a[k].y1, a[k].first_x, a[k].first_y),
              std::tie(b[k].x0, b[k].y0, b[k].x1, b[k].y1, b[k].first_x, b[k].first_y))
        << what << " region " << k;
    EXPECT_EQ(a[k].cx, b[k].cx) << what;  // same integer sums, same division
    EXPECT_EQ(a[k].cy, b[k].cy) << what;
    EXPECT_EQ(a[k].mu20, b[k].mu20) << what;
    EXPECT_EQ(a[k].mu02, b[k].mu02) << what;
    EXPECT_EQ(a[k].mu11, b[k].mu11) << what;
  }
}

TEST(RenderedFrames, FastPathGivesTheExactPathsRegionsAndPercepts) {
  for (const Frame& f : frames()) {
    const Pipeline pipeline(spec_for(f), SceneGeometry{});
    const VisionResult fast = pipeline.process(f.rgb, f.camera, 0.5);
    const VisionResult exact = pipeline.process_exact(f.rgb, f.camera, 0.5);
    EXPECT_GT(fast.regions.size(), 2u) << f.name;
    expect_same_regions(fast.regions, exact.regions, f.name);
    const Percepts &p = fast.percepts, &q = exact.percepts;
    EXPECT_EQ(p.ball.status, q.ball.status);
    EXPECT_EQ(p.ball.position_m, q.ball.position_m) << f.name;
    EXPECT_EQ(p.ball.confidence, q.ball.confidence) << f.name;
    EXPECT_EQ(p.goal.left_post, q.goal.left_post) << f.name;
    EXPECT_EQ(p.goal.right_post, q.goal.right_post) << f.name;
    EXPECT_EQ(p.goal.unknown_post, q.goal.unknown_post) << f.name;
    EXPECT_EQ(p.goal.left_post_m, q.goal.left_post_m) << f.name;
    EXPECT_EQ(p.goal.right_post_m, q.goal.right_post_m) << f.name;
    EXPECT_EQ(p.keeper.status, q.keeper.status) << f.name;
    EXPECT_EQ(p.keeper.position_m, q.keeper.position_m) << f.name;
    EXPECT_TRUE(p.verify()) << f.name;
  }
}

// For each class: the regions are the 8-connected components of its loose mask that hold a
// strict pixel, with OpenCV's pixel counts, boxes and centroids.
TEST(RenderedFrames, RegionsAreOpenCvComponentsWithAStrictPixel) {
  for (const Frame& f : frames()) {
    const ColorSpec spec = spec_for(f);
    const Pipeline pipeline(spec, SceneGeometry{});
    cv::Mat masks;
    pipeline.table().classify_image(f.rgb, masks);
    const std::vector<Region> regions = pipeline.process(f.rgb, f.camera, 0).regions;
    for (int c = 0; c < static_cast<int>(spec.classes.size()); ++c) {
      cv::Mat loose(masks.size(), CV_8UC1), strict(masks.size(), CV_8UC1);
      for (int y = 0; y < masks.rows; ++y)
        for (int x = 0; x < masks.cols; ++x) {
          const std::uint32_t m = masks.at<std::uint32_t>(y, x);
          loose.at<uchar>(y, x) = (m & loose_bit(c)) ? 1 : 0;
          strict.at<uchar>(y, x) = (m & strict_bit(c)) ? 1 : 0;
        }
      cv::Mat labels, stats, centroids;
      const int n = cv::connectedComponentsWithStats(loose, labels, stats, centroids, 8, CV_32S);
      std::vector<int> strict_count(n, 0);
      for (int y = 0; y < masks.rows; ++y)
        for (int x = 0; x < masks.cols; ++x)
          if (strict.at<uchar>(y, x)) ++strict_count[labels.at<int>(y, x)];
      std::vector<const Region*> ours;
      for (const Region& r : regions)
        if (r.class_index == c) ours.push_back(&r);
      int matched = 0;
      for (int l = 1; l < n; ++l) {
        if (strict_count[l] == 0) continue;
        const int x0 = stats.at<int>(l, cv::CC_STAT_LEFT), y0 = stats.at<int>(l, cv::CC_STAT_TOP);
        const auto it = std::find_if(ours.begin(), ours.end(), [&](const Region* r) {
          return labels.at<int>(r->first_y, r->first_x) == l;
        });
        ASSERT_NE(it, ours.end()) << f.name << " class " << c << " component " << l;
        const Region& r = **it;
        EXPECT_EQ(r.n_loose, stats.at<int>(l, cv::CC_STAT_AREA));
        EXPECT_EQ(r.n_strict, strict_count[l]);
        EXPECT_EQ(r.x0, x0);
        EXPECT_EQ(r.y0, y0);
        EXPECT_EQ(r.x1, x0 + stats.at<int>(l, cv::CC_STAT_WIDTH) - 1);
        EXPECT_EQ(r.y1, y0 + stats.at<int>(l, cv::CC_STAT_HEIGHT) - 1);
        EXPECT_NEAR(r.cx, centroids.at<double>(l, 0), 1e-9);
        EXPECT_NEAR(r.cy, centroids.at<double>(l, 1), 1e-9);
        ++matched;
      }
      EXPECT_EQ(matched, static_cast<int>(ours.size())) << f.name << " class " << c;
    }
  }
}

// The figure of assets/colors/README.md: every frame's ball within 3% of its distance.
TEST(RenderedFrames, BallPositionWithinThreePercentOfDistance) {
  for (const Frame& f : frames()) {
    const Pipeline pipeline(spec_for(f), SceneGeometry{});
    const BallPercept ball = pipeline.process(f.rgb, f.camera, 0).percepts.ball;
    ASSERT_EQ(ball.status, SeenStatus::seen) << f.name;
    const nlohmann::json& p = f.truth.at("ball").at("position");
    const Eigen::Vector2d truth(p.at(0).get<double>(), p.at(1).get<double>());
    const double dist = (truth - f.camera.parent_from_camera.translation().head<2>()).norm();
    EXPECT_LT((ball.position_m - truth).norm(), kBallErrorFraction * dist)
        << f.name << ": seen " << ball.position_m.transpose() << ", truth " << truth.transpose();
    EXPECT_GT(ball.confidence, 0.5) << f.name;
  }
}

// True when every point of PTS (field frame) projects at least kMarginPx inside the image.
// The pinhole is written out here from the frame's ground truth rather than taken from
// vision/camera_model, which is under test.
constexpr double kMarginPx = 10.0;
bool in_view(const Frame& f, std::initializer_list<Eigen::Vector3d> pts) {
  const CameraIntrinsics& k = f.camera.intrinsics;
  for (const Eigen::Vector3d& p : pts) {
    const Eigen::Vector3d q = f.camera.parent_from_camera.inverse() * p;  // camera frame
    if (q.z() <= 0) return false;
    const double u = k.cx + k.fx * q.x() / q.z(), v = k.cy + k.fy * q.y() / q.z();
    if (u < kMarginPx || u > k.width - 1 - kMarginPx || v < kMarginPx ||
        v > k.height - 1 - kMarginPx)
      return false;
  }
  return true;
}

double ground_distance(const Frame& f, const Eigen::Vector2d& xy) {
  return (xy - f.camera.parent_from_camera.translation().head<2>()).norm();
}

// Keeper (static at y = 0.3 m on the goal line) wherever its feet and shins are in view: the
// goal_* frames show it from 1.1-1.5 m (testdata/README.md), most of the others show its
// lower part at the top edge. With the head's start pitch no frame shows the whole figure.
TEST(RenderedFrames, KeeperIsSeenWhereItIsInView) {
  int checked = 0;
  std::string names;
  for (const Frame& f : frames()) {
    const nlohmann::json& k = f.truth.at("keeper").at("position");
    const Eigen::Vector2d keeper(k.at(0).get<double>(), k.at(1).get<double>());
    if (!in_view(f, {Eigen::Vector3d(keeper.x(), keeper.y(), 0.0),
                     Eigen::Vector3d(keeper.x(), keeper.y(), 0.1)}))
      continue;
    ++checked;
    names += " " + f.name;
    const Pipeline pipeline(spec_for(f), SceneGeometry{});
    const KeeperPercept p = pipeline.process(f.rgb, f.camera, 0).percepts.keeper;
    ASSERT_EQ(p.status, SeenStatus::seen) << f.name;
    // The foot point is the bottom of the figure's front (its toes, or the old box figure's
    // front face, up to 0.1 m ahead of its position): within 0.1 m + 3% of the distance.
    EXPECT_LT((p.position_m - keeper).norm(), 0.1 + 0.03 * ground_distance(f, keeper))
        << f.name << ": seen " << p.position_m.transpose() << ", truth " << keeper.transpose();
    EXPECT_GT(p.half_width_m, 0.05) << f.name;
    EXPECT_LT(p.half_width_m, 0.25) << f.name;
  }
  // 4 penalty-mark frames and 5 goal_* frames; fewer means the check went blind again.
  EXPECT_GE(checked, 9) << "checked:" << names;
}

// Each post whose foot and lowest 0.2 m are in view is reported within 5 cm + 3% of the
// distance of its foot (the point of its base nearest the camera): as the left or
// right post, or as a post of unknown side when the crossbar is not in view to tell.
TEST(RenderedFrames, PostsAreSeenWhereTheyAreInView) {
  int checked = 0;
  std::string names;
  for (const Frame& f : frames()) {
    const Pipeline pipeline(spec_for(f), SceneGeometry{});
    const GoalPercept goal = pipeline.process(f.rgb, f.camera, 0).percepts.goal;
    EXPECT_TRUE(goal.verify()) << f.name;
    const double radius = 0.05;                   // post_diameter_m / 2 of the default scenario
    const auto foot_of = [&](const char* side) {  // the base point nearest the camera
      const nlohmann::json& a = f.truth.at("goal").at(side);
      const Eigen::Vector2d axis(a.at(0).get<double>(), a.at(1).get<double>());
      const Eigen::Vector2d d = f.camera.parent_from_camera.translation().head<2>() - axis;
      return Eigen::Vector2d(axis + radius * d.normalized());  // written out, not the helper
    };
    const auto visible = [&](const Eigen::Vector2d& foot) {
      return in_view(
          f, {Eigen::Vector3d(foot.x(), foot.y(), 0.0), Eigen::Vector3d(foot.x(), foot.y(), 0.2)});
    };
    const Eigen::Vector2d left_foot = foot_of("left_post"), right_foot = foot_of("right_post");
    const bool left_in = visible(left_foot), right_in = visible(right_foot);
    for (const bool left : {true, false}) {
      if (!(left ? left_in : right_in)) continue;
      const char* side = left ? "left" : "right";
      ++checked;
      names += " " + f.name + "/" + side;
      const Eigen::Vector2d foot = left ? left_foot : right_foot;
      const SeenStatus same = left ? goal.left_post : goal.right_post;
      ASSERT_TRUE(same == SeenStatus::seen || goal.unknown_post == SeenStatus::seen)
          << f.name << " " << side;
      const Eigen::Vector2d seen = same == SeenStatus::seen
                                       ? (left ? goal.left_post_m : goal.right_post_m)
                                       : goal.unknown_post_m;
      EXPECT_LT((seen - foot).norm(), 0.05 + 0.03 * ground_distance(f, foot))
          << f.name << " " << side << ": seen " << seen.transpose() << ", truth "
          << foot.transpose();
      // With the other post out of view, seeing it would mean a mirrored goal.
      if (!(left ? right_in : left_in)) {
        EXPECT_EQ(left ? goal.right_post : goal.left_post, SeenStatus::not_seen)
            << f.name << " " << side;
      }
    }
  }
  // Two left and two right posts, in four goal_* frames (the penalty-mark frames show the
  // posts only clipped at the image edges or at the top edge).
  EXPECT_GE(checked, 4) << "checked:" << names;
}

}  // namespace
}  // namespace spotkick::vision
