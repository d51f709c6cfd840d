// The renderer's mesh cache stays bounded when a scene animates the keys of its meshes.
#include "render/mesh_cache.hpp"
#include "render/context.hpp"

#include <gtest/gtest.h>

namespace rotviz {
namespace {

TEST(MeshCache, AnimatedBandsAndToriDoNotAccumulate) {
  Context context;
  MeshCache cache;
  const GpuMesh* first = &cache.band(0.0, 1.0, 16);
  EXPECT_EQ(&cache.band(0.0, 1.0, 16), first);  // the same key gives the same mesh
  EXPECT_EQ(cache.size(), 1u);
  // A patch whose band grows a milliradian a frame, over 3000 frames: 3000 distinct bands.
  for (int frame = 0; frame < 3000; ++frame) {
    cache.band(0.0, 0.01 + frame * 1e-3, 16);
    cache.torus(0.001 + (frame % 990) * 1e-3, 16, 8);
    ASSERT_LE(cache.size(), 2 * kMaxCachedMeshes);
  }
  EXPECT_GE(cache.size(), 2u);
}

}  // namespace
}  // namespace rotviz
