#include "vision/color_table.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "vision/hsi.hpp"

namespace spotkick::vision {

namespace {

// Sets BIT in TABLE for every hue of [lo, hi], wrapping through 0 when lo > hi.
void mark_hue(std::array<std::uint32_t, 256>& table, int lo, int hi, std::uint32_t bit) {
  for (int h = 0; h < 256; ++h)
    if (lo <= hi ? (h >= lo && h <= hi) : (h >= lo || h <= hi)) table[h] |= bit;
}

// Sets BIT in TABLE for every value of [lo, hi].
void mark_range(std::array<std::uint32_t, 256>& table, int lo, int hi, std::uint32_t bit) {
  for (int v = lo; v <= hi; ++v) table[v] |= bit;
}

// Projects one box onto the three axes.
void mark_box(const ColorBox& box, std::uint32_t bit, std::array<std::uint32_t, 256>& h,
              std::array<std::uint32_t, 256>& s, std::array<std::uint32_t, 256>& i) {
  mark_hue(h, box.hue_lo, box.hue_hi, bit);
  mark_range(s, box.sat_min, box.sat_max, bit);
  mark_range(i, box.int_lo, box.int_hi, bit);
}

// Bad bounds would index past the tables; the loader never produces them.
void check_box(const ColorBox& box, const std::string& name) {
  for (int v : {box.hue_lo, box.hue_hi, box.sat_min, box.sat_max, box.int_lo, box.int_hi})
    if (v < 0 || v > 255)
      throw InputError("ColorTable: class '" + name + "' has a bound " + std::to_string(v) +
                       " outside [0, 255]");
}

}  // namespace

// Builds the three per-axis tables once; the object is read-only afterwards.
ColorTable::ColorTable(const ColorSpec& spec) {
  if (!std::isfinite(spec.a)) throw InputError("ColorTable: formula (2) slope a is not finite");
  // For an integer s, s > t holds exactly when s > floor(t); clamped to [-1, 255] it
  // still decides every s in 0..255 the same way.
  for (int i = 0; i < 256; ++i)
    chroma_threshold_[i] = static_cast<int>(
        std::clamp(std::floor(255.0 - spec.a * static_cast<double>(i)), -1.0, 255.0));
  if (spec.classes.size() > static_cast<size_t>(kMaxClasses))
    throw InputError("ColorTable: more than 16 classes");
  for (size_t j = 0; j < spec.classes.size(); ++j) {
    const ColorClass& c = spec.classes[j];
    const int k = static_cast<int>(j);
    check_box(c.strict, c.name);
    check_box(c.loose, c.name);
    const std::uint32_t both = strict_bit(k) | loose_bit(k);
    (c.kind == ColorKind::chromatic ? chromatic_bits_ : achromatic_bits_) |= both;
    mark_box(c.strict, strict_bit(k), h_class_, s_class_, i_class_);
    mark_box(c.loose, loose_bit(k), h_class_, s_class_, i_class_);
  }
}

// Row by row so that non-continuous (ROI) images work too.
void ColorTable::classify_image(const cv::Mat& rgb, cv::Mat& masks) const {
  if (rgb.type() != CV_8UC3) throw InputError("ColorTable::classify_image: expected CV_8UC3 RGB");
  masks.create(rgb.rows, rgb.cols, CV_32SC1);
  for (int y = 0; y < rgb.rows; ++y) {
    const std::uint8_t* src = rgb.ptr<std::uint8_t>(y);
    std::uint32_t* dst = masks.ptr<std::uint32_t>(y);
    for (int x = 0; x < rgb.cols; ++x, src += 3) dst[x] = classify(src[0], src[1], src[2]);
  }
}

// The definition the tables must reproduce: every box, compared directly.
std::uint32_t classify_brute_force(const ColorSpec& spec, std::uint8_t r, std::uint8_t g,
                                   std::uint8_t b) {
  const Hsi8 q = quantize_hsi(r, g, b);
  const ColorKind kind = is_chromatic(q, spec.a) ? ColorKind::chromatic : ColorKind::achromatic;
  std::uint32_t m = 0;
  for (size_t j = 0; j < spec.classes.size() && j < static_cast<size_t>(kMaxClasses); ++j) {
    const ColorClass& c = spec.classes[j];
    if (c.kind != kind) continue;
    const int k = static_cast<int>(j);
    if (c.strict.contains(q.h, q.s, q.i)) m |= strict_bit(k);
    if (c.loose.contains(q.h, q.s, q.i)) m |= loose_bit(k);
  }
  return m;
}

namespace {
template <class T>
void append_bytes(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}
}  // namespace

std::string ColorTable::fingerprint() const {
  std::string out;
  append_bytes(out, h_class_);
  append_bytes(out, s_class_);
  append_bytes(out, i_class_);
  append_bytes(out, chroma_threshold_);
  append_bytes(out, chromatic_bits_);
  append_bytes(out, achromatic_bits_);
  return out;
}

}  // namespace spotkick::vision
