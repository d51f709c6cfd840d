#pragma once
// The unit meshes of the renderer, built on first use at the tessellation a primitive needs
// for its size on screen: enough segments for a smooth silhouette, and no sliver triangles
// (llvmpipe shades whole pixel blocks along a triangle, so sub-pixel slivers cost as much as
// wide ones).
#include "render/gpu_mesh.hpp"

#include <cstddef>
#include <map>
#include <tuple>

namespace rotviz {

/// Segments around a circle of `pixels` radius: one per kPixelsPerSegment of circumference,
/// rounded up to one of a few levels (so few meshes are built) between 6 and 64.
int segments_for(double pixels);

/// Sides of a tube of `pixels` radius (trails, paths, orbits: the curves of many short pieces):
/// the fewest of the same levels whose polygon's silhouette lies within 0.35 px of the circle's,
/// r (1 − cos(π / n)) ≤ 0.35 (6 sides up to r = 2.6 px, 8 up to 4.6, 12 up to 10.3). The
/// shading is the circle's either way (the vertex normals are the circle's).
int tube_segments_for(double pixels);

/// Meshes kept per kind. Bands and tori are keyed by angles and ratios a scene may animate, so
/// a long sequence could otherwise build a new mesh every frame and keep them all; beyond this
/// the kind's cache starts again (the presets use fewer than 20 meshes of a kind).
constexpr std::size_t kMaxCachedMeshes = 256;

class MeshCache {
 public:
  const GpuMesh& cylinder(int segments);
  const GpuMesh& cone(int segments);
  const GpuMesh& sphere(int segments);  // segments around; half as many rings
  /// A sphere band (make_sphere_band), keyed by its angles in milliradians.
  const GpuMesh& band(double theta0, double theta1, int segments);
  /// Tube radius `minor` (relative to the centre circle), with the given segment counts.
  const GpuMesh& torus(double minor, int segments, int tube_segments);
  /// Meshes held now, of all kinds.
  std::size_t size() const;

 private:
  std::map<int, GpuMesh> cylinders_, cones_, spheres_;
  std::map<std::tuple<int, int, int>, GpuMesh> tori_;  // minor in thousandths, segments
  std::map<std::tuple<int, int, int>, GpuMesh> bands_;
};

}  // namespace rotviz
