// common/image_io against OpenCV's imgcodecs (linked here only, as an independent codec).
#include "common/image_io.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/error.hpp"
#include "common/rng.hpp"

namespace spotkick {
namespace {

// A BGR test image with smooth gradients and seeded noise (JPEG-friendly but not flat).
cv::Mat test_image(int w, int h, std::uint64_t seed) {
  Rng rng(seed);
  cv::Mat img(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img.at<cv::Vec3b>(y, x) =
          cv::Vec3b(static_cast<uchar>((x * 255) / w), static_cast<uchar>((y * 255) / h),
                    static_cast<uchar>(rng.uniform() * 255.0));
  return img;
}

std::string temp(const std::string& name) { return ::testing::TempDir() + "/" + name; }

TEST(ImageIo, PngWrittenHereDecodesInOpenCvToTheSamePixels) {
  const cv::Mat bgr = test_image(37, 23, 1);  // odd sizes: no row padding assumptions
  write_png_file(temp("a.png"), bgr.cols, bgr.rows, 3, bgr.data, bgr.step, true);
  const cv::Mat back = cv::imread(temp("a.png"), cv::IMREAD_COLOR);
  ASSERT_EQ(back.size(), bgr.size());
  EXPECT_EQ(cv::norm(back, bgr, cv::NORM_INF), 0.0);
  // A view into a larger image (rows farther apart than the width) and grey images.
  const cv::Mat roi = test_image(64, 40, 2)(cv::Rect(5, 3, 30, 20));
  write_png_file(temp("roi.png"), roi.cols, roi.rows, 3, roi.data, roi.step, true);
  EXPECT_EQ(cv::norm(cv::imread(temp("roi.png")), roi, cv::NORM_INF), 0.0);
  cv::Mat grey;
  cv::extractChannel(bgr, grey, 2);
  write_png_file(temp("g.png"), grey.cols, grey.rows, 1, grey.data, grey.step, false);
  EXPECT_EQ(cv::norm(cv::imread(temp("g.png"), cv::IMREAD_GRAYSCALE), grey, cv::NORM_INF), 0.0);
}

TEST(ImageIo, PngAndJpegFromOpenCvReadToTheSameRgb) {
  const cv::Mat bgr = test_image(41, 29, 3);
  ASSERT_TRUE(cv::imwrite(temp("b.png"), bgr));
  ASSERT_TRUE(cv::imwrite(temp("b.jpg"), bgr));
  for (const char* name : {"b.png", "b.jpg"}) {
    const Image8 rgb = read_rgb_image(temp(name));
    ASSERT_EQ(rgb.width, 41) << name;
    ASSERT_EQ(rgb.height, 29) << name;
    const cv::Mat mine(rgb.height, rgb.width, CV_8UC3,
                       const_cast<std::uint8_t*>(rgb.pixels.data()));
    cv::Mat theirs;
    cv::cvtColor(cv::imread(temp(name), cv::IMREAD_COLOR), theirs, cv::COLOR_BGR2RGB);
    // Both decode with the same libjpeg-turbo; PNG is lossless.
    EXPECT_EQ(cv::norm(mine, theirs, cv::NORM_INF), 0.0) << name;
  }
}

TEST(ImageIo, BrokenFilesAreInputErrorsNamingTheFile) {
  const cv::Mat bgr = test_image(32, 32, 4);
  ASSERT_TRUE(cv::imwrite(temp("whole.png"), bgr));
  ASSERT_TRUE(cv::imwrite(temp("whole.jpg"), bgr));
  for (const char* name : {"whole.png", "whole.jpg"}) {
    std::ifstream in(temp(name), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string cut = temp(std::string("cut_") + name);
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    // libjpeg would fill a truncated JPEG with grey and only warn: refused too.
    try {
      read_rgb_image(cut);
      ADD_FAILURE() << name << ": a truncated file was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(cut + ": cannot decode the image (broken or truncated)"),
                std::string::npos)
          << e.what();
    }
  }
  std::ofstream(temp("text.png")) << "not an image at all";
  EXPECT_THROW(read_rgb_image(temp("text.png")), InputError);
  EXPECT_THROW(read_rgb_image(temp("missing.png")), InputError);
  EXPECT_THROW(write_png_file(temp("no_such_dir/x.png"), 2, 2, 3, bgr.data, bgr.step, true),
               InputError);
}

}  // namespace
}  // namespace spotkick
