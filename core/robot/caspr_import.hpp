#pragma once
// Robots from CASPR's model library (data/model_config/models/SCDM/ in CASPR): a single-body
// spatial model, its bodies file (one link_rigid with a SPATIAL_* joint: mass, com_location,
// q_initial, q_min, q_max) and its cables file (cable_ideal elements of one cable_set: the
// link-0 attachment is A_i, the link-1 attachment b_i, force_min and force_max the tension
// bounds). What CASPR does not describe (the pulleys, their axes, the dead lengths, the
// cables' material and law) comes from CasprImportOptions, and the robot records, in its
// "sources", where every value came from.

#include <optional>
#include <string>

#include "core/robot/robot.hpp"

namespace cdpr::core {

struct CasprImportOptions {
  std::string cable_set;                          ///< empty: the file's default_cable_set
  PulleyDesign pulley{Joint::kSR, 0.100, 0.0665};  ///< every cable's: the paper's SR pulley
  Vec3 axis = Vec3::UnitZ();                      ///< swivel axis of the pulleys at or above the start pose
  /// Swivel axis of the pulleys below CASPR's start pose (q_initial); none: `axis`.
  std::optional<Vec3> lower_axis;
  double dead_length = 1.0;         ///< l_i = |A_i - C_i|, m, for every cable
  double young_modulus = 110e9;     ///< E, Pa
  double diameter = 0.006;          ///< d_c, m
  double law_e2 = 0.0, law_e3 = 0.0;  ///< the cable law's E2 and E3, Pa (MODEL.md §10)
};

/// The robot the two files describe. `bodies_name` and `cables_name` name them in messages.
/// @throws std::invalid_argument for malformed XML, several links, a joint that is not
///         spatial, a cable type other than cable_ideal, an attachment to a link other than
///         0 and 1, a missing or non-numeric value, or an unknown cable set, naming the
///         element and its line; and as validate(Robot).
Robot import_caspr(const std::string& bodies_xml, const std::string& bodies_name, const std::string& cables_xml,
                   const std::string& cables_name, const CasprImportOptions& options);

/// The same from the two files' paths.
Robot import_caspr_files(const std::string& bodies_path, const std::string& cables_path, const CasprImportOptions& options);

}  // namespace cdpr::core
