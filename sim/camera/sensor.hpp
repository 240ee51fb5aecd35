// The image sensor behind the lens: what turns the light of a moving scene into the 8-bit
// frame a robot's camera delivers. One frame is built from sub-frame renders spread over the
// exposure and the rolling-shutter readout (so moving things blur and lean), then
//   linear light x exposure time  -> photo-electrons, with shot noise (Poisson, as a
//   Gaussian of variance n) plus read noise, x analog gain x white-balance gains,
//   clipped at the 8-bit output's saturation and quantised; optionally JPEG-compressed.
//   The full well is not a clip of its own: a channel whose white-balance gain is below 1
//   can hold more than full_well_e electrons unclipped (a simplification).
// Auto exposure and auto white balance are first-order control loops on the delivered
// frames, so a change of light is seen wrongly exposed until they catch up.
//
// Input: sub-frames of linear light as floats (the renderer's PixelFormat::linear_float), 1.0
// being the light a white surface sends back at the profile's nominal level: at the longest
// exposure and unity gain it gives full scale. All randomness comes from the caller's Rng.
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <vector>

#include "common/rng.hpp"

namespace spotkick::sim {

struct SensorParams {
  double exposure_max_s = 0.010;  ///< longest exposure auto exposure may use (then it adds gain)
  double exposure_min_s = 0.0005;
  double gain_max = 8.0;             ///< analog gain limit
  double readout_s = 0.020;          ///< rolling shutter: first row to last row
  int subframes = 2;                 ///< renders per frame over exposure + readout (1: none)
  double full_well_e = 6000.0;       ///< electrons at saturation (unity gain)
  double read_noise_e = 4.0;         ///< electrons, rms
  double ae_target = 0.18;           ///< mean linear frame intensity auto exposure aims at (0..1)
  double ae_time_constant_s = 0.25;  ///< auto exposure's lag
  bool auto_white_balance = true;
  double awb_time_constant_s = 1.0;
  int jpeg_quality = 0;  ///< 1..100; 0: raw frames
};

/// When the sub-frames of one frame are taken and how each image row weighs them.
struct ExposureSchedule {
  std::vector<double> times_s;  ///< sub-frame instants, ascending, the last <= readout end
  /// weight[r * n + i]: share of row R's exposure that sub-frame I stands for (rows sum to 1).
  std::vector<float> weight;
  double exposure_s = 0.0;
};

/// The schedule of a frame whose readout ends at READOUT_END_S, exposed EXPOSURE_S, with
/// HEIGHT rows (see SensorParams for the rest).
ExposureSchedule exposure_schedule(const SensorParams& p, double readout_end_s, double exposure_s,
                                   int height);

class Sensor {
 public:
  Sensor(const SensorParams& params, int width, int height);

  /// The schedule of the frame read out at READOUT_END_S, at the exposure auto exposure now
  /// chooses.
  const ExposureSchedule& begin_frame(double readout_end_s);
  /// What lies before the sensor when sub-frames are not camera-sized: a lens (LensRemap)
  /// taking INPUT_WIDTH x INPUT_HEIGHT renders to the camera's image. Sub-frames are then
  /// blended where they are drawn, before the lens (one remap a frame instead of one per
  /// sub-frame), each input row timed as the camera row SENSOR_ROW_OF_INPUT_ROW gives it.
  using Optics = std::function<void(const cv::Mat& in, cv::Mat& out)>;
  void set_optics(int input_width, int input_height, std::vector<int> sensor_row_of_input_row,
                  Optics optics);
  /// Sub-frame I of the current frame: linear light, CV_32FC3 or CV_32FC4 (RGBA, alpha
  /// ignored), camera-sized or the optics' input size; and the light level at its instant
  /// (1: the scenario's nominal light). Added into the frame's exposure at once (no copy).
  void add_subframe(int i, const cv::Mat& rgb, double light_level);
  /// The delivered frame (8-bit RGB) from the sub-frames added; then the control loops take
  /// their step of FRAME_PERIOD_S toward the new frame.
  void develop(Rng& rng, double frame_period_s, cv::Mat& out);
  /// Runs the control loops to convergence on the current sub-frames (the camera has been
  /// on for a while before the episode starts); call between add_subframe and develop.
  void settle();

  double exposure_s() const { return exposure_s_; }
  double gain() const { return gain_; }
  const cv::Vec3d& white_balance() const { return wb_; }
  const SensorParams& params() const { return params_; }

 private:
  const cv::Mat& light_on_sensor();  // the exposure's light, through the optics
  void expose(const cv::Mat& linear, Rng* rng, cv::Mat& out) const;  // no rng: no noise
  void control(const cv::Mat& frame, double dt_s);

  SensorParams params_;
  int width_, height_;
  ExposureSchedule schedule_;
  int input_width_, input_height_;
  std::vector<int> row_of_;  // sensor row of each input row
  Optics optics_;
  cv::Mat exposure_sum_;  // input-sized CV_32FC3: the sub-frames added so far, weighted
  cv::Mat on_sensor_;     // camera-sized, after the optics
  double exposure_s_, gain_ = 1.0;
  cv::Vec3d wb_{1.0, 1.0, 1.0};
};

/// Compresses RGB to a JPEG at QUALITY (libjpeg, 4:2:0) and decodes it back into OUT.
void jpeg_round_trip(const cv::Mat& rgb, int quality, cv::Mat& out);

}  // namespace spotkick::sim
