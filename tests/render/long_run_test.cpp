// A long sequence does no more work per frame and holds no more memory as it goes on: the
// renderer's deterministic work counters and the heap, never a clock (CI shares the machine;
// frames per second belong to bench/long_run.py and bench/frames_benchmark.py).
#include "gl_suite.hpp"
#include "render/renderer.hpp"
#include "scene/evaluate.hpp"
#include "scene/preset.hpp"

#include <gtest/gtest.h>

#include <malloc.h>

#include <cstddef>
#include <string>
#include <vector>

namespace rotviz {
namespace {

class LongRun : public GlSuite<::testing::Test> {};

// Bytes of the heap in use (small blocks and mmapped large ones); 0 where an allocator other
// than glibc's answers (ASan's), which then skips the memory half of the test.
std::size_t heap_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

struct FrameWork {
  std::size_t indices = 0;  // triangle indices drawn
  std::size_t copied = 0;   // primitives copied from the static layer instead
  std::size_t text = 0;     // text pieces laid over the figure
};

// rotating-frame without trails turning 4 times over 2,000 frames (a loop: frame k + 500 shows
// the view of frame k), rendered in order as a sequence is, through one renderer. The work of
// every frame of the fourth turn equals that of the same frame of the second turn, and the heap
// after the fourth turn holds at most 256 KiB more than after the first (a leak of 200 bytes a
// frame is 280 KB over the last 1,400 frames; a mesh or a layer kept per frame is far more).
TEST_F(LongRun, SameViewsDoTheSameWorkAndTheHeapStaysFlat) {
  constexpr int kFrames = 2000, kPeriod = 500;
  const scene::SceneDescription d = scene::load_scene("rotating-frame");
  scene::ParameterSet params(d.parameters);
  params.set("frames=" + std::to_string(kFrames), false);
  params.set("angle=8*pi", false);
  params.set("trails=false", false);
  ASSERT_EQ(scene::frame_count(d, params), kFrames);

  RenderOptions options;
  options.width = 96;
  options.height = 54;
  Renderer renderer(context());
  Image images[2];  // alternating, as the sequence writer's buffers
  std::vector<FrameWork> work(kFrames);
  std::size_t heap_after_first_turn = 0;
  for (int f = 0; f < kFrames; ++f) {
    const scene::Scene s = scene::evaluate(d, params, f);
    renderer.render(s, options, images[f % 2]);
    work[f] = {renderer.indices_drawn(), renderer.static_primitives(),
               renderer.text_layout(s, options).pieces.size()};
    if (f == kPeriod - 1) heap_after_first_turn = heap_in_use();
  }
  const std::size_t heap_at_the_end = heap_in_use();

  for (int f = kPeriod; f < 2 * kPeriod; ++f) {
    const FrameWork& a = work[f];
    const FrameWork& b = work[f + 2 * kPeriod];
    EXPECT_GT(a.indices, 0u) << "frame " << f << " drew nothing";
    EXPECT_EQ(b.indices, a.indices) << "frame " << f + 2 * kPeriod << " against frame " << f;
    EXPECT_EQ(b.copied, a.copied) << "frame " << f + 2 * kPeriod << " against frame " << f;
    EXPECT_EQ(b.text, a.text) << "frame " << f + 2 * kPeriod << " against frame " << f;
  }
  if (heap_after_first_turn == 0) GTEST_SKIP() << "mallinfo2 reports no heap (not glibc's)";
  EXPECT_LE(heap_at_the_end, heap_after_first_turn + 256 * 1024)
      << "heap " << heap_after_first_turn << " bytes after frame " << kPeriod - 1 << ", "
      << heap_at_the_end << " after frame " << kFrames - 1;
}

}  // namespace
}  // namespace rotviz
