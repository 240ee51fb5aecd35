// Tests for sim/render/unit_meshes.cpp: every mesh is closed and faces outward (its signed
// volume is positive and matches the inscribed solid's closed form), the sphere's vertices
// lie on the unit sphere, and detail_level picks the coarsest level within the error bound.
#include "sim/render/unit_meshes.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>  // cross()
#include <cmath>

namespace spotkick::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector3d vertex(const MeshData& m, int i) {
  return Eigen::Vector3d(m.vertices[6 * i], m.vertices[6 * i + 1], m.vertices[6 * i + 2]);
}

/// Signed volume by the divergence theorem: positive when every triangle is
/// counter-clockwise seen from outside, the enclosed volume when the mesh is closed.
double signed_volume(const MeshData& m) {
  double v = 0;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const Eigen::Vector3d a = vertex(m, m.indices[t]), b = vertex(m, m.indices[t + 1]),
                          c = vertex(m, m.indices[t + 2]);
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

/// Triangles whose normal points toward the centre (never, on a convex outward mesh). The
/// poles' triangles are degenerate (the south pole's vertices sit within float rounding of
/// one point, area ~1e-8) and skipped.
int inward_triangles(const MeshData& m) {
  int n = 0;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const Eigen::Vector3d a = vertex(m, m.indices[t]), b = vertex(m, m.indices[t + 1]),
                          c = vertex(m, m.indices[t + 2]);
    const Eigen::Vector3d normal = (b - a).cross(c - a);
    if (normal.norm() > 1e-6 && normal.dot((a + b + c) / 3.0) <= 0) ++n;
  }
  return n;
}

TEST(UnitMeshes, BoxIsTheUnitCube) {
  const MeshData box = unit_box();
  EXPECT_EQ(box.indices.size(), 36u);
  EXPECT_NEAR(signed_volume(box), 1.0, 1e-6);
  EXPECT_EQ(inward_triangles(box), 0);
}

TEST(UnitMeshes, CylinderIsTheInscribedPrismAtEveryLevel) {
  for (int slices : kRoundSlices) {
    const MeshData c = unit_cylinder(slices);
    // A regular N-gon of circumradius 1 has area N/2 sin(2 pi / N); the length is 1.
    EXPECT_NEAR(signed_volume(c), 0.5 * slices * std::sin(2 * kPi / slices), 1e-5) << slices;
    EXPECT_EQ(inward_triangles(c), 0) << slices;
  }
}

TEST(UnitMeshes, SphereIsInscribedAndConvergesToTheBall) {
  double previous_gap = 1.0;
  for (int slices : kRoundSlices) {
    const MeshData s = unit_sphere(slices);
    for (size_t i = 0; i < s.vertices.size() / 6; ++i)
      ASSERT_NEAR(vertex(s, static_cast<int>(i)).norm(), 1.0, 1e-6);
    const double gap = 4.0 / 3.0 * kPi - signed_volume(s);
    EXPECT_GT(gap, 0.0) << slices;  // inscribed: never more than the ball
    EXPECT_LT(gap, previous_gap) << slices;
    previous_gap = gap;
    EXPECT_EQ(inward_triangles(s), 0) << slices;
  }
  EXPECT_LT(previous_gap / (4.0 / 3.0 * kPi), 0.02);  // the finest is within 2 % of the ball
}

TEST(UnitMeshes, DetailLevelIsTheCoarsestWithinTheOutlineBound) {
  const int finest = static_cast<int>(kRoundSlices.size()) - 1;
  const auto gap = [](double r, int level) {
    return r * (1.0 - std::cos(kPi / kRoundSlices[level]));
  };
  for (double r = 0.0; r < 200.0; r += 0.37) {
    const int level = detail_level(r);
    ASSERT_GE(level, 0);
    ASSERT_LE(level, finest);
    if (level < finest) {
      EXPECT_LE(gap(r, level), kMaxSilhouetteErrorPx) << r;
    }
    if (level > 0) {
      EXPECT_GT(gap(r, level - 1), kMaxSilhouetteErrorPx) << r;
    }
  }
  EXPECT_EQ(detail_level(1.0), 0);  // a distant post: 8 slices
  EXPECT_EQ(detail_level(1e6), finest);
  EXPECT_EQ(detail_level(std::nan("")), finest);
}

}  // namespace
}  // namespace spotkick::sim
