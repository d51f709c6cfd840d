#include "render/mesh_cache.hpp"

#include <algorithm>
#include <cmath>

namespace rotviz {
namespace {

constexpr double kPixelsPerSegment = 2.5;
constexpr int kLevels[] = {6, 8, 12, 16, 24, 32, 48, 64};

template <typename Key, typename Build>
const GpuMesh& find_or_build(std::map<Key, GpuMesh>& cache, const Key& key, Build build) {
  auto it = cache.find(key);
  if (it == cache.end()) {
    // Safe: a mesh is drawn as soon as it is returned, and GL keeps deleted buffers alive
    // until the draws that use them are done.
    if (cache.size() >= kMaxCachedMeshes) cache.clear();
    it = cache.emplace(key, GpuMesh(build())).first;
  }
  return it->second;
}

}  // namespace

int segments_for(double pixels) {
  const double wanted = 2.0 * M_PI * std::max(pixels, 0.0) / kPixelsPerSegment;
  for (int level : kLevels) {
    if (level >= wanted) return level;
  }
  return kLevels[std::size(kLevels) - 1];
}

int tube_segments_for(double pixels) {
  constexpr double kTubeSilhouettePixels = 0.35;
  for (int level : kLevels) {
    if (std::max(pixels, 0.0) * (1.0 - std::cos(M_PI / level)) <= kTubeSilhouettePixels) {
      return level;
    }
  }
  return kLevels[std::size(kLevels) - 1];
}

std::size_t MeshCache::size() const {
  return cylinders_.size() + cones_.size() + spheres_.size() + tori_.size() + bands_.size();
}

const GpuMesh& MeshCache::cylinder(int segments) {
  return find_or_build(cylinders_, segments, [&] { return make_cylinder(segments); });
}

const GpuMesh& MeshCache::cone(int segments) {
  return find_or_build(cones_, segments, [&] { return make_cone(segments); });
}

const GpuMesh& MeshCache::sphere(int segments) {
  return find_or_build(spheres_, segments,
                       [&] { return make_sphere(std::max(2, segments / 2), segments); });
}

const GpuMesh& MeshCache::band(double theta0, double theta1, int segments) {
  const int t0 = static_cast<int>(std::lround(theta0 * 1000));
  const int t1 = static_cast<int>(std::lround(theta1 * 1000));
  return find_or_build(bands_, std::make_tuple(t0, t1, segments), [&] {
    const double a = std::clamp(t0 / 1000.0, 0.0, M_PI), b = std::clamp(t1 / 1000.0, 0.0, M_PI);
    const int rings = std::max(1, static_cast<int>(std::ceil((b - a) / M_PI * segments / 2)));
    return make_sphere_band(a, std::max(b, a + 1e-3), rings, segments);
  });
}

const GpuMesh& MeshCache::torus(double minor, int segments, int tube_segments) {
  const int key = std::clamp(static_cast<int>(std::lround(minor * 1000)), 1, 999);
  return find_or_build(tori_, std::make_tuple(key, segments, tube_segments),
                       [&] { return make_torus(key / 1000.0, segments, tube_segments); });
}

}  // namespace rotviz
