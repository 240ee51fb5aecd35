// Percepts from regions. Conventions (all pixels with centres at integers, camera.hpp):
// - Ball: of the kept "ball" regions, the one whose percept is most confident (below:
//   fill and size agreement; the larger on a tie), so that an orange cone or shirt, whose
//   shape or size at its distance is wrong, or a region above the horizon, loses to the
//   ball. Image centre = its centroid, except that when the
//   bounding box touches an image border on one side the centre is placed one radius in
//   from the opposite, unclipped edge (the centroid of a clipped disc is biased). Radius =
//   half the larger bbox side (robust to one side being occluded). Position = the ray
//   through the centre met with the plane z = ball_radius_m. Confidence = geometric mean of
//   fill (pixels / (pi r^2), capped at 1) and size agreement (min/max of the measured
//   radius and the one the ball would have at that distance), so a flat blob, a ring or a
//   wrong-sized orange thing scores low.
// - Goal posts: in each kept "goal" region, each column's longest vertical run of goal
//   pixels (gaps of up to kPostGapPx bridged: noise) is its post run; columns whose run is
//   at least kPostColumnFraction of the region's tallest are post columns (the crossbar is
//   thin); runs of them that are at least twice as tall as wide are posts. Foot = bottom
//   centre of the post's runs, met with z = 0 (the near face of the post, not its axis). A
//   run, not a column's lowest pixel, so that white lines below a white post (the goal
//   colour of today's rules is the lines') do not move its foot. Posts whose bottom touches
//   the image's last row are dropped (foot not visible).
// - Keeper: the bounding box of the largest kept "keeper" region together with every kept
//   keeper region within one largest-region height of it (a humanoid's limbs can show as
//   separate regions where the background shows between them); foot = bottom centre on
//   z = 0; half width = half the ground distance between the bottom corners of that box.
#include "vision/pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "common/error.hpp"

namespace spotkick::vision {

namespace {

constexpr double kPostColumnFraction = 0.35;  // of the tallest column of the region
constexpr int kPostMinHeightPx = 4;
constexpr int kPostGapPx = 2;                 // bridged inside a post run
constexpr double kPostMinAspect = 2.0;        // height / width
constexpr double kCrossbarReachWidths = 2.0;  // bar beyond a lone post tells its side

// The largest kept region of class C, or null.
const Region* largest_kept(const std::vector<Region>& regions, int c) {
  const Region* best = nullptr;
  for (const Region& r : regions)
    if (r.class_index == c && r.kept && (!best || r.n_loose > best->n_loose)) best = &r;
  return best;
}

// Ground point (z = HEIGHT_M) of a pixel as a robot-frame xy, if the ray meets it.
std::optional<Eigen::Vector2d> ground_xy(const CameraModel& cam, double u, double v,
                                         double height_m) {
  const auto p = cam.intersect_plane_z(Eigen::Vector2d(u, v), height_m);
  if (!p) return std::nullopt;
  return Eigen::Vector2d(p->x(), p->y());
}

// See the file comment, ball.
BallPercept ball_percept(const Region& r, const CameraModel& cam, const cv::Size& image,
                         double ball_radius_m) {
  BallPercept ball;
  const double w = r.x1 - r.x0 + 1, h = r.y1 - r.y0 + 1;
  const double radius = 0.5 * std::max(w, h);
  double cx = r.cx, cy = r.cy;
  const bool left = r.x0 == 0, right = r.x1 == image.width - 1;
  const bool top = r.y0 == 0, bottom = r.y1 == image.height - 1;
  if (left != right) cx = left ? r.x1 + 0.5 - radius : r.x0 - 0.5 + radius;
  if (top != bottom) cy = top ? r.y1 + 0.5 - radius : r.y0 - 0.5 + radius;
  const auto p = cam.intersect_plane_z(Eigen::Vector2d(cx, cy), ball_radius_m);
  if (!p) return ball;
  const double dist = (*p - cam.parent_from_camera.translation()).norm();
  if (!(dist > ball_radius_m)) return ball;
  const double expected =
      cam.intrinsics.fx * ball_radius_m / std::sqrt(dist * dist - ball_radius_m * ball_radius_m);
  const double fill = std::min(1.0, r.n_loose / (M_PI * radius * radius));
  const double size = std::min(radius, expected) / std::max(radius, expected);
  ball.status = SeenStatus::seen;
  ball.position_m = Eigen::Vector2d(p->x(), p->y());
  ball.image_center_px = Eigen::Vector2d(cx, cy);
  ball.image_radius_px = radius;
  ball.confidence = std::clamp(std::sqrt(fill * size), 0.0, 1.0);
  return ball;
}

struct PostCandidate {
  double u = 0;       // centre column, px
  int bottom = 0;     // last row, px
  int height = 0;     // tallest column, px
  int width = 0;      // columns
  int bar_left = 0;   // region columns left of the post
  int bar_right = 0;  // region columns right of the post
};

// Post candidates inside one goal region, from its column profile (file comment).
// LOOSE_AT(x, y) tells whether pixel (x, y) has the goal class's loose bit.
template <class LooseAt>
void find_posts(const LooseAt& loose_at, const Region& r, std::vector<PostCandidate>& out) {
  const int n_cols = r.x1 - r.x0 + 1;
  // Per column the longest run (first to last row, gaps bridged) and its last row.
  std::vector<int> count(n_cols, 0), bottom(n_cols, -1);
  for (int k = 0; k < n_cols; ++k) {
    int start = -1, last = -1;
    for (int y = r.y0; y <= r.y1; ++y) {
      if (!loose_at(r.x0 + k, y)) continue;
      if (start < 0 || y - last - 1 > kPostGapPx) start = y;
      last = y;
      if (last - start + 1 > count[k]) {
        count[k] = last - start + 1;
        bottom[k] = last;
      }
    }
  }
  const int tallest = *std::max_element(count.begin(), count.end());
  const int need =
      std::max(kPostMinHeightPx, static_cast<int>(std::ceil(kPostColumnFraction * tallest)));
  for (int k = 0; k < n_cols;) {
    if (count[k] < need) {
      ++k;
      continue;
    }
    PostCandidate c;
    const int start = k;
    while (k < n_cols && count[k] >= need) {
      c.height = std::max(c.height, count[k]);
      c.bottom = std::max(c.bottom, bottom[k]);
      ++k;
    }
    c.width = k - start;
    c.u = r.x0 + 0.5 * (start + k - 1);
    c.bar_left = start;
    c.bar_right = n_cols - k;
    if (c.height >= kPostMinAspect * c.width) out.push_back(c);
  }
}

// See the file comment, goal posts.
template <class LooseAt>
GoalPercept goal_percept(const std::vector<Region>& regions, const LooseAt& loose_at, int c,
                         const cv::Size& image, const CameraModel& cam) {
  std::vector<PostCandidate> posts;
  for (const Region& r : regions)
    if (r.class_index == c && r.kept) find_posts(loose_at, r, posts);
  posts.erase(std::remove_if(posts.begin(), posts.end(),
                             [&](const PostCandidate& p) { return p.bottom >= image.height - 1; }),
              posts.end());
  std::sort(posts.begin(), posts.end(),
            [](const PostCandidate& a, const PostCandidate& b) { return a.height > b.height; });
  if (posts.size() > 2) posts.resize(2);
  std::vector<std::pair<Eigen::Vector2d, const PostCandidate*>> feet;
  for (const PostCandidate& p : posts)
    if (const auto xy = ground_xy(cam, p.u, p.bottom + 0.5, 0.0)) feet.emplace_back(*xy, &p);

  GoalPercept goal;
  if (feet.size() == 2) {
    if (feet[0].first.y() < feet[1].first.y()) std::swap(feet[0], feet[1]);
    goal.left_post = goal.right_post = SeenStatus::seen;
    goal.left_post_m = feet[0].first;
    goal.right_post_m = feet[1].first;
  } else if (feet.size() == 1) {
    const PostCandidate& p = *feet[0].second;
    const double reach = kCrossbarReachWidths * p.width;
    if (p.bar_right > reach && p.bar_left <= reach) {  // bar runs to the image right
      goal.left_post = SeenStatus::seen;
      goal.left_post_m = feet[0].first;
    } else if (p.bar_left > reach && p.bar_right <= reach) {
      goal.right_post = SeenStatus::seen;
      goal.right_post_m = feet[0].first;
    } else {
      goal.unknown_post = SeenStatus::seen;
      goal.unknown_post_m = feet[0].first;
    }
  }
  return goal;
}

// The largest kept region of class C grown by the kept regions of C near it (file comment).
std::optional<Region> keeper_box(const std::vector<Region>& regions, int c) {
  const Region* largest = largest_kept(regions, c);
  if (!largest) return std::nullopt;
  Region box = *largest;
  const int reach = largest->y1 - largest->y0 + 1;
  for (const Region& r : regions) {
    if (r.class_index != c || !r.kept || &r == largest) continue;
    const bool near = r.x1 >= largest->x0 - reach && r.x0 <= largest->x1 + reach &&
                      r.y1 >= largest->y0 - reach && r.y0 <= largest->y1 + reach;
    if (!near) continue;
    box.x0 = std::min(box.x0, r.x0);
    box.y0 = std::min(box.y0, r.y0);
    box.x1 = std::max(box.x1, r.x1);
    box.y1 = std::max(box.y1, r.y1);
  }
  return box;
}

// See the file comment, keeper.
KeeperPercept keeper_percept(const Region& r, const CameraModel& cam) {
  KeeperPercept keeper;
  const double v = r.y1 + 0.5;
  const auto foot = ground_xy(cam, 0.5 * (r.x0 + r.x1), v, 0.0);
  const auto left = ground_xy(cam, r.x0 - 0.5, v, 0.0);
  const auto right = ground_xy(cam, r.x1 + 0.5, v, 0.0);
  if (!foot || !left || !right) return keeper;
  keeper.status = SeenStatus::seen;
  keeper.position_m = *foot;
  keeper.half_width_m = 0.5 * (*left - *right).norm();
  return keeper;
}

}  // namespace

// Builds the look-up tables once (and the cube for the fast path) and resolves the
// percept classes by name.
Pipeline::Pipeline(ColorSpec spec, SceneGeometry geometry, ClassifierPath path)
    : spec_(std::move(spec)), geometry_(geometry), table_(spec_) {
  ball_class_ = spec_.index_of("ball");
  goal_class_ = spec_.index_of("goal");
  keeper_class_ = spec_.index_of("keeper");
  if (path == ClassifierPath::fast) {
    try {
      cube_ = ColorCube::cached(table_, ColorCube::default_cache_dir());
    } catch (const InputError&) {
      cube_.reset();  // more than 256 distinct masks: the exact path serves
    }
  }
}

// Percepts from the regions; a class missing from the file is never seen.
template <class LooseAt>
Percepts Pipeline::percepts(const std::vector<Region>& regions, const LooseAt& loose_at,
                            const cv::Size& image, const CameraModel& camera, double time_s) const {
  Percepts p;
  p.time_s = time_s;
  if (ball_class_ >= 0) {
    const Region* chosen = nullptr;
    for (const Region& r : regions) {
      if (r.class_index != ball_class_ || !r.kept) continue;
      const BallPercept b = ball_percept(r, camera, image, geometry_.ball_radius_m);
      if (b.status != SeenStatus::seen) continue;
      if (!chosen || b.confidence > p.ball.confidence ||
          (b.confidence == p.ball.confidence && r.n_loose > chosen->n_loose)) {
        chosen = &r;
        p.ball = b;
      }
    }
  }
  if (goal_class_ >= 0) p.goal = goal_percept(regions, loose_at, goal_class_, image, camera);
  if (keeper_class_ >= 0)
    if (const std::optional<Region> box = keeper_box(regions, keeper_class_))
      p.keeper = keeper_percept(*box, camera);
  return p;
}

// Fast path: cube -> run-length rows -> regions; the posts look pixels up in the cube again
// (only inside goal regions, so no per-pixel image is kept).
VisionResult Pipeline::process(const cv::Mat& rgb, const CameraModel& camera, double time_s) const {
  if (!cube_) return process_exact(rgb, camera, time_s);
  VisionResult out;
  out.regions = seed_fill_fast(rgb, *cube_, spec_);
  const std::uint32_t bit = goal_class_ >= 0 ? loose_bit(goal_class_) : 0u;
  const ColorCube& cube = *cube_;
  const auto loose_at = [&](int x, int y) {
    const cv::Vec3b& p = rgb.at<cv::Vec3b>(y, x);
    return (cube.classify(p[0], p[1], p[2]) & bit) != 0;
  };
  out.percepts = percepts(out.regions, loose_at, rgb.size(), camera, time_s);
  return out;
}

// Exact path: ColorTable masks -> seed fill -> percepts.
VisionResult Pipeline::process_exact(const cv::Mat& rgb, const CameraModel& camera,
                                     double time_s) const {
  VisionResult out;
  cv::Mat masks;
  table_.classify_image(rgb, masks);
  out.regions = seed_fill(masks, spec_);
  const std::uint32_t bit = goal_class_ >= 0 ? loose_bit(goal_class_) : 0u;
  const auto loose_at = [&](int x, int y) { return (masks.at<std::uint32_t>(y, x) & bit) != 0; };
  out.percepts = percepts(out.regions, loose_at, rgb.size(), camera, time_s);
  return out;
}

}  // namespace spotkick::vision
