// Image files at the command line: PNG outputs checked before any work is done (so a bad
// --out, --overlay or --plot is exit 2 naming the flag, not an OpenCV error at the end) and
// input images capped in size before they are decoded.
#pragma once

#include <string>

#include <opencv2/core.hpp>

namespace spotkick::app {

/// Largest input image accepted: 16384 pixels per side and 2^28 pixels (a 16384 x 16384
/// RGB frame is already 768 MiB decoded; a robot camera is far below either).
constexpr int kMaxImageSide = 16384;
constexpr long long kMaxImagePixels = 1LL << 28;

/// Checks that FLAG's PATH can take a PNG: a name ending in .png, not a folder; creates
/// missing parent folders. Throws InputError naming the flag and the path.
void check_png_output(const std::string& flag, const std::string& path);

/// Writes BGR to PATH as PNG; a failure is an InputError naming FLAG and PATH.
void write_png(const std::string& flag, const std::string& path, const cv::Mat& bgr);

/// Reads a PNG or JPEG as BGR. The header's size is checked against the caps above before
/// the pixels are decoded; a non-regular file, another format or a broken file is an
/// InputError naming PATH.
cv::Mat read_image(const std::string& path);

}  // namespace spotkick::app
