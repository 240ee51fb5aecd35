#include "vision/color_cube.hpp"

#include <unordered_map>

#include "common/error.hpp"

namespace spotkick::vision {

// One pass over the cube; masks are interned into the palette as they appear.
ColorCube::ColorCube(const ColorTable& table) : cube_(std::size_t{1} << 24) {
  std::unordered_map<std::uint32_t, std::uint8_t> index;
  for (std::uint32_t rgb = 0; rgb < (1u << 24); ++rgb) {
    const std::uint32_t m = table.classify(rgb >> 16, (rgb >> 8) & 255, rgb & 255);
    auto it = index.find(m);
    if (it == index.end()) {
      if (palette_.size() == 256)
        throw InputError("ColorCube: more than 256 distinct class masks; use ColorTable");
      it = index.emplace(m, static_cast<std::uint8_t>(palette_.size())).first;
      palette_.push_back(m);
    }
    cube_[rgb] = it->second;
  }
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

}  // namespace spotkick::vision
