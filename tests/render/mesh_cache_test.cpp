// The renderer's mesh cache stays bounded when a scene animates the keys of its meshes.
#include "render/mesh_cache.hpp"
#include "render/context.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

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

// A tube's sides: the fewest levels whose silhouette is within 0.35 px of the circle's, checked
// against r (1 − cos(π / n)) on both sides of each threshold.
TEST(MeshCache, TubeSidesKeepTheSilhouetteWithinAThirdOfAPixel) {
  const std::vector<int> levels = {6, 8, 12, 16, 24, 32, 48, 64};
  for (double r : {0.0, 0.5, 1.0, 2.0, 2.6, 2.7, 4.0, 4.6, 4.7, 10.0, 10.4, 50.0, 400.0}) {
    const int n = tube_segments_for(r);
    const auto at = std::find(levels.begin(), levels.end(), n);
    ASSERT_NE(at, levels.end()) << r;
    if (n < 64) {
      EXPECT_LE(r * (1 - std::cos(M_PI / n)), 0.35) << r;
    }
    if (n > 6) {
      EXPECT_GT(r * (1 - std::cos(M_PI / *(at - 1))), 0.35) << r;  // fewer: too coarse
    }
  }
  EXPECT_EQ(tube_segments_for(2.6), 6);
  EXPECT_EQ(tube_segments_for(4.0), 8);  // a trail at 1280x720: 12 by segments_for
  EXPECT_EQ(segments_for(4.0), 12);
  EXPECT_EQ(tube_segments_for(10.0), 12);
}

}  // namespace
}  // namespace rotviz
