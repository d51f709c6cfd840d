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
  if (it == cache.end()) it = cache.emplace(key, GpuMesh(build())).first;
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

const GpuMesh& MeshCache::torus(double minor, int segments, int tube_segments) {
  const int key = std::clamp(static_cast<int>(std::lround(minor * 1000)), 1, 999);
  return find_or_build(tori_, std::make_tuple(key, segments, tube_segments), [&] {
    return make_torus(key / 1000.0, segments, tube_segments);
  });
}

}  // namespace rotviz
