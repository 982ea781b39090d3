#pragma once
// The options of the volume study, shared by `study volume` and the paper's `study section3`
// and (the CSV switch) `study paper`.

#include <vector>

#include "studies/study.hpp"
#include "studies/volume/volume_study.hpp"

namespace cdpr::studies {

/// --limit, --cell, --no-check, --no-volume-csv, --volume-rule bound to `settings` and the two switches.
std::vector<StudyOption> volume_options(VolumeSettings* settings, bool* no_check, bool* no_csv);

/// The --no-volume-csv switch alone.
StudyOption no_volume_csv_option(bool* no_csv);

/// --volume-rule: adaptive or count.
StudyOption volume_rule_option(VolumeRule* rule);

/// `settings` with the switches applied.
VolumeSettings with_switches(VolumeSettings settings, bool no_check, bool no_csv);

}  // namespace cdpr::studies
