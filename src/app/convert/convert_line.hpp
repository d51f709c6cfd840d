#pragma once
// One line of `rotviz convert`'s JSON Lines stream: parsed, converted and answered.
#include "app/convert/convert_rotation.hpp"

#include <string>
#include <string_view>

namespace rotviz::convert {

/// Converts input line `number` (1-based) and appends one output line to `out`: the requested
/// kinds, or {"error": ..., "line": N} (with the line's "id" when it has one). Returns false
/// when the line failed. Never throws for any bytes of `line`.
bool convert_line(std::string_view line, long number, const Request& req, const Options& opt,
                  std::string& out);

/// The longest input line read: a longer one is answered with an error line and skipped
/// without being held in memory (a stream with no newline cannot exhaust it).
constexpr std::size_t kMaxLineBytes = 1u << 20;

/// Appends {"error": message, "line": number} (and "id": id when `id` is not empty).
void append_line_error(std::string& out, std::string_view message, long number,
                       std::string_view id = {});

}  // namespace rotviz::convert
