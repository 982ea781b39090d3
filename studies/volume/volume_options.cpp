#include "studies/volume/volume_options.hpp"

namespace cdpr::studies {

StudyOption no_volume_csv_option(bool* no_csv) {
  return StudyOption::plain("--no-volume-csv",
                            "do not write volume.csv (one row per cell, about 100 MB per volume at 5 cm cells)", no_csv);
}

std::vector<StudyOption> volume_options(VolumeSettings* settings, bool* no_check, bool* no_csv) {
  StudyOption limits = StudyOption::within("--limit", "error limits, m (repeat or comma-separate)", &settings->limits, 0.0);
  return {limits, StudyOption::above("--cell", "volume cell side, m", &settings->spacing, 0.0),
          StudyOption::plain("--no-check", "skip the half-spacing convergence check", no_check),
          no_volume_csv_option(no_csv)};
}

VolumeSettings with_switches(VolumeSettings settings, bool no_check, bool no_csv) {
  settings.convergence_check = !no_check;
  settings.write_csv = !no_csv;
  return settings;
}

}  // namespace cdpr::studies
