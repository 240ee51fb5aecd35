// Draws a DrawList with OpenGL ES 3.0 into an offscreen RGBA8 + depth24 framebuffer and
// reads it back as 8-bit RGB. Deterministic by construction: no MSAA, no dithering, no
// blending, back faces culled, one fixed draw order (the list's).
#include "sim/render/render_gl.hpp"

#include <GLES3/gl3.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

namespace spotkick::sim {
namespace {

// ---------------------------------------------------------------------------------------
// Shaders
// ---------------------------------------------------------------------------------------

// projection() takes OpenCV camera coordinates straight to clip space: no axis flip here.
constexpr const char* kVertexShader = R"(#version 300 es
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_clip_from_shape;
uniform mat4 u_world_from_shape;
uniform mat3 u_normal_to_world;
uniform vec2 u_spot_center;
uniform float u_inv_spot_radius;
out highp vec2 v_spot;  // (p.xy - spot_center) / spot_radius: affine, so exact per fragment
out highp vec3 v_normal;
void main() {
  vec2 world_xy = (u_world_from_shape * vec4(a_position, 1.0)).xy;
  v_spot = (world_xy - u_spot_center) * u_inv_spot_radius;
  v_normal = u_normal_to_world * a_normal;
  gl_Position = u_clip_from_shape * vec4(a_position, 1.0);
}
)";

// Lighting exactly as documented on sim::Lighting, evaluated per fragment; min(1, t)^2 is
// taken as min(1, t^2), which spares a square root per pixel.
constexpr const char* kFragmentShader = R"(#version 300 es
precision highp float;
in highp vec2 v_spot;
in highp vec3 v_normal;
uniform vec3 u_color;          // albedo * tint
uniform vec3 u_to_sun;
uniform float u_ambient;
uniform float u_diffuse;
uniform float u_spot_strength;
out vec4 o_color;
void main() {
  vec3 n = normalize(v_normal);
  float light = u_ambient + u_diffuse * max(0.0, dot(n, u_to_sun));
  float spot = 1.0 - u_spot_strength * min(1.0, dot(v_spot, v_spot));
  o_color = vec4(clamp(u_color * light * spot, 0.0, 1.0), 1.0);
}
)";

// Uniforms, by index into Gl::uniform.
enum Uniform {
  kClipFromShape,
  kWorldFromShape,
  kNormalToWorld,
  kColor,
  kToSun,
  kAmbient,
  kDiffuse,
  kSpotCenter,
  kInvSpotRadius,
  kSpotStrength,
  kUniformCount
};
constexpr const char* kUniformNames[kUniformCount] = {
    "u_clip_from_shape", "u_world_from_shape", "u_normal_to_world", "u_color",
    "u_to_sun",          "u_ambient",          "u_diffuse",         "u_spot_center",
    "u_inv_spot_radius", "u_spot_strength"};

/// Throws RenderError when GL has recorded an error; WHAT names the step.
void check_gl(const char* what) {
  const GLenum err = glGetError();
  if (err == GL_NO_ERROR) return;
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X", static_cast<unsigned>(err));
  throw RenderError(std::string("GL: ") + what + " failed (glGetError " + buf + ")");
}

/// Compiles one shader stage; throws with the info log.
GLuint compile(GLenum stage, const char* source) {
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[1024] = {0};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw RenderError(std::string("GL: shader compile failed: ") + log);
  }
  return shader;
}

/// Links the renderer's program; throws with the info log.
GLuint link_program() {
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);  // flagged; freed with the program
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[1024] = {0};
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    glDeleteProgram(program);
    throw RenderError(std::string("GL: program link failed: ") + log);
  }
  return program;
}

// ---------------------------------------------------------------------------------------
// Unit meshes: interleaved position + normal, indexed triangles
// ---------------------------------------------------------------------------------------

struct MeshData {
  std::vector<float> vertices;  // x y z nx ny nz
  std::vector<GLushort> indices;
  /// Appends one vertex, returns its index.
  GLushort add(const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
    vertices.insert(vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
    return static_cast<GLushort>(vertices.size() / 6 - 1);
  }
  /// Appends triangles (a, b, c) and (a, c, d).
  void quad(GLushort a, GLushort b, GLushort c, GLushort d) {
    indices.insert(indices.end(), {a, b, c, a, c, d});
  }
};

constexpr float kPi = 3.14159265358979323846f;
constexpr int kSphereSlices = 32;  // around z
constexpr int kSphereStacks = 24;  // pole to pole
constexpr int kCylinderSlices = 32;

/// Cube [-0.5, 0.5]^3 with one flat normal per face.
MeshData unit_box() {
  MeshData m;
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {-1.0f, 1.0f}) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = sign;
      const Eigen::Vector3f u = Eigen::Vector3f::Unit((axis + 1) % 3) * 0.5f;
      const Eigen::Vector3f v = Eigen::Vector3f::Unit((axis + 2) % 3) * 0.5f;
      const Eigen::Vector3f c = n * 0.5f;
      // Counter-clockwise seen from outside: u x v = +axis, so swap u for the - face.
      const Eigen::Vector3f su = sign * u;
      m.quad(m.add(c - su - v, n), m.add(c + su - v, n), m.add(c + su + v, n),
             m.add(c - su + v, n));
    }
  }
  return m;
}

/// UV sphere of radius 1 with smooth (radial) normals.
MeshData unit_sphere() {
  MeshData m;
  for (int i = 0; i <= kSphereStacks; ++i) {
    const float theta = kPi * static_cast<float>(i) / kSphereStacks;  // from +z
    for (int j = 0; j <= kSphereSlices; ++j) {
      const float phi = 2.0f * kPi * static_cast<float>(j) / kSphereSlices;
      const Eigen::Vector3f p(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
      m.add(p, p);
    }
  }
  const int row = kSphereSlices + 1;
  for (int i = 0; i < kSphereStacks; ++i) {
    for (int j = 0; j < kSphereSlices; ++j) {
      const auto at = [&](int a, int b) { return static_cast<GLushort>(a * row + b); };
      m.quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
  return m;
}

/// Cylinder of radius 1 and length 1 along z, centred, smooth side and flat caps.
MeshData unit_cylinder() {
  MeshData m;
  const auto ring = [](int j) {
    const float phi = 2.0f * kPi * static_cast<float>(j) / kCylinderSlices;
    return Eigen::Vector3f(std::cos(phi), std::sin(phi), 0.0f);
  };
  const GLushort side0 = static_cast<GLushort>(m.vertices.size() / 6);
  for (int j = 0; j <= kCylinderSlices; ++j) {
    const Eigen::Vector3f r = ring(j);
    m.add(r - Eigen::Vector3f(0, 0, 0.5f), r);
    m.add(r + Eigen::Vector3f(0, 0, 0.5f), r);
  }
  for (int j = 0; j < kCylinderSlices; ++j) {
    const auto b = static_cast<GLushort>(side0 + 2 * j);
    m.quad(b, static_cast<GLushort>(b + 2), static_cast<GLushort>(b + 3),
           static_cast<GLushort>(b + 1));
  }
  for (float sign : {-1.0f, 1.0f}) {
    const Eigen::Vector3f n(0, 0, sign);
    const GLushort centre = m.add(n * 0.5f, n);
    for (int j = 0; j <= kCylinderSlices; ++j) m.add(ring(j) + n * 0.5f, n);
    for (int j = 0; j < kCylinderSlices; ++j) {
      const auto a = static_cast<GLushort>(centre + 1 + j);
      const auto b = static_cast<GLushort>(a + 1);
      // Counter-clockwise seen from outside on either cap.
      if (sign > 0)
        m.indices.insert(m.indices.end(), {centre, a, b});
      else
        m.indices.insert(m.indices.end(), {centre, b, a});
    }
  }
  return m;
}

/// The projection, OpenCV camera frame (x right, y down, z forward) -> clip space, chosen
/// so that pixel u = fx X/Z + cx lands at window x = u + 0.5 (pixel column c covers u in
/// [c-0.5, c+0.5]) and image row v at window row v. GL's rows count up from the bottom,
/// so framebuffer row 0 holds image row 0 and glReadPixels' bottom-first order already
/// gives top-first image rows: the axis flip diag(1,-1,-1) and the readback flip cancel
/// and neither is done. Depth maps Z = near -> -1, Z = far -> +1.
Eigen::Matrix4d projection(const vision::CameraIntrinsics& k, double near_m, double far_m) {
  const double w = k.width, h = k.height;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 2.0 * k.fx / w;
  p(0, 2) = (2.0 * k.cx + 1.0) / w - 1.0;
  p(1, 1) = 2.0 * k.fy / h;
  p(1, 2) = (2.0 * k.cy + 1.0) / h - 1.0;
  p(2, 2) = (far_m + near_m) / (far_m - near_m);
  p(2, 3) = -2.0 * far_m * near_m / (far_m - near_m);
  p(3, 2) = 1.0;
  return p;
}

}  // namespace

// ---------------------------------------------------------------------------------------
// GL objects
// ---------------------------------------------------------------------------------------

struct Renderer::Gl {
  GLuint program = 0;
  GLuint fbo = 0;
  GLuint color_rb = 0;
  GLuint depth_rb = 0;
  std::array<GLuint, 3> vao{};  // indexed by ShapeKind
  std::array<GLuint, 3> vbo{};
  std::array<GLuint, 3> ibo{};
  std::array<GLsizei, 3> index_count{};
  std::array<GLint, kUniformCount> uniform{};  // locations
  cv::Mat rgba;                                // readback target, width x height CV_8UC4

  /// Uploads MESH as shape KIND's VAO.
  void upload(ShapeKind kind, const MeshData& mesh) {
    const auto i = static_cast<size_t>(kind);
    glGenVertexArrays(1, &vao[i]);
    glGenBuffers(1, &vbo[i]);
    glGenBuffers(1, &ibo[i]);
    glBindVertexArray(vao[i]);
    glBindBuffer(GL_ARRAY_BUFFER, vbo[i]);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(float)),
                 mesh.vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo[i]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(GLushort)),
                 mesh.indices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          reinterpret_cast<const void*>(3 * sizeof(float)));
    glBindVertexArray(0);
    index_count[i] = static_cast<GLsizei>(mesh.indices.size());
  }

  /// Deletes every GL object (names of 0 are ignored by GL).
  void release() {
    glDeleteVertexArrays(3, vao.data());
    glDeleteBuffers(3, vbo.data());
    glDeleteBuffers(3, ibo.data());
    glDeleteFramebuffers(1, &fbo);
    glDeleteRenderbuffers(1, &color_rb);
    glDeleteRenderbuffers(1, &depth_rb);
    glDeleteProgram(program);
  }
};

// Builds the program, the three unit meshes and the framebuffer once.
Renderer::Renderer(EglContext& context, int width, int height)
    : context_(context), width_(width), height_(height), gl_(std::make_unique<Gl>()) {
  context_.make_current();
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width <= 0 || height <= 0 || width > max_size || height > max_size) {
    throw RenderError("GL: image size " + std::to_string(width) + "x" + std::to_string(height) +
                      " outside 1.." + std::to_string(max_size));
  }
  Gl& g = *gl_;
  try {
    g.program = link_program();
    for (int i = 0; i < kUniformCount; ++i) {
      g.uniform[i] = glGetUniformLocation(g.program, kUniformNames[i]);
    }
    g.upload(ShapeKind::box, unit_box());
    g.upload(ShapeKind::sphere, unit_sphere());
    g.upload(ShapeKind::cylinder, unit_cylinder());
    check_gl("mesh upload");

    glGenRenderbuffers(1, &g.color_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, g.color_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);  // single-sampled
    glGenRenderbuffers(1, &g.depth_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, g.depth_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glGenFramebuffers(1, &g.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, g.fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.color_rb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, g.depth_rb);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      throw RenderError("GL: framebuffer incomplete (status 0x" +
                        cv::format("%04X", static_cast<unsigned>(status)) + ")");
    }
    check_gl("framebuffer set-up");
  } catch (...) {
    g.release();
    throw;
  }
  g.rgba.create(height, width, CV_8UC4);
}

// Frees the GL objects on the owning context (which must still exist).
Renderer::~Renderer() {
  try {
    context_.make_current();
    gl_->release();
  } catch (const RenderError&) {
    // The context is gone or unusable; its objects went with it.
  }
}

namespace {

// State is set every frame: another renderer may share this context.
void set_frame_state(const Renderer::Gl& g, int width, int height, const Eigen::Vector3f& bg) {
  glBindFramebuffer(GL_FRAMEBUFFER, g.fbo);
  glViewport(0, 0, width, height);
  glDisable(GL_DITHER);
  glDisable(GL_BLEND);
  // Meshes are counter-clockwise seen from outside; the projection mirrors the image
  // vertically (window y = image v), so front faces are clockwise in window space.
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CW);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearColor(bg.x(), bg.y(), bg.z(), 1.0f);
  glClearDepthf(1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void set_lighting(const Renderer::Gl& g, const Lighting& light) {
  const Eigen::Vector3f to_sun = light.to_sun.normalized().cast<float>();
  glUniform3fv(g.uniform[kToSun], 1, to_sun.data());
  glUniform1f(g.uniform[kAmbient], light.ambient);
  glUniform1f(g.uniform[kDiffuse], light.diffuse);
  glUniform2f(g.uniform[kSpotCenter], static_cast<float>(light.spot_center.x()),
              static_cast<float>(light.spot_center.y()));
  // A zero radius puts every point outside the spot (t = 1).
  glUniform1f(g.uniform[kInvSpotRadius],
              light.spot_radius_m > 0.0 ? static_cast<float>(1.0 / light.spot_radius_m) : 1e30f);
  glUniform1f(g.uniform[kSpotStrength], light.spot_strength);
}

// One draw call per item; matrices are composed in double and rounded to float once.
void draw_items(const Renderer::Gl& g, const DrawList& scene,
                const Eigen::Matrix4d& clip_from_world) {
  int bound = -1;
  for (const DrawItem& item : scene.items) {
    const Eigen::Vector3d& s = item.size;
    Eigen::Vector3d scale = s;  // box: full extents
    if (item.kind == ShapeKind::sphere) scale = Eigen::Vector3d::Constant(s.x());
    if (item.kind == ShapeKind::cylinder) scale = Eigen::Vector3d(s.x(), s.x(), s.z());
    // Degenerate (or NaN) sizes cover nothing, and would break the normal matrix.
    if (!(scale.minCoeff() > 0.0)) continue;
    Eigen::Matrix4d world_from_shape = item.world_from_shape.matrix();
    world_from_shape.topLeftCorner<3, 3>() *= scale.asDiagonal();
    const Eigen::Matrix3d normal_to_world =
        item.world_from_shape.linear() * scale.cwiseInverse().asDiagonal();
    const Eigen::Matrix4f clip_f = (clip_from_world * world_from_shape).cast<float>();
    const Eigen::Matrix4f world_f = world_from_shape.cast<float>();
    const Eigen::Matrix3f normal_f = normal_to_world.cast<float>();
    const Eigen::Vector3f color = item.rgb.cwiseProduct(scene.light.tint);
    // Eigen is column-major, as GL expects.
    glUniformMatrix4fv(g.uniform[kClipFromShape], 1, GL_FALSE, clip_f.data());
    glUniformMatrix4fv(g.uniform[kWorldFromShape], 1, GL_FALSE, world_f.data());
    glUniformMatrix3fv(g.uniform[kNormalToWorld], 1, GL_FALSE, normal_f.data());
    glUniform3fv(g.uniform[kColor], 1, color.data());
    const int kind = static_cast<int>(item.kind);
    if (kind != bound) {
      glBindVertexArray(g.vao[static_cast<size_t>(kind)]);
      bound = kind;
    }
    glDrawElements(GL_TRIANGLES, g.index_count[static_cast<size_t>(kind)], GL_UNSIGNED_SHORT,
                   nullptr);
  }
  glBindVertexArray(0);
}

}  // namespace

// Sets the fixed state, draws every item and reads the image back.
void Renderer::render(const DrawList& scene, const CameraView& camera, cv::Mat& out) {
  const vision::CameraIntrinsics& k = camera.intrinsics;
  if (k.width != width_ || k.height != height_) {
    throw RenderError("render: camera intrinsics are " + std::to_string(k.width) + "x" +
                      std::to_string(k.height) + " but the renderer is " + std::to_string(width_) +
                      "x" + std::to_string(height_));
  }
  if (!(camera.near_m > 0.0 && camera.far_m > camera.near_m)) {
    throw RenderError("render: need 0 < near_m < far_m, got near_m " +
                      std::to_string(camera.near_m) + ", far_m " + std::to_string(camera.far_m));
  }
  context_.make_current();
  Gl& g = *gl_;
  set_frame_state(g, width_, height_, scene.background_rgb);
  glUseProgram(g.program);
  set_lighting(g, scene.light);
  draw_items(
      g, scene,
      projection(k, camera.near_m, camera.far_m) * camera.world_from_camera.inverse().matrix());

  // RGBA/UNSIGNED_BYTE is the one read format ES guarantees and llvmpipe's fast path; the
  // alpha is dropped with OpenCV's SIMD conversion.
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, g.rgba.data);
  check_gl("render");
  cv::cvtColor(g.rgba, out, cv::COLOR_RGBA2RGB);
}

}  // namespace spotkick::sim
