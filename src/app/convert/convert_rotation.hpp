#pragma once
// The conversions behind `rotviz convert`: which kinds were asked for (--to), reading one rotation
// from a JSON line or from command-line values (--from), and writing it in every requested kind,
// as JSON or for a person. The maths is rotviz::so3; this file only maps the contract onto it.
#include "app/convert/convert_json.hpp"
#include "so3/euler.hpp"
#include "so3/quaternion.hpp"
#include "so3/rotation_kind.hpp"

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rotviz::convert {

/// A mistake in the command line (unknown kind or sequence, wrong number of values): exit 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using so3::Kind;
using so3::Rotation;
/// The --to list (so3::KindList).
using Request = so3::KindList;

/// Parse the --to list "matrix,quat,euler:ZYZ,euler:xyz" (so3::parse_kinds). Throws UsageError
/// naming the bad item and the valid kinds (or the 24 valid sequences).
Request parse_kinds(std::string_view list);

/// Unit handling and the singularity tolerance (always stored in radians).
struct Options {
  bool degrees = false;
  double tolerance = so3::kDefaultSingularityTolerance;  // radians
};

/// Angle of the user's unit to radians and back. Division first, so that the canonical ranges
/// map exactly: pi -> 180, pi/2 -> 90 (rounding is monotonic).
inline double to_radians(double a, const Options& o) {
  return o.degrees ? a / 180.0 * so3::kPi : a;
}
inline double from_radians(double a, const Options& o) {
  return o.degrees ? a / so3::kPi * 180.0 : a;
}

/// The rotation of one JSON line (an object with exactly one of "matrix", "quat", "rotvec",
/// "axis_angle", "euler", and optionally "id" and "project"). Throws so3::InputError with a
/// one-line message for anything that is not a valid rotation.
Rotation rotation_from_line(const JsonValue& line, const Options& opt);

/// The rotation of the line {"quat": c}: c normalized, canonical sign. Throws so3::InputError as
/// rotation_from_line does for the same line (norm 0). Precondition: c finite.
Rotation rotation_from_quat(const double (&c)[4]);

/// The rotation given on the command line: --from KIND and its values (matrix 9 row-major,
/// quat 4, rotvec 3, axis-angle 4 = axis then angle, euler:SEQ 3). Throws UsageError for an
/// unknown kind or a wrong count, so3::InputError for values that are no rotation.
Rotation rotation_from_values(std::string_view from, const std::vector<double>& values,
                              const Options& opt);

/// Append `"key":value` members (comma-separated, no braces) for every requested kind.
void append_json_members(std::string& out, const Rotation& rot, const Request& req,
                         const Options& opt);

/// A few aligned lines for a person (the single-rotation form without --json).
std::string format_for_person(const Rotation& rot, const Request& req, const Options& opt);

}  // namespace rotviz::convert
