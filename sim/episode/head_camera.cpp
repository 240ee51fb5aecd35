#include "sim/episode/head_camera.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "sim/episode/episode.hpp"
#include "sim/render/render_gl.hpp"

namespace spotkick::sim {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

void add_pixel_noise(cv::Mat& rgb, double sigma, Rng& rng) {
  for (int y = 0; y < rgb.rows; ++y) {
    unsigned char* row = rgb.ptr<unsigned char>(y);
    for (int i = 0; i < rgb.cols * 3; ++i) {
      const double v = row[i] + sigma * rng.normal();
      row[i] = static_cast<unsigned char>(std::clamp(std::lround(v), 0L, 255L));
    }
  }
}

HeadCamera::HeadCamera(const CameraDef& def, const LightingDef& lighting,
                       std::shared_ptr<const LensRemap> lens, EglContext& context, Rng noise,
                       PhaseProfile& profile, DrawFn draw, PoseFn pose)
    : def_(def),
      lighting_(lighting),
      noise_rng_(noise),
      profile_(profile),
      draw_(std::move(draw)),
      pose_(std::move(pose)) {
  render_view_.intrinsics = def.intrinsics();
  context.make_current();
  if (lens) {
    render_view_.intrinsics = lens->source();
    sensor_ = std::make_unique<Sensor>(def.sensor, def.width, def.height);
    const std::shared_ptr<const LensRemap> l = std::move(lens);
    sensor_->set_optics(l->source().width, l->source().height, l->camera_row_of_source_row(),
                        [l](const cv::Mat& in, cv::Mat& out) { l->apply(in, out); });
    subframe_times_ = sensor_->begin_frame(0.0).times_s;
  }
  // The realistic camera's sensor takes linear light, unclipped.
  renderer_ = std::make_unique<Renderer>(context, render_view_.intrinsics.width,
                                         render_view_.intrinsics.height, RenderMode::fast,
                                         sensor_ ? PixelFormat::linear_float : PixelFormat::rgb8);
}

HeadCamera::~HeadCamera() = default;

void HeadCamera::render_subframe(int i) {
  Clock::time_point t0 = Clock::now();
  CameraView view = render_view_;
  view.world_from_camera = pose_();
  renderer_->render(draw_(), view, wide_);
  ++profile_.subframes_rendered;
  profile_.render_s += seconds_since(t0);
  t0 = Clock::now();
  sensor_->add_subframe(i, wide_, lighting_.level_at(subframe_times_[static_cast<size_t>(i)]));
  if (after_subframe_) after_subframe_(i);
  profile_.camera_s += seconds_since(t0);
}

void HeadCamera::expose_until(double t_s) {
  if (!sensor_) return;
  while (next_subframe_ < subframe_times_.size() && subframe_times_[next_subframe_] <= t_s + 1e-9)
    render_subframe(static_cast<int>(next_subframe_++));
}

void HeadCamera::capture(long long tick) {
  if (sensor_) {
    // The sub-frames not yet taken during the physics steps (the last is due now).
    while (next_subframe_ < subframe_times_.size())
      render_subframe(static_cast<int>(next_subframe_++));
    const Clock::time_point t0 = Clock::now();
    if (profile_.frames_rendered == 0) sensor_->settle();  // the camera was on before
    const double period_s = 1.0 / def_.rate_hz;
    sensor_->develop(noise_rng_, period_s, image_);
    subframe_times_ = sensor_->begin_frame((tick + 1) * period_s).times_s;
    next_subframe_ = 0;
    ++profile_.frames_rendered;
    profile_.camera_s += seconds_since(t0);
    return;
  }
  const Clock::time_point t0 = Clock::now();
  CameraView view = render_view_;
  view.world_from_camera = pose_();
  renderer_->render(draw_(), view, image_);
  ++profile_.frames_rendered;
  ++profile_.subframes_rendered;
  if (def_.noise_sigma > 0) add_pixel_noise(image_, def_.noise_sigma, noise_rng_);
  profile_.render_s += seconds_since(t0);
}

const vision::VisionResult& PerceptDelivery::deliver(long long tick,
                                                     const vision::VisionResult& result,
                                                     PhaseProfile& profile) {
  // Nominal frame times (tick k at k / rate), so a latency of one frame is exactly one tick
  // although ticks fall on the physics step grid.
  const double nominal = tick / def_.rate_hz;
  if (def_.drop_rate > 0 && drop_rng_.uniform() < def_.drop_rate)
    ++profile.frames_dropped;
  else
    in_flight_.push_back({nominal + def_.latency_s, result});
  seen_ = vision::VisionResult{};
  while (!in_flight_.empty() && in_flight_.front().arrives_s <= nominal + 1e-9) {
    seen_ = std::move(in_flight_.front().result);
    in_flight_.pop_front();
  }
  return seen_;
}

}  // namespace spotkick::sim
