#!/usr/bin/env bash
# JSON at the edges (docs/architecture.md, "Typed results, formats at the edges"): which files
# of the libraries may use nlohmann-json. Run by the tests (ctest -R layout); exits non-zero
# naming every other file that does, so that the claim stays mechanical.
set -euo pipefail
cd "$(dirname "$0")/.."

# The edges: writers, stage-cache codecs, a plan's response keys, file formats and the build stamp.
edges='(_output|_codec|_json)\.(hpp|cpp)$|^studies/plan/responses/|^studies/plan/plan_responses?\.(hpp|cpp)$'
formats='^core/(robot/robot_file|model/model_serialisation)\.cpp$|^engine/(stage_cache|version)\.(hpp|cpp)$'
# Studies that still assemble their summary inline, beside their computation (to be moved to
# writers; listed by name, so that no new file joins them unseen).
inline='^paper/(compensation_study|index_benchmark|paper_study|redundancy_study|section3_studies)\.(hpp|cpp)$'
inline+='|^studies/calibration/(calibration_posterior\.cpp|design_study\.(hpp|cpp))$|^studies/plan/sampling_run\.cpp$'
inline+='|^studies/(path/path|plane/plane|volume/volume)_command\.hpp$|^studies/sag/sag_study\.hpp$'
status=0
while IFS= read -r file; do
  if ! grep -qE "$edges|$formats|$inline" <<<"$file"; then
    echo "$file uses nlohmann-json: only writers (*_output.*), codecs (*_codec.*), plan response keys and file formats may"
    status=1
  fi
done < <(grep -rlE 'nlohmann' core doe sensitivity engine studies paper --include='*.hpp' --include='*.cpp' | sort)
[[ $status -eq 0 ]] && echo "json edges: only the writers, codecs, keys and formats use nlohmann-json"
exit $status
