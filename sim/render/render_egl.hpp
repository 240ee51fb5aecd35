// Headless EGL context: NVIDIA's EGL device platform when one exists, Mesa's surfaceless
// platform (llvmpipe) otherwise. Every EGL call is checked; failure throws RenderError
// naming the platform tried and the eglGetError code.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

namespace spotkick::sim {

class RenderError : public std::runtime_error {
 public:
  explicit RenderError(const std::string& m) : std::runtime_error(m) {}
};

/// One OpenGL ES 3 context with no window. Not thread-safe: one per thread; make_current()
/// before drawing on the thread that owns it. create() leaves it current on the creating
/// thread; release_current() there hands it to another.
class EglContext {
 public:
  /// Tries the device platform, then surfaceless. Throws RenderError when neither works.
  /// The first call sets LP_NUM_THREADS=0 (llvmpipe draws on the calling thread) unless the
  /// environment already sets it.
  static std::unique_ptr<EglContext> create();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  void make_current();
  /// Unbinds the context from the calling thread (a no-op when it is not current there), so
  /// that one thread can create it and another draw with it.
  void release_current();
  /// "device" or "surfaceless".
  const std::string& platform() const { return platform_; }
  /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& renderer() const { return renderer_; }

 private:
  EglContext() = default;
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  void* surface_ = nullptr;  // EGLSurface (a 1x1 pbuffer, or none)
  std::string platform_;
  std::string renderer_;
};

}  // namespace spotkick::sim
