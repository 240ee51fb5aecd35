#include "sim/render/unit_meshes.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace spotkick::sim {
namespace {

constexpr float kPi = 3.14159265358979323846f;

using Index = std::uint16_t;

/// Appends one vertex, returns its index.
Index add(MeshData& m, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  m.vertices.insert(m.vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
  return static_cast<Index>(m.vertices.size() / 6 - 1);
}

/// Appends triangles (a, b, c) and (a, c, d).
void quad(MeshData& m, Index a, Index b, Index c, Index d) {
  m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
}

}  // namespace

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
      quad(m, add(m, c - su - v, n), add(m, c + su - v, n), add(m, c + su + v, n),
           add(m, c - su + v, n));
    }
  }
  return m;
}

MeshData unit_sphere(int slices) {
  const int stacks = slices * 3 / 4;
  MeshData m;
  for (int i = 0; i <= stacks; ++i) {
    const float theta = kPi * static_cast<float>(i) / static_cast<float>(stacks);  // from +z
    for (int j = 0; j <= slices; ++j) {
      const float phi = 2.0f * kPi * static_cast<float>(j) / static_cast<float>(slices);
      const Eigen::Vector3f p(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
      add(m, p, p);
    }
  }
  const int row = slices + 1;
  const auto at = [&](int a, int b) { return static_cast<Index>(a * row + b); };
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j)
      quad(m, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
  }
  return m;
}

MeshData unit_cylinder(int slices) {
  MeshData m;
  const auto ring = [slices](int j) {
    const float phi = 2.0f * kPi * static_cast<float>(j) / static_cast<float>(slices);
    return Eigen::Vector3f(std::cos(phi), std::sin(phi), 0.0f);
  };
  const Eigen::Vector3f half_z(0, 0, 0.5f);
  const Index side0 = static_cast<Index>(m.vertices.size() / 6);
  for (int j = 0; j <= slices; ++j) {
    const Eigen::Vector3f r = ring(j);
    add(m, r - half_z, r);
    add(m, r + half_z, r);
  }
  for (int j = 0; j < slices; ++j) {
    const auto b = static_cast<Index>(side0 + 2 * j);
    quad(m, b, static_cast<Index>(b + 2), static_cast<Index>(b + 3), static_cast<Index>(b + 1));
  }
  for (float sign : {-1.0f, 1.0f}) {
    const Eigen::Vector3f n(0, 0, sign);
    const Index centre = add(m, n * 0.5f, n);
    for (int j = 0; j <= slices; ++j) add(m, ring(j) + n * 0.5f, n);
    for (int j = 0; j < slices; ++j) {
      const auto a = static_cast<Index>(centre + 1 + j);
      const auto b = static_cast<Index>(a + 1);
      // Counter-clockwise seen from outside on either cap.
      if (sign > 0)
        m.indices.insert(m.indices.end(), {centre, a, b});
      else
        m.indices.insert(m.indices.end(), {centre, b, a});
    }
  }
  return m;
}

int detail_level(double radius_px) {
  const int finest = static_cast<int>(kRoundSlices.size()) - 1;
  if (!(radius_px >= 0.0)) return finest;  // NaN: be safe
  for (int level = 0; level < finest; ++level) {
    const double gap = radius_px * (1.0 - std::cos(M_PI / kRoundSlices[level]));
    if (gap <= kMaxSilhouetteErrorPx) return level;
  }
  return finest;
}

}  // namespace spotkick::sim
