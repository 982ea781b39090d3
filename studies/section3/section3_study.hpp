#pragma once
// §3 of the paper in one run: path, plane and volume studies for CDPR3 and CDPR4 with SR and
// DR pulleys, our numbers beside the paper's, and the orderings the paper reports checked.

#include <nlohmann/json.hpp>

#include "studies/section3/path_study.hpp"
#include "studies/section3/plane_study.hpp"
#include "studies/section3/volume_study.hpp"

namespace cdpr::studies {

struct Section3Settings {
  PathSettings path;
  PlaneSettings plane;
  VolumeSettings volume;
};

/// `base` gives the model options, engine and out_dir; its robot's pulley dimensions,
/// cable and mass are applied to both presets (Table 1 by default).
nlohmann::json run_section3_study(const StudyContext& base, const Section3Settings& settings);

}  // namespace cdpr::studies
