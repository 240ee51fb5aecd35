// An MP4 file written through libspotkick_video.so (app/video_module.h), which is loaded on
// the first open: only `run --record` loads OpenCV's videoio and FFmpeg. The module is
// looked up next to the program (the build tree), then in ../lib/spotkick/ beside it (an
// installed tree); SPOTKICK_VIDEO_MODULE, when set, is the only path tried.
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace spotkick::app {

class VideoFile {
 public:
  VideoFile() = default;
  ~VideoFile();
  VideoFile(const VideoFile&) = delete;
  VideoFile& operator=(const VideoFile&) = delete;

  /// Opens PATH for frames the size of FIRST (8-bit BGR); throws InputError naming PATH and
  /// the reason (module not found, no encoder). A codec fallback is noted on stderr.
  void open(const std::string& path, double fps, const cv::Mat& first);
  bool is_open() const { return writer_ != nullptr; }
  /// Appends one frame the size given to open().
  void write(const cv::Mat& bgr);

 private:
  std::string path_;
  void* writer_ = nullptr;
};

}  // namespace spotkick::app
