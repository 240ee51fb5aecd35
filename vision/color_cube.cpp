#include "vision/color_cube.hpp"

#include <algorithm>
#include <cstring>
#include <thread>
#include <unordered_map>

#include "common/error.hpp"

namespace spotkick::vision {

namespace {

constexpr std::uint32_t kColors = 1u << 24;

// Classifies colours [BEGIN, END) into CUBE as indices into PALETTE, which collects the
// slice's masks in order of first appearance (neighbouring colours mostly share a mask, so
// the last one is checked before the hash map). False beyond 256 masks.
bool build_slice(const ColorTable& table, std::uint32_t begin, std::uint32_t end,
                 std::uint8_t* cube, std::vector<std::uint32_t>& palette) {
  const HsiLut& lut = HsiLut::instance();
  std::unordered_map<std::uint32_t, std::uint8_t> index;
  std::uint32_t last_mask = 0;
  std::uint8_t last_index = 0;
  bool any = false;
  for (std::uint32_t rgb = begin; rgb < end; ++rgb) {
    const std::uint32_t m = table.classify(lut.quantize(rgb >> 16, (rgb >> 8) & 255, rgb & 255));
    if (!any || m != last_mask) {
      auto it = index.find(m);
      if (it == index.end()) {
        if (palette.size() == 256) return false;
        it = index.emplace(m, static_cast<std::uint8_t>(palette.size())).first;
        palette.push_back(m);
      }
      last_mask = m;
      last_index = it->second;
      any = true;
    }
    cube[rgb] = last_index;
  }
  return true;
}

[[noreturn]] void too_many_masks() {
  throw InputError("ColorCube: more than 256 distinct class masks; use ColorTable");
}

}  // namespace

// Slices of the cube are classified in parallel, then their palettes are merged in slice
// order, which is the order of first appearance over the whole cube: the result is the
// same for any thread count.
ColorCube::ColorCube(const ColorTable& table, unsigned threads) {
  // Not zeroed first: every byte is written by build_slice.
  std::shared_ptr<std::uint8_t[]> buffer(new std::uint8_t[kColors]);
  std::uint8_t* cube = buffer.get();
  storage_ = buffer;
  cube_ = cube;
  if (threads == 0) threads = std::clamp(std::thread::hardware_concurrency(), 1u, 4u);
  std::vector<std::vector<std::uint32_t>> palettes(threads);
  std::vector<char> ok(threads, 1);
  const auto slice = [&](unsigned t) {
    return static_cast<std::uint32_t>((std::uint64_t{kColors} * t) / threads);
  };
  {
    std::vector<std::thread> workers;
    for (unsigned t = 1; t < threads; ++t)
      workers.emplace_back(
          [&, t] { ok[t] = build_slice(table, slice(t), slice(t + 1), cube, palettes[t]); });
    ok[0] = build_slice(table, 0, slice(1), cube, palettes[0]);
    for (std::thread& w : workers) w.join();
  }
  if (std::find(ok.begin(), ok.end(), 0) != ok.end()) too_many_masks();
  palette_ = palettes[0];
  std::vector<std::vector<std::uint8_t>> remap(threads);
  bool identity = true;
  for (unsigned t = 1; t < threads; ++t) {
    for (std::uint32_t m : palettes[t]) {
      auto at = std::find(palette_.begin(), palette_.end(), m);
      if (at == palette_.end()) {
        if (palette_.size() == 256) too_many_masks();
        at = palette_.insert(palette_.end(), m);
      }
      remap[t].push_back(static_cast<std::uint8_t>(at - palette_.begin()));
      identity &= remap[t].back() == remap[t].size() - 1;
    }
  }
  if (identity) return;
  std::vector<std::thread> workers;
  for (unsigned t = 1; t < threads; ++t)
    workers.emplace_back([&, t] {
      const std::vector<std::uint8_t>& r = remap[t];
      for (std::uint32_t rgb = slice(t); rgb < slice(t + 1); ++rgb) cube[rgb] = r[cube[rgb]];
    });
  for (std::thread& w : workers) w.join();
}

// Row by row so that non-continuous (ROI) images work too.
void ColorCube::classify_image(const cv::Mat& rgb, cv::Mat& masks) const {
  if (rgb.type() != CV_8UC3) throw InputError("ColorCube::classify_image: expected CV_8UC3 RGB");
  masks.create(rgb.rows, rgb.cols, CV_32SC1);
  for (int y = 0; y < rgb.rows; ++y) {
    const std::uint8_t* src = rgb.ptr<std::uint8_t>(y);
    std::uint32_t* dst = masks.ptr<std::uint32_t>(y);
    for (int x = 0; x < rgb.cols; ++x, src += 3) dst[x] = classify(src[0], src[1], src[2]);
  }
}

// Rendered frames are flat-shaded: after a pixel, as long as the next four equal it (one
// 12-byte compare) they are skipped together; a pixel that differs is looked up in the
// cube, and a new segment starts only where the index (hence the mask) changes.
void ColorCube::segment_row(const std::uint8_t* rgb, int width, std::vector<MaskSegment>& segments,
                            std::uint8_t* index_row) const {
  segments.clear();
  std::uint32_t prev_key = 0xFFFFFFFFu;
  std::uint8_t pattern[12];
  int idx = 0, cur = -1;
  for (int x = 0; x < width;) {
    const std::uint8_t* p = rgb + 3 * x;
    const std::uint32_t key =
        (static_cast<std::uint32_t>(p[0]) << 16) | (static_cast<std::uint32_t>(p[1]) << 8) | p[2];
    if (key != prev_key) {
      idx = cube_[key];
      prev_key = key;
      for (int k = 0; k < 12; k += 3) std::memcpy(pattern + k, p, 3);
      if (idx != cur) {
        segments.push_back({x, palette_[idx]});
        cur = idx;
      }
    }
    if (index_row) index_row[x] = static_cast<std::uint8_t>(idx);
    ++x;
    while (x + 4 <= width && std::memcmp(rgb + 3 * x, pattern, 12) == 0) {
      if (index_row) std::memset(index_row + x, idx, 4);
      x += 4;
    }
  }
}

// Classify and seed-fill in one pass over the rows.
std::vector<Region> seed_fill_fast(const cv::Mat& rgb, const ColorCube& cube, const ColorSpec& spec,
                                   cv::Mat* index) {
  if (rgb.type() != CV_8UC3) throw InputError("seed_fill_fast: expected CV_8UC3 RGB");
  if (index) index->create(rgb.rows, rgb.cols, CV_8UC1);
  SeedFill fill(spec, rgb.cols);
  std::vector<MaskSegment> segments;
  segments.reserve(256);
  for (int y = 0; y < rgb.rows; ++y) {
    cube.segment_row(rgb.ptr<std::uint8_t>(y), rgb.cols, segments,
                     index ? index->ptr<std::uint8_t>(y) : nullptr);
    fill.add_row(segments.data(), segments.size());
  }
  return fill.finish();
}

}  // namespace spotkick::vision
