#include "studies/volume/volume_options.hpp"

namespace cdpr::studies {

StudyOption no_volume_csv_option(bool* no_csv) {
  return StudyOption::plain("--no-volume-csv",
                            "do not write volume.csv (one row per solved cell: about 100 MB per volume at 5 cm cells by counting)", no_csv);
}

StudyOption volume_rule_option(VolumeRule* rule) {
  return StudyOption::parsed("--volume-rule",
                             "how V_L and R_V are found: adaptive (cells solved only where the error crosses a limit or "
                             "the feasibility boundary, the rest filled from solved block corners; its error estimate "
                             "is in summary.json) or count (every cell solved, the paper's rule)",
                             [rule](const std::string& text) { *rule = parse_volume_rule(text); }, to_string(*rule));
}

std::vector<StudyOption> volume_options(VolumeSettings* settings, bool* no_check, bool* no_csv) {
  StudyOption limits = StudyOption::within("--limit", "error limits, m (repeat or comma-separate)", &settings->limits, 0.0);
  return {limits, StudyOption::above("--cell", "volume cell side, m", &settings->spacing, 0.0),
          StudyOption::plain("--no-check", "skip the half-spacing convergence check", no_check),
          no_volume_csv_option(no_csv), volume_rule_option(&settings->rule),
          StudyOption::within("--volume-level", "adaptive rule: the first blocks are 2^level cells a side",
                              &settings->coarse_level, 1, 10),
          StudyOption::above("--volume-spread",
                             "adaptive rule: the largest spread of a block's corner errors that is filled in, m (the "
                             "R_V curve's accuracy between the limits)",
                             &settings->spread, 0.0)};
}

VolumeSettings with_switches(VolumeSettings settings, bool no_check, bool no_csv) {
  settings.convergence_check = !no_check;
  settings.write_csv = !no_csv;
  return settings;
}

}  // namespace cdpr::studies
