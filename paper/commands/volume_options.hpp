#pragma once
// The options of the volume study, shared by `study volume`, `study section3` and (the CSV
// switch) `study paper`.

#include <vector>

#include "studies/study.hpp"
#include "studies/volume/volume_study.hpp"

namespace cdpr::paper {

/// --limit, --cell, --no-check, --no-volume-csv bound to `settings` and the two switches.
std::vector<studies::StudyOption> volume_options(studies::VolumeSettings* settings, bool* no_check, bool* no_csv);

/// The --no-volume-csv switch alone.
studies::StudyOption no_volume_csv_option(bool* no_csv);

/// `settings` with the switches applied.
studies::VolumeSettings with_switches(studies::VolumeSettings settings, bool no_check, bool no_csv);

}  // namespace cdpr::paper
