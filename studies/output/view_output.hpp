#pragma once
// The page of `cdpr view` (docs/view.md): one self-contained HTML file, three.js and its orbit
// controls inlined (Debian's libjs-three, embedded at build time), the scene as JSON in the
// page, and the page's script (studies/output/robot_view.js).

#include <string>

#include "studies/view/robot_scene.hpp"

namespace cdpr::studies {

/// The page of the scene.
std::string view_html(const RobotScene& scene);

/// Writes `path`: the model's robot at the equilibrium at p_des, the nodes of `field_csv` (none
/// when empty) and the boxes of the summary.json of `boxes_dir` (none when empty); a report's
/// 3-D view (report.html links a view.html beside it).
void write_view(const std::string& path, const core::EquilibriumModel& model, const core::Vec3& p_des,
                const std::string& field_csv, const std::string& boxes_dir);

/// RW_max and RW_C of a study folder's summary.json (every "rw_max", "rw_c" box it holds,
/// named by where they stand), into scene->boxes; nothing when the folder has no summary.json.
/// @throws std::invalid_argument for a summary.json that is not JSON.
void add_study_boxes(const std::string& dir, RobotScene* scene);

}  // namespace cdpr::studies
