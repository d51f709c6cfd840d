// CPU time a frame by stage of a PNG sequence, through rotviz's own code: the scene's
// evaluation, the renderer's stages (draw, resolve, text, read-back; Renderer::set_stage_observer)
// and the PNG file (encode: filter and deflate into memory; write: the file written and renamed).
//
//     frame_stages [--frames 120] [--size 1280x720] [--repeats 3] [--set name=value]... [preset]
//
// Every stage is timed with the calling thread's CPU clock (CLOCK_THREAD_CPUTIME_ID) and its
// wall clock. llvmpipe rasterizes in threads of its own unless LP_NUM_THREADS=0, so this program
// sets LP_NUM_THREADS=0 (unless the environment sets it): then the draw, resolve and read-back
// work is done in the calling thread and counted there. Frame 0 (the shaders compiled, the
// static layer drawn) is left out of the means; each stage's figure is the best of --repeats
// passes over the frames, one thread doing everything in turn (no encode thread).
#include "app/process/huge_pages.hpp"
#include "output/atomic_file.hpp"
#include "output/png.hpp"
#include "render/context.hpp"
#include "render/renderer.hpp"
#include "scene/evaluate.hpp"
#include "scene/preset.hpp"

#include <time.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using namespace rotviz;

struct Clocks {
  double cpu = 0, wall = 0;  // milliseconds
};

Clocks now() {
  timespec cpu{}, wall{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu);
  clock_gettime(CLOCK_MONOTONIC, &wall);
  auto ms = [](const timespec& t) {
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
  };
  return {ms(cpu), ms(wall)};
}

constexpr std::array<const char*, 7> kStages = {"evaluate", "draw",   "resolve", "text",
                                                "read-back", "encode", "write"};

int run(int argc, char** argv) {
  int frames = 120, width = 1280, height = 720, repeats = 3;
  std::string preset = "rotating-frame";
  std::vector<std::string> sets;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc) {
      frames = std::atoi(argv[++i]);
    } else if (a == "--repeats" && i + 1 < argc) {
      repeats = std::atoi(argv[++i]);
    } else if (a == "--size" && i + 1 < argc) {
      if (std::sscanf(argv[++i], "%dx%d", &width, &height) != 2) return 2;
    } else if (a == "--set" && i + 1 < argc) {
      sets.emplace_back(argv[++i]);
    } else if (!a.empty() && a[0] != '-') {
      preset = a;
    } else {
      std::fprintf(stderr, "frame_stages: unknown argument '%s'\n", a.c_str());
      return 2;
    }
  }
  if (frames < 2 || repeats < 1) return 2;
  setenv("LP_NUM_THREADS", "0", 0);  // before the context: llvmpipe reads it once

  const scene::SceneDescription description = scene::load_scene(preset);
  scene::ParameterSet params(description.parameters);
  params.set("frames=" + std::to_string(frames), false);
  for (const std::string& s : sets) params.set(s, false);

  Context context;
  Renderer renderer(context);
  RenderOptions options;
  options.width = width;
  options.height = height;
  const std::string dir = (std::filesystem::temp_directory_path() / "rotviz-frame-stages").string();
  std::filesystem::create_directories(dir);

  std::vector<Clocks> best(kStages.size(), Clocks{1e300, 1e300});
  std::size_t bytes = 0;
  for (int pass = 0; pass < repeats; ++pass) {
    std::vector<Clocks> sum(kStages.size());
    Clocks mark;
    auto stage_done = [&](std::size_t stage, int frame) {
      const Clocks t = now();
      if (frame > 0) {
        sum[stage].cpu += t.cpu - mark.cpu;
        sum[stage].wall += t.wall - mark.wall;
      }
      mark = t;
    };
    Image image;
    bytes = 0;
    for (int f = 0; f < frames; ++f) {
      renderer.set_stage_observer(
          [&](RenderStage s) { stage_done(1 + static_cast<std::size_t>(s), f); });
      mark = now();
      const scene::Scene scene = scene::evaluate(description, params, f);
      stage_done(0, f);
      renderer.render(scene, options, image);
      char* buffer = nullptr;
      std::size_t size = 0;
      std::FILE* memory = open_memstream(&buffer, &size);
      write_png(memory, image, PngWriteOptions{2, 0, {{"Software", "rotviz"}}});
      std::fclose(memory);
      stage_done(5, f);
      char name[32];
      std::snprintf(name, sizeof name, "/frame_%05d.png", f);
      write_atomically(dir + name, [&](std::FILE* out) { std::fwrite(buffer, 1, size, out); });
      stage_done(6, f);
      bytes += size;
      std::free(buffer);
    }
    for (std::size_t s = 0; s < kStages.size(); ++s) {
      best[s].cpu = std::min(best[s].cpu, sum[s].cpu / (frames - 1));
      best[s].wall = std::min(best[s].wall, sum[s].wall / (frames - 1));
    }
  }
  std::filesystem::remove_all(dir);

  std::printf("%s %dx%d, %d frames (frame 0 left out), best of %d, LP_NUM_THREADS=%s\n",
              preset.c_str(), width, height, frames, repeats, std::getenv("LP_NUM_THREADS"));
  std::printf("%-10s %8s %8s  (ms a frame)\n", "stage", "CPU", "wall");
  Clocks total;
  for (std::size_t s = 0; s < kStages.size(); ++s) {
    std::printf("%-10s %8.2f %8.2f\n", kStages[s], best[s].cpu, best[s].wall);
    total.cpu += best[s].cpu;
    total.wall += best[s].wall;
  }
  std::printf("%-10s %8.2f %8.2f   PNG %.1f KB a frame\n", "total", total.cpu, total.wall,
              static_cast<double>(bytes) / 1e3 / frames);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  rotviz::keep_heap_on_huge_pages();  // as rotviz's main: no page faults for each frame's buffers
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "frame_stages: %s\n", e.what());
    return 2;
  }
}
