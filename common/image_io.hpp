// PNG and JPEG files through libpng's simplified API and libjpeg(-turbo), without OpenCV's
// imgcodecs: a program that reads or writes images this way does not load the ~240 shared
// libraries (GDAL, FFmpeg, GStreamer, ...) that imgcodecs pulls in at start-up.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace spotkick {

/// 8-bit pixels, rows top to bottom without padding; CHANNELS 1 (grey) or 3 (RGB).
struct Image8 {
  int width = 0;
  int height = 0;
  int channels = 3;
  std::vector<std::uint8_t> pixels;
};

/// Writes WIDTH x HEIGHT pixels of CHANNELS (1 or 3; 3 in B, G, R order when BGR) with rows
/// STRIDE bytes apart as a PNG; throws InputError naming PATH and libpng's reason.
void write_png_file(const std::string& path, int width, int height, int channels,
                    const std::uint8_t* data, std::size_t stride, bool bgr);

/// Decodes a PNG (any bit depth or colour type) or a baseline/progressive JPEG to 8-bit RGB;
/// throws InputError naming PATH and the decoder's reason. The caller caps the size first.
Image8 read_rgb_image(const std::string& path);

}  // namespace spotkick
