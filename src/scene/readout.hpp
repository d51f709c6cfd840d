#pragma once
// The readout panel: one rotation written in the lecture's five coordinate systems (rotation
// matrix, Euler angles of a chosen sequence with both branches σ = ±1, axis-angle, rotation
// vector, unit quaternion), every number from the so3 library, with the singularity warning.
//
// JSON: "readout": {"rotation": R, "sequence": "ZYZ" | "$name", "show": true, "distance": false}
// adds the boolean parameter `readout` (default: "show", itself true by default).
#include "scene/rotation_spec.hpp"
#include "scene/scene.hpp"
#include "so3/euler.hpp"

#include <nlohmann/json_fwd.hpp>

#include <optional>
#include <string>

namespace rotviz::scene {

struct ReadoutSpec {
  RotationSpec rotation;
  std::string sequence = "ZYZ";  // or "$name"
  bool show = true;
  bool distance = false;  ///< one more line: θ's distance to its singular value
};

ReadoutSpec parse_readout(const nlohmann::json& j, const std::string& where,
                          const RotationLookup& rotations = {});
/// The readout block's fields (table "readout").
const FieldTable& readout_fields();

/// The warning appears when the middle angle is within this of its singular value (10°);
/// "singular" is said at so3's tolerance, where the first and third angles are not unique.
inline constexpr double kReadoutWarnWithin = 10.0 * so3::kPi / 180.0;

/// The panel for R (precondition: R in SO(3)). Angles in degrees with 1 decimal, other numbers
/// with 3, minus signs as U+2212. `distance`: a line "θ from singular" with the middle angle's
/// distance to its singular value (so3's distance_to_singularity) after the Euler lines.
Readout make_readout(const Eigen::Matrix3d& R, const so3::Sequence& seq, bool distance = false);

}  // namespace rotviz::scene
