// Headless EGL context: NVIDIA's EGL device platform first, Mesa's surfaceless platform
// (llvmpipe) otherwise. Every EGL call is checked; a platform that fails is reported by
// name, step and eglGetError code in the RenderError thrown when none works.
#include "sim/render/render_egl.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES3/gl3.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <sstream>
#include <vector>

namespace spotkick::sim {
namespace {

// ---------------------------------------------------------------------------------------
// Display reference counting
// ---------------------------------------------------------------------------------------

// eglGetPlatformDisplayEXT returns the same EGLDisplay for the same arguments, and
// eglTerminate is not reference counted: one context's destructor would pull the display
// from under every other thread's context. So displays are initialised once per process
// and kept for the life of the process (see release_display).
std::mutex g_display_mutex;
std::map<EGLDisplay, int>& display_refs() {
  static std::map<EGLDisplay, int> refs;
  return refs;
}

/// eglGetError as "0x3001".
std::string egl_error_hex() {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X", static_cast<unsigned>(eglGetError()));
  return buf;
}

/// "WHAT failed (eglGetError 0x....)", reading the error now.
std::string egl_failed(const char* what) {
  return std::string(what) + " failed (eglGetError " + egl_error_hex() + ")";
}

/// True when the space-separated extension list LIST names EXT exactly.
bool has_extension(const char* list, const char* ext) {
  if (list == nullptr) return false;
  std::istringstream in(list);
  std::string word;
  while (in >> word) {
    if (word == ext) return true;
  }
  return false;
}

/// Initialises DPY (once per process) and takes a reference; throws a step message.
void acquire_display(EGLDisplay dpy) {
  std::lock_guard<std::mutex> lock(g_display_mutex);
  const bool known = display_refs().count(dpy) != 0;
  int& refs = display_refs()[dpy];
  if (!known) {
    EGLint major = 0, minor = 0;
    if (eglInitialize(dpy, &major, &minor) != EGL_TRUE) {
      const std::string msg = egl_failed("eglInitialize");
      display_refs().erase(dpy);
      throw RenderError(msg);
    }
  }
  ++refs;
}

/// Drops a reference to DPY. The display stays initialised for the rest of the process even
/// after the last reference: terminating it unloads Mesa's driver, which leaves LLVM's
/// per-process allocations unreachable (LeakSanitizer then reports them), and the next
/// episode would pay for loading the driver again.
void release_display(EGLDisplay dpy) {
  std::lock_guard<std::mutex> lock(g_display_mutex);
  auto it = display_refs().find(dpy);
  if (it != display_refs().end() && it->second > 0) --it->second;
}

// ---------------------------------------------------------------------------------------
// Context set-up on one display
// ---------------------------------------------------------------------------------------

/// What a successful set-up on one display yields.
struct Opened {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  EGLSurface surface = EGL_NO_SURFACE;
};

/// Picks an RGBA8 + depth 24 pbuffer config for ES3 (ES2 bit as a fallback for drivers
/// that only advertise that); throws a step message when there is none.
EGLConfig choose_config(EGLDisplay dpy) {
  // Mesa's surfaceless platform only reports configs when a surface type is asked for.
  for (EGLint renderable : {EGLint(EGL_OPENGL_ES3_BIT), EGLint(EGL_OPENGL_ES2_BIT)}) {
    const EGLint attribs[] = {EGL_SURFACE_TYPE,
                              EGL_PBUFFER_BIT,
                              EGL_RENDERABLE_TYPE,
                              renderable,
                              EGL_RED_SIZE,
                              8,
                              EGL_GREEN_SIZE,
                              8,
                              EGL_BLUE_SIZE,
                              8,
                              EGL_ALPHA_SIZE,
                              8,
                              EGL_DEPTH_SIZE,
                              24,
                              EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (eglChooseConfig(dpy, attribs, &config, 1, &count) != EGL_TRUE) {
      throw RenderError(egl_failed("eglChooseConfig"));
    }
    if (count > 0) return config;
  }
  throw RenderError("eglChooseConfig found no RGBA8/depth24 pbuffer config (eglGetError " +
                    egl_error_hex() + ")");
}

/// Creates an ES3 context (and a 1x1 pbuffer unless surfaceless contexts are supported) on
/// the already acquired DPY and makes it current. Cleans up and throws on failure.
Opened open_on(EGLDisplay dpy) {
  Opened o;
  o.display = dpy;
  try {
    const EGLConfig config = choose_config(dpy);
    // The API binding is per thread; the context is created for ES.
    if (eglBindAPI(EGL_OPENGL_ES_API) != EGL_TRUE) throw RenderError(egl_failed("eglBindAPI"));
    const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_NONE};
    o.context = eglCreateContext(dpy, config, EGL_NO_CONTEXT, ctx_attribs);
    if (o.context == EGL_NO_CONTEXT) throw RenderError(egl_failed("eglCreateContext (ES 3)"));
    // Drawing goes to an FBO, so a surface is only needed where the driver insists.
    if (!has_extension(eglQueryString(dpy, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context")) {
      const EGLint pb_attribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
      o.surface = eglCreatePbufferSurface(dpy, config, pb_attribs);
      if (o.surface == EGL_NO_SURFACE) throw RenderError(egl_failed("eglCreatePbufferSurface"));
    }
    if (eglMakeCurrent(dpy, o.surface, o.surface, o.context) != EGL_TRUE) {
      throw RenderError(egl_failed("eglMakeCurrent"));
    }
  } catch (...) {
    if (o.context != EGL_NO_CONTEXT) eglDestroyContext(dpy, o.context);
    if (o.surface != EGL_NO_SURFACE) eglDestroySurface(dpy, o.surface);
    throw;
  }
  return o;
}

/// Current context's GL_VENDOR / GL_RENDERER string, "" when GL gives none.
std::string gl_string(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

/// Releases what open_on made (the display reference stays with the caller).
void close_opened(const Opened& o) {
  if (eglGetCurrentContext() == o.context) {
    eglMakeCurrent(o.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  if (o.context != EGL_NO_CONTEXT) eglDestroyContext(o.display, o.context);
  if (o.surface != EGL_NO_SURFACE) eglDestroySurface(o.display, o.surface);
}

// ---------------------------------------------------------------------------------------
// Platforms
// ---------------------------------------------------------------------------------------

/// NVIDIA through EGL_EXT_platform_device: the first device that is NVIDIA and yields a
/// context. Mesa also enumerates (software) devices here; they are skipped so that
/// surfaceless stays the one software path.
Opened try_device(const char* client_exts) {
  for (const char* ext : {"EGL_EXT_platform_base", "EGL_EXT_platform_device"}) {
    if (!has_extension(client_exts, ext)) throw RenderError(std::string("no ") + ext);
  }
  auto query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto query_device_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
      eglGetProcAddress("eglQueryDeviceStringEXT"));
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!query_devices || !query_device_string || !get_platform_display) {
    throw RenderError("eglGetProcAddress found no device-enumeration entry points");
  }
  EGLint count = 0;
  if (query_devices(0, nullptr, &count) != EGL_TRUE) {
    throw RenderError(egl_failed("eglQueryDevicesEXT"));
  }
  std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
  if (count > 0 && query_devices(count, devices.data(), &count) != EGL_TRUE) {
    throw RenderError(egl_failed("eglQueryDevicesEXT"));
  }
  std::string last_failure = "no NVIDIA device found";
  for (EGLint i = 0; i < count; ++i) {
    // EGL_NV_device_cuda is only exposed by NVIDIA's driver.
    if (!has_extension(query_device_string(devices[i], EGL_EXTENSIONS), "EGL_NV_device_cuda")) {
      continue;
    }
    const std::string tag = "device " + std::to_string(i) + ": ";
    EGLDisplay dpy = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
    if (dpy == EGL_NO_DISPLAY) {
      last_failure = tag + egl_failed("eglGetPlatformDisplayEXT");
      continue;
    }
    try {
      acquire_display(dpy);
    } catch (const RenderError& e) {
      last_failure = tag + e.what();
      continue;
    }
    try {
      Opened o = open_on(dpy);
      // Belt and braces: the context must really be NVIDIA's.
      if (gl_string(GL_VENDOR).find("NVIDIA") != std::string::npos) return o;
      last_failure = tag + "GL_VENDOR is not NVIDIA (" + gl_string(GL_VENDOR) + ")";
      close_opened(o);
    } catch (const RenderError& e) {
      last_failure = tag + e.what();
    }
    release_display(dpy);
  }
  throw RenderError(last_failure);
}

/// Mesa's surfaceless platform (llvmpipe without a GPU).
Opened try_surfaceless(const char* client_exts) {
  for (const char* ext : {"EGL_EXT_platform_base", "EGL_MESA_platform_surfaceless"}) {
    if (!has_extension(client_exts, ext)) throw RenderError(std::string("no ") + ext);
  }
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display) throw RenderError("eglGetProcAddress(eglGetPlatformDisplayEXT)");
  EGLDisplay dpy = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA,
                                        reinterpret_cast<void*>(EGL_DEFAULT_DISPLAY), nullptr);
  if (dpy == EGL_NO_DISPLAY) throw RenderError(egl_failed("eglGetPlatformDisplayEXT"));
  acquire_display(dpy);
  try {
    return open_on(dpy);
  } catch (...) {
    release_display(dpy);
    throw;
  }
}

}  // namespace

// Tries the device platform, then surfaceless; collects each one's failure for the message.
std::unique_ptr<EglContext> EglContext::create() {
  // llvmpipe rasterises on the calling thread unless the user chose otherwise: one job is
  // then one core, which is what batches scale with (measured in bench_episode: 2 jobs on
  // 2 cores run 1.5x the episodes per second of Mesa's default, one rasteriser thread per
  // core and context). Set before the first driver load, which reads it; the first call
  // takes the lock, so concurrent first calls do not race on the environment.
  static std::once_flag rasteriser_threads;
  std::call_once(rasteriser_threads, [] { ::setenv("LP_NUM_THREADS", "0", /*overwrite=*/0); });
  // Client extensions come from EGL_NO_DISPLAY; a null result means EGL 1.4 without them.
  const char* client_exts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (client_exts == nullptr) {
    throw RenderError(
        "EGL: no usable platform: eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS) "
        "failed (eglGetError " +
        egl_error_hex() + ")");
  }
  std::string failures;
  const std::pair<const char*, Opened (*)(const char*)> platforms[] = {
      {"device", &try_device}, {"surfaceless", &try_surfaceless}};
  for (const auto& [name, open] : platforms) {
    try {
      const Opened o = open(client_exts);
      std::unique_ptr<EglContext> ctx(new EglContext());
      ctx->display_ = o.display;
      ctx->context_ = o.context;
      ctx->surface_ = o.surface;
      ctx->platform_ = name;
      ctx->renderer_ = gl_string(GL_RENDERER);
      return ctx;
    } catch (const RenderError& e) {
      failures += std::string(failures.empty() ? "" : "; ") + name + ": " + e.what();
    }
  }
  throw RenderError("EGL: no usable platform: " + failures);
}

// Releases the context (uncurrenting it on this thread) and the display reference.
EglContext::~EglContext() {
  close_opened(Opened{display_, context_, surface_});
  release_display(display_);
}

// Makes this context current on the calling thread; a no-op when it already is.
void EglContext::make_current() {
  if (eglGetCurrentContext() == context_) return;
  // eglGetCurrentContext and eglMakeCurrent act on the thread's bound API.
  if (eglBindAPI(EGL_OPENGL_ES_API) != EGL_TRUE) {
    throw RenderError("EGL (" + platform_ + "): " + egl_failed("eglBindAPI"));
  }
  if (eglMakeCurrent(display_, surface_, surface_, context_) != EGL_TRUE) {
    throw RenderError("EGL (" + platform_ + "): " + egl_failed("eglMakeCurrent"));
  }
}

// Unbinds this context from the calling thread, so that another thread can make it current.
void EglContext::release_current() {
  if (eglGetCurrentContext() != context_) return;
  if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT) != EGL_TRUE) {
    throw RenderError("EGL (" + platform_ + "): " + egl_failed("eglMakeCurrent (release)"));
  }
}

}  // namespace spotkick::sim
