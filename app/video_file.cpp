#include "app/video_file.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <vector>

#include "app/video_module.h"
#include "common/error.hpp"

namespace spotkick::app {

namespace {

struct Module {
  decltype(&spotkick_video_open) open = nullptr;
  decltype(&spotkick_video_write) write = nullptr;
  decltype(&spotkick_video_close) close = nullptr;
  std::string error;  // why it could not be loaded
};

std::string program_dir() {
  std::vector<char> buf(4096);
  const ssize_t n = ::readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  if (n <= 0) return ".";
  const std::string exe(buf.data(), static_cast<size_t>(n));
  return exe.substr(0, exe.find_last_of('/'));
}

// Loaded once per process, kept for its life (FFmpeg's libraries are not unload-safe).
const Module& module() {
  static Module m;
  static std::once_flag once;
  std::call_once(once, [] {
    // SPOTKICK_VIDEO_MODULE, when set, is the only place tried.
    std::vector<std::string> candidates;
    const std::string dir = program_dir();
    if (const char* env = std::getenv("SPOTKICK_VIDEO_MODULE"))
      candidates = {env};
    else
      candidates = {dir + "/libspotkick_video.so", dir + "/../lib/spotkick/libspotkick_video.so"};
    std::string tried;
    for (const std::string& path : candidates) {
      void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle) {
        tried += (tried.empty() ? "" : "; ") + std::string(::dlerror());
        continue;
      }
      m.open = reinterpret_cast<decltype(m.open)>(::dlsym(handle, "spotkick_video_open"));
      m.write = reinterpret_cast<decltype(m.write)>(::dlsym(handle, "spotkick_video_write"));
      m.close = reinterpret_cast<decltype(m.close)>(::dlsym(handle, "spotkick_video_close"));
      if (m.open && m.write && m.close) return;
      tried += "; " + path + ": not a spotkick video module";
      m = Module{};
    }
    m.error = "the video module libspotkick_video.so was not found (" + tried + ")";
  });
  return m;
}

}  // namespace

VideoFile::~VideoFile() {
  if (writer_) module().close(writer_);
}

void VideoFile::open(const std::string& path, double fps, const cv::Mat& first) {
  const Module& m = module();
  if (!m.open) throw InputError(path + ": cannot write a video: " + m.error);
  char message[512];
  writer_ = m.open(path.c_str(), fps, first.cols, first.rows, message, sizeof message);
  if (!writer_) throw InputError(path + ": " + message);
  if (message[0]) std::fprintf(stderr, "record: %s: %s\n", path.c_str(), message);
  path_ = path;
}

void VideoFile::write(const cv::Mat& bgr) {
  if (module().write(writer_, bgr.data, bgr.cols, bgr.rows, bgr.step) != 0)
    throw InputError(path_ + ": writing a video frame failed");
}

}  // namespace spotkick::app
