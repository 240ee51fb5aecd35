#include "app/recorder.hpp"

#include <sys/stat.h>

#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/overlay.hpp"
#include "common/error.hpp"
#include "sim/episode/result_json.hpp"

namespace spotkick::app {

namespace {

// Opens an MP4 writer through OpenCV's FFmpeg backend: H.264 (plays in browsers) when the
// encoder is there, else MPEG-4 part 2 with a note on stderr; names what failed otherwise.
void open_video(cv::VideoWriter& w, const std::string& path, double fps, const cv::Mat& first) {
  if (w.open(path, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps, first.size(), true)) return;
  if (w.open(path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, first.size(), true)) {
    std::fprintf(stderr,
                 "record: no H.264 encoder in this FFmpeg; %s is MPEG-4 part 2 (plays in VLC "
                 "and ffplay, not in most browsers)\n",
                 path.c_str());
    return;
  }
  throw InputError(path + ": cannot open an MP4 writer (OpenCV videoio/FFmpeg)");
}

}  // namespace

Recorder::Recorder(const std::string& dir, double fps, const vision::ColorSpec& spec)
    : dir_(dir), fps_(fps), spec_(spec) {
  ::mkdir(dir.c_str(), 0755);
  trace_.open(dir + "/trace.jsonl");
  if (!trace_) throw InputError(dir + "/trace.jsonl: cannot write");
}

void Recorder::add(const sim::FrameInfo& f) {
  trace_ << sim::trace_to_json(*f.trace).dump() << "\n";
  char time[32];
  std::snprintf(time, sizeof time, "t=%.2f s", f.time_s);
  const std::string state = f.trace->state_path + "  " + f.trace->letter;

  cv::Mat camera;
  cv::cvtColor(*f.image, camera, cv::COLOR_RGB2BGR);
  draw_regions(camera, f.vision->regions, spec_);
  draw_ball(camera, f.vision->percepts.ball);
  draw_label(camera, state, 0);
  draw_label(camera, time, 1);
  if (!camera_.isOpened()) open_video(camera_, dir_ + "/camera.mp4", fps_, camera);
  camera_.write(camera);

  // The still: the first frame in which the behaviour asks for the kick (whatever its
  // table calls that state).
  const bool still = !still_written_ && f.trace->motion.kind == robot::MotionRequest::Kind::kick;
  if (still) {
    cv::imwrite(dir_ + "/camera_kick.png", camera);
    still_written_ = true;
  }
  if (f.overview) {
    cv::Mat overview;
    cv::cvtColor(*f.overview, overview, cv::COLOR_RGB2BGR);
    draw_label(overview, std::string(time) + "  " + state, 0);
    if (!overview_.isOpened()) open_video(overview_, dir_ + "/overview.mp4", fps_, overview);
    overview_.write(overview);
    if (still) cv::imwrite(dir_ + "/overview_kick.png", overview);
  }
}

}  // namespace spotkick::app
