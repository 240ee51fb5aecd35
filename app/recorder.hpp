// `run --record DIR`: camera.mp4 (the head camera with the vision overlay and the FSM
// state), overview.mp4 (a fixed camera over the penalty area) and trace.jsonl; plus stills
// camera_kick.png and overview_kick.png of the tick the kick starts (state q4), for reports.
#pragma once

#include <fstream>
#include <memory>
#include <string>

#include "app/video_file.hpp"
#include "sim/episode/episode.hpp"

namespace spotkick::app {

class Recorder {
 public:
  /// Opens the files in DIR (created if missing); FPS is the control rate.
  Recorder(const std::string& dir, double fps, const vision::ColorSpec& spec);
  /// Appends one control tick.
  void add(const sim::FrameInfo& frame);
  /// Overview frame size requested from the episode.
  static constexpr int kOverviewWidth = 640, kOverviewHeight = 360;

 private:
  std::string dir_;
  double fps_;
  const vision::ColorSpec& spec_;
  VideoFile camera_, overview_;
  std::ofstream trace_;
  bool still_written_ = false;
};

}  // namespace spotkick::app
