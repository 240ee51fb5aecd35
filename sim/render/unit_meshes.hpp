// The renderer's unit shapes as plain vertex and index arrays (no GL here), and the level
// of detail of the round ones: the coarsest tessellation whose silhouette stays within
// kMaxSilhouetteErrorPx of the true outline at the shape's projected size.
//
// Why levels: on a software rasteriser (llvmpipe) a post 10 px wide drawn with 32 slices is
// 32 slivers a third of a pixel wide, each paying triangle set-up and partial-coverage
// blocks; 8 slices give the same outline to a quarter pixel. Near the camera (the ball at
// the kick) the finest level is used.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace spotkick::sim {

struct MeshData {
  std::vector<float> vertices;         ///< x y z nx ny nz per vertex
  std::vector<std::uint16_t> indices;  ///< counter-clockwise triangles seen from outside
};

/// Cube [-0.5, 0.5]^3 with one flat normal per face.
MeshData unit_box();
/// UV sphere of radius 1 with radial normals: SLICES around z, SLICES * 3 / 4 stacks.
MeshData unit_sphere(int slices);
/// Cylinder of radius 1 and length 1 along z, centred; smooth side, flat caps.
MeshData unit_cylinder(int slices);

/// Slices around the axis of a sphere or cylinder at each level of detail, coarsest first.
/// The finest is the renderer's original tessellation (reference mode uses only it).
constexpr std::array<int, 3> kRoundSlices = {8, 16, 32};
/// Largest gap allowed between the polygonal and the true outline, in pixels.
constexpr double kMaxSilhouetteErrorPx = 0.25;

/// Index into kRoundSlices for a round shape whose radius projects to RADIUS_PX pixels:
/// the coarsest level whose inscribed polygon deviates from the circle by at most
/// kMaxSilhouetteErrorPx (radius * (1 - cos(pi / slices))), else the finest.
int detail_level(double radius_px);

}  // namespace spotkick::sim
