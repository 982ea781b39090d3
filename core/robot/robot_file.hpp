#pragma once
// Robot files (JSON): the schema of the `cdpr point` issue, every field validated.
//
// { "name": "...", "pulleys": [[x,y,z], ...], "winches": [[x,y,z], ...],
//   "platform_mass": 300, "gravity": 9.81,
//   "cable":  { "young_modulus": 102.2e9, "diameter": 0.004, "max_tension": 5140 },
//             (optional: "linear_mass" kg/m, "law_e2" and "law_e3" Pa for a stiffening rope, MODEL.md §10)
//   "pulley": { "joint": "sr", "lever_arm": 0.1, "radius": 0.0665 }, "floor": 0 }
// ("floor" optional: the workspace floor when the winches' exit points are above it)

#include <string>

#include "core/robot/robot.hpp"

namespace cdpr::core {

/// Parses a robot from JSON text; `source` names it in error messages.
/// Unknown keys are rejected (they are usually typos). `gravity` is optional (9.81).
/// @throws std::invalid_argument for malformed JSON, a missing or mistyped field, or a
///         value outside its limits (see validate()).
Robot parse_robot_json(const std::string& text, const std::string& source);

/// Reads and parses a robot file. @throws std::invalid_argument (also when unreadable).
Robot load_robot_file(const std::string& path);

/// A robot as JSON, in the file schema (round-trips through parse_robot_json).
std::string robot_to_json(const Robot& robot);

/// "cdpr3", "cdpr4" or a path to a robot file.
Robot robot_from_spec(const std::string& preset_or_path);

}  // namespace cdpr::core
