#pragma once
// `rotviz convert --from-file FILE`: a recorded orientation log (scene/orientation_log.hpp) in,
// one JSON line per sample or per resampled time out. The contract is in
// docs/recorded-orientations.md.
#include "app/convert/convert_rotation.hpp"

#include <string>

namespace rotviz::convert {

/// The command line's log options, as typed.
struct LogArgs {
  std::string file;
  std::string format = "auto";
  std::string columns;
  std::string times;
  bool strict = false;
  std::string at;    ///< "A:B:STEP", seconds from the first sample
  std::string rate;  ///< samples per second
};

/// Reads the log and writes its lines through `write` (false: stdout failed). Returns the exit
/// status: 0, 1 (the file was refused: one line on stderr, nothing on stdout), 2 (usage).
int run_log(const LogArgs& args, const Request& req, const Options& opt,
            bool (*write)(const std::string&));

}  // namespace rotviz::convert
