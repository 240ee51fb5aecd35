#include "sim/camera/sensor.hpp"

#include "sim/camera/illuminant.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>

namespace spotkick::sim {

namespace {

// Inverse of the standard normal CDF (Acklam's rational approximation, relative error
// below 1.2e-9): enough for a table of pixel-noise quantiles.
double normal_quantile(double p) {
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                                 -2.759285104469687e+02, 1.383577518672690e+02,
                                 -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                                 -1.556989798598866e+02, 6.680131188771972e+01,
                                 -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                                 -2.400758277161838e+00, -2.549732539343734e+00,
                                 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01,
                                 2.445134137142996e+00, 3.754408661907416e+00};
  const double lo = 0.02425;
  if (p < lo) {
    const double q = std::sqrt(-2 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  if (p > 1 - lo) return -normal_quantile(1 - p);
  const double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

// Pixel noise needs a quarter of a million normals a frame: four 16-bit indices per 64-bit
// draw into a table of the normal's 65536 quantiles (at (i + 0.5) / 65536: variance 0.9997,
// tails cut at 4.3 sigma) instead of Box-Muller's logarithm per pair.
class FastNormal {
 public:
  explicit FastNormal(Rng& rng) : rng_(rng) {}
  float next() {
    if (left_ == 0) {
      bits_ = rng_.next_u64();
      left_ = 4;
    }
    const auto i = static_cast<size_t>(bits_ & 0xffffu);
    bits_ >>= 16;
    --left_;
    return table()[i];
  }

 private:
  static const std::array<float, 65536>& table() {
    static const std::array<float, 65536> t = [] {
      std::array<float, 65536> q{};
      for (size_t i = 0; i < q.size(); ++i)
        q[i] = static_cast<float>(normal_quantile((static_cast<double>(i) + 0.5) / 65536.0));
      return q;
    }();
    return t;
  }
  Rng& rng_;
  std::uint64_t bits_ = 0;
  int left_ = 0;
};

}  // namespace

ExposureSchedule exposure_schedule(const SensorParams& p, double readout_end_s, double exposure_s,
                                   int height) {
  ExposureSchedule s;
  s.exposure_s = exposure_s;
  const int n = std::max(1, p.subframes);
  const double span = exposure_s + p.readout_s;
  const double start = readout_end_s - span, slot = span / n;
  for (int i = 0; i < n; ++i)
    s.times_s.push_back(n == 1 ? readout_end_s : start + (i + 0.5) * slot);
  s.weight.assign(static_cast<size_t>(height) * n, 0.0f);
  for (int r = 0; r < height; ++r) {
    // Row R is exposed over [end - exposure, end], its end moving down the readout.
    const double end =
        readout_end_s - p.readout_s + (height > 1 ? p.readout_s * r / (height - 1) : p.readout_s);
    for (int i = 0; i < n; ++i) {
      const double a = std::max(end - exposure_s, start + i * slot);
      const double b = std::min(end, start + (i + 1) * slot);
      if (n == 1)
        s.weight[static_cast<size_t>(r)] = 1.0f;
      else if (b > a)
        s.weight[static_cast<size_t>(r) * n + i] = static_cast<float>((b - a) / exposure_s);
    }
  }
  return s;
}

Sensor::Sensor(const SensorParams& params, int width, int height)
    : params_(params),
      width_(width),
      height_(height),
      exposure_s_(params.exposure_max_s),
      input_width_(width),
      input_height_(height) {
  for (int r = 0; r < height; ++r) row_of_.push_back(r);
}

void Sensor::set_optics(int input_width, int input_height, std::vector<int> sensor_row_of_input_row,
                        Optics optics) {
  CV_Assert(static_cast<int>(sensor_row_of_input_row.size()) == input_height);
  input_width_ = input_width;
  input_height_ = input_height;
  row_of_ = std::move(sensor_row_of_input_row);
  for (int& r : row_of_) r = std::clamp(r, 0, height_ - 1);
  optics_ = std::move(optics);
}

const ExposureSchedule& Sensor::begin_frame(double readout_end_s) {
  schedule_ = exposure_schedule(params_, readout_end_s, exposure_s_, height_);
  exposure_sum_.create(input_height_, input_width_, CV_32FC3);
  exposure_sum_.setTo(0.0f);
  return schedule_;
}

void Sensor::add_subframe(int i, const cv::Mat& rgb, double light_level) {
  CV_Assert((rgb.type() == CV_32FC3 || rgb.type() == CV_32FC4) && rgb.rows == input_height_ &&
            rgb.cols == input_width_);
  const size_t n = schedule_.times_s.size();
  const int channels = rgb.channels();
  for (int r = 0; r < input_height_; ++r) {
    // This row's share of sub-frame I: its sensor row's exposure overlap, at I's light.
    const float w = schedule_.weight[static_cast<size_t>(row_of_[static_cast<size_t>(r)]) * n +
                                     static_cast<size_t>(i)] *
                    static_cast<float>(light_level);
    if (w == 0.0f) continue;
    const float* in = rgb.ptr<float>(r);
    float* out = exposure_sum_.ptr<float>(r);
    for (int u = 0; u < input_width_; ++u, in += channels, out += 3) {
      out[0] += w * in[0];
      out[1] += w * in[1];
      out[2] += w * in[2];
    }
  }
}

const cv::Mat& Sensor::light_on_sensor() {
  if (!optics_) return exposure_sum_;
  optics_(exposure_sum_, on_sensor_);
  return on_sensor_;
}

void Sensor::expose(const cv::Mat& linear, Rng* rng, cv::Mat& out) const {
  out.create(height_, width_, CV_8UC3);
  // Electrons per unit light at this exposure, and digital numbers per electron per channel.
  const double electrons = params_.full_well_e * exposure_s_ / params_.exposure_max_s;
  float dn[3];
  for (int c = 0; c < 3; ++c)
    dn[c] = static_cast<float>(255.0 * gain_ * wb_[c] / params_.full_well_e);
  const float e_unit = static_cast<float>(electrons);
  const float read2 = static_cast<float>(params_.read_noise_e * params_.read_noise_e);
  std::optional<FastNormal> normal;
  if (rng) normal.emplace(*rng);
  // A row's normals first (in pixel and channel order), then one loop the compiler can
  // vectorise: the same operations per value, so the same bits as one value at a time.
  const size_t n = static_cast<size_t>(width_) * 3;
  std::vector<float> z(n, 0.0f), gain_of(n);
  for (size_t k = 0; k < n; ++k) gain_of[k] = dn[k % 3];
  for (int r = 0; r < height_; ++r) {
    const float* in = linear.ptr<float>(r);
    unsigned char* o = out.ptr<unsigned char>(r);
    if (normal)
      for (size_t k = 0; k < n; ++k) z[k] = normal->next();
    for (size_t k = 0; k < n; ++k) {
      float e = in[k] * e_unit;
      e += std::sqrt(e + read2) * z[k];  // shot + read noise (z = 0: none)
      // Clipped at saturation, rounded half up (v >= 0 here).
      const float v = std::min(std::max(e * gain_of[k], 0.0f), 255.0f);
      o[k] = static_cast<unsigned char>(static_cast<int>(v + 0.5f));
    }
  }
}

void Sensor::control(const cv::Mat& frame, double dt_s) {
  // Auto exposure: the total exposure (time x gain) moves toward what would put the frame's
  // mean intensity on target, in log space, by the loop's share of this frame's time.
  const cv::Scalar mean = cv::mean(frame);
  const double level = (mean[0] + mean[1] + mean[2]) / (3.0 * 255.0);
  const double total = exposure_s_ / params_.exposure_max_s * gain_;
  const double want = total * params_.ae_target / std::max(level, 1e-3);
  const double share = 1.0 - std::exp(-dt_s / params_.ae_time_constant_s);
  const double next = std::exp(std::log(total) + share * (std::log(want) - std::log(total)));
  exposure_s_ =
      std::clamp(next * params_.exposure_max_s, params_.exposure_min_s, params_.exposure_max_s);
  gain_ = std::clamp(next * params_.exposure_max_s / exposure_s_, 1.0, params_.gain_max);
  if (!params_.auto_white_balance) return;
  // Auto white balance along the lamp locus (illuminant.hpp): every 6th pixel each way,
  // neither dark nor clipped, votes for the colour temperature between 2500 K and 7500 K (an
  // indoor hall's lamps) whose white it matches within 5 % in R/G and B/G, its colour taken
  // back through the current gains; the gains move toward the winner's inverse. A coloured
  // object votes for nothing; a scene without anything white leaves the gains alone.
  constexpr int kFirstK = 2500, kStepK = 100, kCount = 51;
  static const std::array<cv::Vec2d, kCount> locus = [] {
    std::array<cv::Vec2d, kCount> l{};
    for (int k = 0; k < kCount; ++k) {
      const cv::Vec3d t = illuminant_rgb(kFirstK + kStepK * k);
      l[static_cast<size_t>(k)] = cv::Vec2d(t[0] / t[1], t[2] / t[1]);
    }
    return l;
  }();
  std::array<int, kCount> votes{};
  int sampled = 0;
  for (int r = 0; r < frame.rows; r += 6) {
    const unsigned char* p = frame.ptr<unsigned char>(r);
    for (int u = 0; u < frame.cols; u += 6) {
      const unsigned char* q = p + 3 * u;
      ++sampled;
      if (std::max({q[0], q[1], q[2]}) >= 250 || q[0] + q[1] + q[2] < 3 * 40 || q[1] == 0) continue;
      const double rg = (q[0] / wb_[0]) / q[1], bg = (q[2] / wb_[2]) / q[1];
      int best = -1;
      double best_d = 0.05;
      for (int k = 0; k < kCount; ++k) {
        const cv::Vec2d& l = locus[static_cast<size_t>(k)];
        const double d = std::max(std::abs(rg / l[0] - 1.0), std::abs(bg / l[1] - 1.0));
        if (d < best_d) best_d = d, best = k;
      }
      if (best >= 0) ++votes[static_cast<size_t>(best)];
    }
  }
  const auto winner = std::max_element(votes.begin(), votes.end());
  if (*winner * 200 < sampled) return;  // under 0.5 % white: nothing to judge by
  const cv::Vec2d& l = locus[static_cast<size_t>(winner - votes.begin())];
  const double awb_share = 1.0 - std::exp(-dt_s / params_.awb_time_constant_s);
  const double gain_of[3] = {1.0 / l[0], 1.0, 1.0 / l[1]};
  for (int c : {0, 2})
    wb_[c] = std::exp(std::log(wb_[c]) + awb_share * (std::log(gain_of[c]) - std::log(wb_[c])));
}

void Sensor::develop(Rng& rng, double frame_period_s, cv::Mat& out) {
  expose(light_on_sensor(), &rng, out);
  if (params_.jpeg_quality > 0) jpeg_round_trip(out, params_.jpeg_quality, out);
  control(out, frame_period_s);
}

void Sensor::settle() {
  const cv::Mat& linear = light_on_sensor();
  cv::Mat frame;
  for (int k = 0; k < 40; ++k) {
    expose(linear, nullptr, frame);
    control(frame, 5.0 * std::max(params_.ae_time_constant_s, params_.awb_time_constant_s));
  }
}

}  // namespace spotkick::sim
