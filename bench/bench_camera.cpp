// The realistic camera's image stages at 320x240 (sim/camera/): the lens remap of a float
// render, the sensor's develop (sub-frame blend, exposure with shot and read noise, the auto
// exposure and white balance loops) and the optional JPEG round trip. Baseline printed in the
// same run: a plain copy of the same float frame (memory bandwidth), which no stage can beat.
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "common/rng.hpp"
#include "sim/camera/lens_remap.hpp"
#include "sim/camera/sensor.hpp"

namespace {

using namespace spotkick;

vision::CameraIntrinsics camera() {
  vision::CameraIntrinsics k = vision::CameraIntrinsics::from_hfov(320, 240, 60.0 * M_PI / 180);
  k.distortion = {-0.30, 0.10, 0.0005, -0.0003, 0.0};
  return k;
}

cv::Mat scene(int w, int h) {
  cv::Mat m(h, w, CV_32FC3);
  cv::randu(m, 0.0f, 1.0f);
  return m;
}

void BM_CopyBaseline(benchmark::State& state) {
  const cv::Mat in = scene(320, 240);
  cv::Mat out;
  for (auto _ : state) {
    in.copyTo(out);
    benchmark::DoNotOptimize(out.data);
  }
}
BENCHMARK(BM_CopyBaseline)->Unit(benchmark::kMicrosecond);

void BM_LensRemap(benchmark::State& state) {
  const sim::LensRemap lens(camera());
  const cv::Mat in = scene(lens.source().width, lens.source().height);
  cv::Mat out;
  for (auto _ : state) {
    lens.apply(in, out);
    benchmark::DoNotOptimize(out.data);
  }
  state.counters["source_px"] = lens.source().width * lens.source().height;
}
BENCHMARK(BM_LensRemap)->Unit(benchmark::kMicrosecond);

// One frame of SUBFRAMES sub-frames through the sensor (add + develop).
void BM_SensorDevelop(benchmark::State& state) {
  sim::SensorParams p;
  p.subframes = static_cast<int>(state.range(0));
  p.auto_white_balance = state.range(1) != 0;
  sim::Sensor sensor(p, 320, 240);
  const cv::Mat in = scene(320, 240);
  Rng rng(1);
  cv::Mat out;
  double t = 0;
  for (auto _ : state) {
    const sim::ExposureSchedule& s = sensor.begin_frame(t += 1.0 / 30);
    for (size_t i = 0; i < s.times_s.size(); ++i) sensor.add_subframe(static_cast<int>(i), in, 1.0);
    sensor.develop(rng, 1.0 / 30, out);
    benchmark::DoNotOptimize(out.data);
  }
}
BENCHMARK(BM_SensorDevelop)
    ->ArgNames({"subframes", "awb"})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({3, 1})
    ->Unit(benchmark::kMicrosecond);

void BM_JpegRoundTrip(benchmark::State& state) {
  cv::Mat in(240, 320, CV_8UC3);
  cv::randu(in, 0, 255);
  cv::GaussianBlur(in, in, {5, 5}, 2.0);  // an image-like spectrum, not white noise
  cv::Mat out;
  for (auto _ : state) {
    sim::jpeg_round_trip(in, static_cast<int>(state.range(0)), out);
    benchmark::DoNotOptimize(out.data);
  }
}
BENCHMARK(BM_JpegRoundTrip)->Arg(80)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
