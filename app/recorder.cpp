#include "app/recorder.hpp"

#include <sys/stat.h>

#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "app/overlay.hpp"
#include "common/error.hpp"
#include "common/image_io.hpp"
#include "sim/episode/result_json.hpp"

namespace spotkick::app {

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
  if (!camera_.is_open()) camera_.open(dir_ + "/camera.mp4", fps_, camera);
  camera_.write(camera);

  // The still: the first frame in which the behaviour asks for the kick (whatever its
  // table calls that state).
  const bool still = !still_written_ && f.trace->motion.kind == robot::MotionRequest::Kind::kick;
  if (still) {
    write_png_file(dir_ + "/camera_kick.png", camera.cols, camera.rows, 3, camera.data, camera.step,
                   true);
    still_written_ = true;
  }
  if (f.overview) {
    cv::Mat overview;
    cv::cvtColor(*f.overview, overview, cv::COLOR_RGB2BGR);
    draw_label(overview, std::string(time) + "  " + state, 0);
    if (!overview_.is_open()) overview_.open(dir_ + "/overview.mp4", fps_, overview);
    overview_.write(overview);
    if (still)
      write_png_file(dir_ + "/overview_kick.png", overview.cols, overview.rows, 3, overview.data,
                     overview.step, true);
  }
}

}  // namespace spotkick::app
