// The vision core on arbitrary image sizes and bytes. Input layout:
//   byte 0: width (0..255), byte 1: height (0..63), byte 2: mode, byte 3: colour file,
//   the rest: pixel bytes, repeated to fill the image (zeros when there are none).
// Modes: 0 raw RGB, 1 all one colour, 2 a non-continuous ROI of a larger image, 3 a raw
// class-mask image for seed_fill. Checks: the fast and the exact path give the same regions
// (pipeline.hpp promises it), and seed_fill matches a plain breadth-first 8-connected
// labelling (the definition in seed_fill.hpp).
#include <Eigen/Geometry>
#include <cmath>
#include <deque>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "common/error.hpp"
#include "fuzz/fuzz_common.hpp"
#include "vision/color_table.hpp"
#include "vision/pipeline.hpp"
#include "vision/seed_fill.hpp"

namespace {

using namespace spotkick::vision;

std::vector<std::unique_ptr<Pipeline>> pipelines;

bool same_regions(const std::vector<Region>& a, const std::vector<Region>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    const Region &p = a[i], &q = b[i];
    if (p.class_index != q.class_index || p.n_loose != q.n_loose || p.n_strict != q.n_strict ||
        p.kept != q.kept || p.x0 != q.x0 || p.y0 != q.y0 || p.x1 != q.x1 || p.y1 != q.y1 ||
        p.first_x != q.first_x || p.first_y != q.first_y)
      return false;
  }
  return true;
}

// seed_fill.hpp's definition, the slow way: per class, 8-connected components of the loose
// mask with at least one strict pixel, in raster order of their first pixel.
std::vector<Region> reference_fill(const cv::Mat& masks, const ColorSpec& spec) {
  std::vector<Region> out;
  const int w = masks.cols, h = masks.rows;
  for (int c = 0; c < static_cast<int>(spec.classes.size()); ++c) {
    std::vector<char> seen(static_cast<size_t>(w) * h, 0);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (seen[y * w + x] || !(masks.at<std::uint32_t>(y, x) & loose_bit(c))) continue;
        Region r;
        r.class_index = c;
        r.x0 = r.x1 = r.first_x = x;
        r.y0 = r.y1 = r.first_y = y;
        std::deque<std::pair<int, int>> todo{{x, y}};
        seen[y * w + x] = 1;
        while (!todo.empty()) {
          const auto [px, py] = todo.front();
          todo.pop_front();
          ++r.n_loose;
          if (masks.at<std::uint32_t>(py, px) & strict_bit(c)) ++r.n_strict;
          r.x0 = std::min(r.x0, px), r.x1 = std::max(r.x1, px);
          r.y0 = std::min(r.y0, py), r.y1 = std::max(r.y1, py);
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const int nx = px + dx, ny = py + dy;
              if (nx < 0 || ny < 0 || nx >= w || ny >= h || seen[ny * w + nx]) continue;
              if (!(masks.at<std::uint32_t>(ny, nx) & loose_bit(c))) continue;
              seen[ny * w + nx] = 1;
              todo.push_back({nx, ny});
            }
        }
        if (r.n_strict > 0) out.push_back(r);
      }
  }
  return out;
}

bool same_components(const std::vector<Region>& got, const std::vector<Region>& want) {
  if (got.size() != want.size()) return false;
  for (size_t i = 0; i < got.size(); ++i) {
    const Region &p = got[i], &q = want[i];
    if (p.class_index != q.class_index || p.n_loose != q.n_loose || p.n_strict != q.n_strict ||
        p.x0 != q.x0 || p.y0 != q.y0 || p.x1 != q.x1 || p.y1 != q.y1 || p.first_x != q.first_x ||
        p.first_y != q.first_y)
      return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  for (const char* file : {"colors/default.yaml", "colors/dim.yaml"})
    pipelines.push_back(std::make_unique<Pipeline>(load_color_spec(spotkick::fuzz::asset(file)),
                                                   SceneGeometry{}, ClassifierPath::fast));
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 4) return 0;
  const int w = data[0], h = data[1] % 64, mode = data[2] % 4;
  const Pipeline& pipeline = *pipelines[data[3] % pipelines.size()];
  const std::uint8_t* px = data + 4;
  const std::size_t n = size - 4;
  const auto byte = [&](std::size_t i) -> std::uint8_t { return n ? px[i % n] : 0; };

  // A head camera 0.45 m up, pitched 30 degrees down, robot frame (x forward, z up).
  CameraModel camera;
  camera.intrinsics = CameraIntrinsics::from_hfov(w, h, M_PI / 3);
  Eigen::Matrix3d optical;  // columns: optical x (right), y (down), z (forward) in robot axes
  optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  camera.parent_from_camera.linear() =
      Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitY()).toRotationMatrix() * optical;
  camera.parent_from_camera.translation() = Eigen::Vector3d(0, 0, 0.45);

  try {
    if (mode == 3) {
      const ColorSpec& spec = pipeline.spec();
      std::uint32_t valid = 0;
      for (size_t c = 0; c < spec.classes.size(); ++c) valid |= strict_bit(c) | loose_bit(c);
      cv::Mat masks(h, w, CV_32SC1);
      for (int y = 0, i = 0; y < h; ++y)
        for (int x = 0; x < w; ++x, i += 4) {
          std::uint32_t m = (std::uint32_t(byte(i)) | std::uint32_t(byte(i + 1)) << 8 |
                             std::uint32_t(byte(i + 2)) << 16 | std::uint32_t(byte(i + 3)) << 24) &
                            valid;
          m &= (m >> 16) | 0xffff0000u;  // strict only where loose, as ColorTable guarantees
          masks.at<std::uint32_t>(y, x) = m;
        }
      if (!same_components(seed_fill(masks, spec), reference_fill(masks, spec)))
        spotkick::fuzz::trap("seed_fill differs from 8-connected labelling");
      return 0;
    }
    cv::Mat storage, rgb;
    if (mode == 2) {
      storage.create(h + 2, w + 3, CV_8UC3);
      rgb = storage(cv::Rect(1, 1, w, h));
    } else {
      rgb.create(h, w, CV_8UC3);
    }
    for (int y = 0, i = 0; y < h; ++y)
      for (int x = 0; x < w; ++x, i += 3) {
        const int k = mode == 1 ? 0 : i;
        rgb.at<cv::Vec3b>(y, x) = cv::Vec3b(byte(k), byte(k + 1), byte(k + 2));
      }
    const VisionResult fast = pipeline.process(rgb, camera, 0.0);
    const VisionResult exact = pipeline.process_exact(rgb, camera, 0.0);
    if (!same_regions(fast.regions, exact.regions))
      spotkick::fuzz::trap("fast and exact path give different regions");
    cv::Mat masks;
    pipeline.table().classify_image(rgb, masks);
    if (!same_components(exact.regions, reference_fill(masks, pipeline.spec())))
      spotkick::fuzz::trap("seed_fill differs from 8-connected labelling");
  } catch (const spotkick::InputError&) {
  }
  return 0;
}
