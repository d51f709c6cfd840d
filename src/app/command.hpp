#pragma once
// One CLI subcommand: the CLI11 sub-app it registered and the action run after parsing.
#include <CLI/CLI.hpp>

#include <functional>

namespace rotviz {

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;  // returns the process exit code
};

}  // namespace rotviz
