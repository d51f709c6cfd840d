#pragma once
// One line of `rotviz convert`'s JSON Lines stream: parsed, converted and answered.
#include "app/convert_rotation.hpp"

#include <string>
#include <string_view>

namespace rotviz::convert {

/// Converts input line `number` (1-based) and appends one output line to `out`: the requested
/// kinds, or {"error": ..., "line": N} (with the line's "id" when it has one). Returns false
/// when the line failed. Never throws for any bytes of `line`.
bool convert_line(std::string_view line, long number, const Request& req, const Options& opt,
                  std::string& out);

}  // namespace rotviz::convert
