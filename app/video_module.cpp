// libspotkick_video.so: cv::VideoWriter behind the C interface of video_module.h.
#include "app/video_module.h"

#include <opencv2/videoio.hpp>

#include <cstdio>
#include <exception>

namespace {

void say(char* message, size_t size, const char* text) {
  if (message && size > 0) std::snprintf(message, size, "%s", text);
}

}  // namespace

extern "C" void* spotkick_video_open(const char* path, double fps, int width, int height,
                                     char* message, size_t message_size) {
  say(message, message_size, "");
  try {
    auto* w = new cv::VideoWriter();
    const cv::Size size(width, height);
    if (w->open(path, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps, size, true)) return w;
    if (w->open(path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, size, true)) {
      say(message, message_size,
          "no H.264 encoder in this FFmpeg; the file is MPEG-4 part 2 (plays in VLC and "
          "ffplay, not in most browsers)");
      return w;
    }
    delete w;
    say(message, message_size, "cannot open an MP4 writer (OpenCV videoio/FFmpeg)");
  } catch (const std::exception& e) {
    say(message, message_size, e.what());
  }
  return nullptr;
}

extern "C" int spotkick_video_write(void* writer, const unsigned char* bgr, int width, int height,
                                    size_t step) {
  try {
    const cv::Mat frame(height, width, CV_8UC3, const_cast<unsigned char*>(bgr), step);
    static_cast<cv::VideoWriter*>(writer)->write(frame);
    return 0;
  } catch (const std::exception&) {
    return 1;
  }
}

extern "C" void spotkick_video_close(void* writer) { delete static_cast<cv::VideoWriter*>(writer); }
