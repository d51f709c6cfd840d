#pragma once
#include "app/command.hpp"

namespace rotviz {

// `rotviz schema`: the JSON Schema (draft 2020-12) of the scene format, on stdout.
Command add_schema_command(CLI::App& root);

}  // namespace rotviz
