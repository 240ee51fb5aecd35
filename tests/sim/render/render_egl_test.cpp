// Tests for sim/render/render_egl.cpp: platform choice, context switching and lifetime, one
// context per thread at once, and the error message when no platform works.
#include "sim/render/render_egl.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "sim/render/render_gl.hpp"

namespace spotkick::sim {
namespace {

/// A small scene with a sphere, a box and a cylinder in front of the camera.
DrawList scene() {
  DrawList s;
  DrawItem field;
  field.size = Eigen::Vector3d(9, 6, 0.02);
  field.world_from_shape.translation() = Eigen::Vector3d(0, 0, -0.01);
  field.rgb = Eigen::Vector3f(0.1f, 0.5f, 0.1f);
  s.items.push_back(field);
  DrawItem ball;
  ball.kind = ShapeKind::sphere;
  ball.size = Eigen::Vector3d::Constant(0.07);
  ball.world_from_shape.translation() = Eigen::Vector3d(1.5, 0.1, 0.07);
  ball.rgb = Eigen::Vector3f(1.0f, 0.45f, 0.0f);
  s.items.push_back(ball);
  DrawItem post;
  post.kind = ShapeKind::cylinder;
  post.size = Eigen::Vector3d(0.05, 0, 0.8);
  post.world_from_shape.translation() = Eigen::Vector3d(3.0, -0.5, 0.4);
  post.rgb = Eigen::Vector3f(0.9f, 0.9f, 0.1f);
  s.items.push_back(post);
  s.light.spot_strength = 0.2f;
  return s;
}

/// Head-camera-like view: 0.5 m up, looking down the field.
CameraView view() {
  CameraView v;
  v.intrinsics = vision::CameraIntrinsics::from_hfov(320, 240, 1.0);
  v.world_from_camera.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // x right = -y, y down = -z
  v.world_from_camera.rotate(Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitX()));  // tilt down
  v.world_from_camera.translation() = Eigen::Vector3d(0, 0, 0.5);
  return v;
}

/// The scene rendered on CONTEXT.
cv::Mat render_on(EglContext& context) {
  Renderer r(context, 320, 240);
  cv::Mat img;
  r.render(scene(), view(), img);
  return img;
}

/// True when two images hold the same bytes.
bool same_bytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() &&
         std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
}

TEST(EglContext, CreatesAndReportsPlatformAndRenderer) {
  const auto ctx = EglContext::create();
  ASSERT_NE(ctx, nullptr);
  EXPECT_FALSE(ctx->renderer().empty());
  // Software renderers come from the surfaceless fallback; anything else is the NVIDIA
  // device platform.
  const bool software = ctx->renderer().find("llvmpipe") != std::string::npos ||
                        ctx->renderer().find("softpipe") != std::string::npos;
  EXPECT_EQ(ctx->platform(), software ? "surfaceless" : "device") << ctx->renderer();
  ctx->make_current();
  ctx->make_current();  // idempotent
  std::cout << "platform " << ctx->platform() << ", GL_RENDERER " << ctx->renderer() << "\n";
}

TEST(EglContext, TwoContextsOnOneThreadSwitchAndAgree) {
  const auto a = EglContext::create();
  const auto b = EglContext::create();
  Renderer ra(*a, 320, 240), rb(*b, 320, 240);
  cv::Mat ia, ib, ia2;
  ra.render(scene(), view(), ia);
  rb.render(scene(), view(), ib);   // switches context
  ra.render(scene(), view(), ia2);  // and back
  EXPECT_TRUE(same_bytes(ia, ib));
  EXPECT_TRUE(same_bytes(ia, ia2));
}

TEST(EglContext, DestroyingOneContextLeavesOthersWorking) {
  // Both share one EGLDisplay; the first one's destructor must not terminate it.
  auto a = EglContext::create();
  const auto b = EglContext::create();
  const cv::Mat before = render_on(*b);
  a.reset();
  cv::Mat after;
  ASSERT_NO_THROW(after = render_on(*b));
  EXPECT_TRUE(same_bytes(before, after));
  // And a fresh context after all others are gone re-initialises the display.
  const auto c = EglContext::create();
  EXPECT_TRUE(same_bytes(before, render_on(*c)));
}

TEST(EglContext, ContextsOnTwoThreadsAtOnceRenderIdenticalBytes) {
  constexpr int kThreads = 2;
  constexpr int kFrames = 20;
  std::vector<cv::Mat> first(kThreads);
  std::vector<std::string> errors(kThreads);
  std::vector<int> mismatches(kThreads, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      try {
        const auto ctx = EglContext::create();
        Renderer r(*ctx, 320, 240);
        cv::Mat img;
        for (int i = 0; i < kFrames; ++i) {
          r.render(scene(), view(), img);
          if (i == 0) first[t] = img.clone();
          if (!same_bytes(img, first[t])) ++mismatches[t];
        }
      } catch (const std::exception& e) {
        errors[t] = e.what();
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) {
    ASSERT_EQ(errors[t], "") << "thread " << t;
    EXPECT_EQ(mismatches[t], 0) << "thread " << t;
  }
  EXPECT_TRUE(same_bytes(first[0], first[1]));
  // And the same bytes as this thread's own context.
  const auto ctx = EglContext::create();
  EXPECT_TRUE(same_bytes(first[0], render_on(*ctx)));
}

TEST(EglContextDeathTest, NoPlatformNamesEachOneAndTheEglError) {
  // Decided without touching EGL: an initialised display lives for the whole process, so a
  // context made here would let the death statement below succeed.
  if (::access("/dev/nvidia0", F_OK) == 0) {
    GTEST_SKIP() << "an NVIDIA device is present; Mesa's driver path cannot break it";
  }
  // A fresh process (threadsafe style re-executes the binary) in which Mesa finds no DRI
  // driver, so surfaceless fails in eglInitialize; the message goes to stderr.
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        setenv("LIBGL_DRIVERS_PATH", "/nonexistent", 1);
        try {
          EglContext::create();
        } catch (const RenderError& e) {
          std::cerr << e.what() << std::endl;
          std::exit(3);
        }
        std::exit(0);
      },
      ::testing::ExitedWithCode(3),
      "EGL: no usable platform: device: no NVIDIA device found; "
      "surfaceless: eglInitialize failed \\(eglGetError 0x3001\\)");
}

}  // namespace
}  // namespace spotkick::sim
