// One robot's head camera in an episode: the GL render of the scene from its optical frame,
// and for the realistic camera the lens, the rolling-shutter sensor's sub-frames taken as
// physics runs, exposure and noise (sim/camera/). The kicker has one; the agent keeper
// (policy `agent`) another, of the same model at its own rate, with its own noise stream.
// (Latency and dropped frames on the way to the behaviour: PerceptDelivery.)
//   HeadCamera cam(def, lighting, lens, context, noise_rng, profile, draw, pose);
//   each physics step:  cam.expose_until(t);   // realistic: the sub-frames due by t
//   each control tick:  cam.capture(tick);     // then vision on cam.image()
#pragma once

#include <deque>
#include <functional>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "common/rng.hpp"
#include "sim/camera/lens_remap.hpp"
#include "sim/camera/sensor.hpp"
#include "sim/episode/scenario.hpp"
#include "sim/render/render_egl.hpp"
#include "sim/render/render_scene.hpp"
#include "vision/pipeline.hpp"

namespace spotkick::sim {

struct PhaseProfile;
class Renderer;

class HeadCamera {
 public:
  using DrawFn = std::function<DrawList()>;           // the scene as it is now
  using PoseFn = std::function<Eigen::Isometry3d()>;  // the optical frame now
  using SubframeFn = std::function<void(int)>;        // after sub-frame I is taken

  /// DEF is the camera (its rate is the control rate it delivers at); LENS is null for the
  /// ideal camera. PROFILE collects render and camera times and frame counts.
  HeadCamera(const CameraDef& def, const LightingDef& lighting,
             std::shared_ptr<const LensRemap> lens, EglContext& context, Rng noise,
             PhaseProfile& profile, DrawFn draw, PoseFn pose);
  ~HeadCamera();

  /// Realistic camera: renders the sub-frames of the exposing frame due by T_S.
  void expose_until(double t_s);
  /// The frame of control tick TICK: its last sub-frames and development (realistic), or
  /// one render plus pixel noise (ideal). image() is it.
  void capture(long long tick);
  const cv::Mat& image() const { return image_; }
  bool realistic() const { return sensor_ != nullptr; }
  /// The pinhole the GL renderer draws (wider than the image when there is a lens).
  const CameraView& render_view() const { return render_view_; }
  Renderer& renderer() { return *renderer_; }
  /// Called after every realistic sub-frame (the label images follow the sub-frames).
  void set_after_subframe(SubframeFn f) { after_subframe_ = std::move(f); }

 private:
  void render_subframe(int i);
  const CameraDef def_;
  const LightingDef& lighting_;
  Rng noise_rng_;
  PhaseProfile& profile_;
  DrawFn draw_;
  PoseFn pose_;
  SubframeFn after_subframe_;
  CameraView render_view_;
  std::unique_ptr<Sensor> sensor_;
  std::unique_ptr<Renderer> renderer_;
  std::vector<double> subframe_times_;  // of the frame being exposed
  size_t next_subframe_ = 0;
  cv::Mat wide_, image_;
};

/// Latency and dropped frames between a camera's vision and its behaviour (DEF's latency_s,
/// drop_rate and rate), drops drawn from DROP.
class PerceptDelivery {
 public:
  PerceptDelivery(const CameraDef& def, Rng drop) : def_(def), drop_rng_(drop) {}
  /// Sends RESULT (the vision of tick TICK's frame) on its way and returns what arrives at
  /// this tick (an empty result when nothing does); counts drops in PROFILE.
  const vision::VisionResult& deliver(long long tick, const vision::VisionResult& result,
                                      PhaseProfile& profile);
  const vision::VisionResult& seen() const { return seen_; }

 private:
  CameraDef def_;
  Rng drop_rng_;
  struct InFlight {
    double arrives_s;
    vision::VisionResult result;
  };
  std::deque<InFlight> in_flight_;
  vision::VisionResult seen_;
};

/// Adds seeded Gaussian noise of SIGMA levels to every channel (the ideal camera's noise).
void add_pixel_noise(cv::Mat& rgb, double sigma, Rng& rng);

}  // namespace spotkick::sim
