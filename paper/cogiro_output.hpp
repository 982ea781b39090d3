#pragma once
// What `cdpr study cogiro` writes: summary.json, report.md, the figures (R_V curves of the
// three configurations, the plan's responses and effects, the (r_p, h) maps) and their data,
// beside each configuration's plane and volume folders.

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "paper/cogiro_study.hpp"

namespace cdpr::paper {

/// study, robot, settings, configurations (pulley, plane, volume, index and orientation
/// index over RW_C), plan (the experiment with orientation effects, runs by test), optimum
/// (lines, optima, the orientation map's lines), answers (the three questions), seconds.
nlohmann::json cogiro_summary_json(const CogiroResult& result, const CogiroSettings& settings, double seconds);

/// Writes `summary` as summary.json, report.md, the figures and their data into ctx.out_dir;
/// logs the answers.
void write_cogiro(const studies::StudyContext& ctx, const CogiroResult& result, const CogiroSettings& settings,
                  const nlohmann::json& summary);

/// report.md: the settings, the three answers with their numbers, the figures.
void write_cogiro_report(const std::string& path, const CogiroResult& result, const CogiroSettings& settings,
                         double seconds);

/// One line per answer.
void log_answers(std::ostream& log, const CogiroAnswers& answers);

}  // namespace cdpr::paper
