#include "app/image_files.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <vector>

#include "common/error.hpp"
#include "common/image_io.hpp"

namespace spotkick::app {

namespace fs = std::filesystem;

void check_png_output(const std::string& flag, const std::string& path) {
  const auto fail = [&](const std::string& why) {
    throw InputError(flag + " '" + path + "': " + why);
  };
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext != ".png") fail("the file name must end in .png");
  std::error_code ec;
  if (fs::is_directory(path, ec)) fail("is a directory");
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    fs::create_directories(parent, ec);
    if (ec) fail("cannot create its folder: " + ec.message());
  }
}

void write_png(const std::string& flag, const std::string& path, const cv::Mat& bgr) {
  check_png_output(flag, path);
  if (bgr.depth() != CV_8U || (bgr.channels() != 3 && bgr.channels() != 1))
    throw InputError(flag + " '" + path + "': cannot write the PNG: not an 8-bit image");
  try {
    write_png_file(path, bgr.cols, bgr.rows, bgr.channels(), bgr.data, bgr.step, true);
  } catch (const InputError& e) {
    throw InputError(flag + " " + e.what());
  }
}

namespace {

unsigned be32(const unsigned char* p) {
  return (unsigned(p[0]) << 24) | (unsigned(p[1]) << 16) | (unsigned(p[2]) << 8) | p[3];
}

// Width and height from a PNG's IHDR or a JPEG's first SOF marker; {0, 0} if not found.
std::pair<long long, long long> header_size(const std::vector<unsigned char>& h, bool& known) {
  known = true;
  static const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (h.size() >= 24 && std::equal(png, png + 8, h.begin())) return {be32(&h[16]), be32(&h[20])};
  if (h.size() >= 4 && h[0] == 0xff && h[1] == 0xd8) {
    for (size_t i = 2; i + 9 < h.size();) {
      if (h[i] != 0xff) return {0, 0};
      const unsigned char marker = h[i + 1];
      const size_t len = (size_t(h[i + 2]) << 8) | h[i + 3];
      // SOF0..SOF15 except DHT (c4), JPG (c8) and DAC (cc) carry the frame size.
      if (marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc)
        return {(size_t(h[i + 7]) << 8) | h[i + 8], (size_t(h[i + 5]) << 8) | h[i + 6]};
      i += 2 + len;
    }
    return {0, 0};
  }
  known = false;
  return {0, 0};
}

}  // namespace

cv::Mat read_image(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path + ": no such image file");
  if (!fs::is_regular_file(path, ec))
    throw InputError(path + ": not a regular file (a folder, device or FIFO)");
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> head(1 << 16);
  in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  bool known = false;
  const auto [w, h] = header_size(head, known);
  if (!known) throw InputError(path + ": not a PNG or JPEG image");
  if (w > kMaxImageSide || h > kMaxImageSide || w * h > kMaxImagePixels)
    throw InputError(path + ": the header says " + std::to_string(w) + "x" + std::to_string(h) +
                     " pixels; at most " + std::to_string(kMaxImageSide) + " per side and " +
                     std::to_string(kMaxImagePixels) + " in all");
  Image8 rgb = read_rgb_image(path);
  cv::Mat bgr;
  cv::cvtColor(cv::Mat(rgb.height, rgb.width, CV_8UC3, rgb.pixels.data()), bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

}  // namespace spotkick::app
