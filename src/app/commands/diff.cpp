#include "app/commands/diff.hpp"

#include "output/image_diff.hpp"
#include "output/png.hpp"

#include <cstdio>
#include <memory>

namespace rotviz {
namespace {

struct DiffArguments {
  std::string actual, expected, diff_out;
  DiffTolerance tolerance;
};

int run(const DiffArguments& args) {
  const Image a = load_png(args.actual).image;
  const Image b = load_png(args.expected).image;
  const DiffResult r = compare(a, b, args.tolerance);
  if (!r.same_size) {
    std::printf("size mismatch: %s is %dx%d, %s is %dx%d\n", args.actual.c_str(), a.width, a.height,
                args.expected.c_str(), b.width, b.height);
    if (!args.diff_out.empty()) {
      std::printf("diff image: %s not written (images of different sizes have no difference)\n",
                  args.diff_out.c_str());
    }
    return 1;
  }
  std::printf("identical pixels: %s\n", r.identical ? "yes" : "no");
  std::printf("largest channel difference: %d\n", r.largest);
  std::printf("pixels beyond %d levels: %zu (%.6f%% of %d)\n", args.tolerance.max_channel, r.beyond,
              100.0 * r.fraction, a.width * a.height);
  std::printf("rms: %.6f\n", r.rms);
  std::printf("result: %s (at most %.6f%% of pixels may differ by more than %d levels)\n",
              r.pass ? "pass" : "FAIL", 100.0 * args.tolerance.max_fraction,
              args.tolerance.max_channel);
  // Written whatever the verdict (identical pixels too: its third panel is black), so that a
  // script or CI job that keeps D always finds the one it asked for.
  if (!args.diff_out.empty()) {
    save_png(args.diff_out, diff_strip(a, b));
    std::printf("diff image: %s (actual | expected | difference x10)\n", args.diff_out.c_str());
  }
  return r.pass ? 0 : 1;
}

}  // namespace

Command add_diff_command(CLI::App& root) {
  Command cmd;
  auto args = std::make_shared<DiffArguments>();
  cmd.app = root.add_subcommand(
      "diff", "Compare two PNG images (exit 0 within tolerance, 1 beyond, 2 on error)");
  CLI::App& app = *cmd.app;
  app.add_option("actual", args->actual, "the image under test")->required();
  app.add_option("expected", args->expected, "the reference image")->required();
  app.add_option("--diff-out", args->diff_out,
                 "write actual | expected | difference x10 side by side to this PNG (whenever the "
                 "sizes match)");
  app.add_option("--max-channel", args->tolerance.max_channel,
                 "levels (0-255) a channel may differ by, after compositing over grey")
      ->check(CLI::Range(0, 255))
      ->capture_default_str();
  app.add_option("--max-fraction", args->tolerance.max_fraction,
                 "fraction of pixels allowed beyond --max-channel")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd.run = [args] { return run(*args); };
  return cmd;
}

}  // namespace rotviz
