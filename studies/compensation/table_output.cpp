#include "studies/compensation/table_output.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/model/model_serialisation.hpp"
#include "studies/output/json_output.hpp"

namespace cdpr::studies {

InterpolationStudy interpolation_study(std::vector<InterpolationError> errors, double target) {
  InterpolationStudy s;
  s.errors = std::move(errors);
  s.target = target;
  for (std::size_t k = 0; k + 1 < s.errors.size(); ++k) {
    const InterpolationError& fine = s.errors[k];
    const InterpolationError& coarse = s.errors[k + 1];
    s.orders.push_back(std::log(coarse.rms_pose_error / fine.rms_pose_error) /
                       std::log(coarse.spacing.maxCoeff() / fine.spacing.maxCoeff()));
  }
  if (!s.errors.empty() && s.errors.front().max_pose_error > 0.0) {
    s.spacing_for_target = s.errors.front().spacing.maxCoeff() * std::sqrt(target / s.errors.front().max_pose_error);
  }
  return s;
}

namespace {

std::ofstream open_for_writing(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  return out;
}

void write_csv(const std::string& path, const CorrectionTable& table) {
  std::ofstream out = open_for_writing(path);
  out << "x,y,z,commanded,set";
  for (int i = 1; i <= table.cables; ++i) out << ",dl_" << i;
  for (int i = 1; i <= table.cables; ++i) out << ",t_" << i;
  out << '\n';
  for (std::size_t n = 0; n < table.records.size(); ++n) {
    const TableRecord& r = table.records[n];
    const core::Vec3 p = table.grid.node(n);
    fmt::print(out, "{:.9g},{:.9g},{:.9g},{},{}", p.x(), p.y(), p.z(), r.commanded, r.set_code);
    for (int i = 0; i < table.cables; ++i) fmt::print(out, ",{:.17g}", r.correction[i]);
    for (int i = 0; i < table.cables; ++i) fmt::print(out, ",{:.17g}", r.tension[i]);
    out << '\n';
  }
}

nlohmann::json error_json(const InterpolationError& e) {
  return {{"spacing", vec3_json(e.spacing)},      {"points", e.points},
          {"max_length_error", e.max_length_error}, {"max_pose_error", e.max_pose_error},
          {"rms_pose_error", e.rms_pose_error},   {"failed", e.failed}};
}

nlohmann::json header_json(const core::Robot& robot, const core::EvaluationOptions& options, const CorrectionTable& table,
                           const InterpolationStudy& study) {
  const core::GridSpec& g = table.grid;
  nlohmann::json errors = nlohmann::json::array();
  for (const InterpolationError& e : study.errors) errors.push_back(error_json(e));
  std::size_t commanded = 0;
  for (const TableRecord& r : table.records) commanded += r.commanded != 0;
  return {{"grid", {{"min", vec3_json(table.box.min)}, {"max", vec3_json(table.box.max)}, {"spacing", vec3_json(g.spacing)},
                    {"nodes", g.n}, {"order", "x fastest, then y, then z"}}},
          {"cables", table.cables},
          {"nodes_commanded", commanded},
          {"columns", "x,y,z (m), commanded (0/1), set (100a+10b+c, 0: every cable), dl_i = command_i - L_TS,i (m; the command is the unstretched L0_i less the cable's length offset), t_i (N); "
                      "NaN: no command"},
          {"interpolation", {{"method", "trilinear"}, {"errors", errors}, {"orders", study.orders},
                             {"target", study.target}, {"spacing_for_target", number_or_null(study.spacing_for_target)}}},
          {"model", nlohmann::json::parse(core::canonical_model(robot, options))}};
}

std::string c_number(double v) { return std::isnan(v) ? std::string("NAN") : fmt::format("{:.17g}", v); }

void write_c_header(const std::string& path, const CorrectionTable& table) {
  std::ofstream out = open_for_writing(path);
  const core::GridSpec& g = table.grid;
  out << "/* Correction table written by cdpr compensate --grid: dL[z][y][x][cable] = command - L_TS (m), NAN where\n"
         " * there is no command; add the trilinear interpolation of it to the standard length. */\n"
         "#ifndef CDPR_CORRECTIONS_H\n#define CDPR_CORRECTIONS_H\n#include <math.h>\n\n";
  fmt::print(out, "#define CDPR_TABLE_NX {}\n#define CDPR_TABLE_NY {}\n#define CDPR_TABLE_NZ {}\n#define CDPR_TABLE_CABLES {}\n",
             g.n[0], g.n[1], g.n[2], table.cables);
  fmt::print(out, "static const double cdpr_table_min[3] = {{{:.17g}, {:.17g}, {:.17g}}};\n", g.origin.x(), g.origin.y(), g.origin.z());
  fmt::print(out, "static const double cdpr_table_spacing[3] = {{{:.17g}, {:.17g}, {:.17g}}};\n\n", g.spacing.x(),
             g.spacing.y(), g.spacing.z());
  out << "static const double cdpr_corrections[CDPR_TABLE_NZ][CDPR_TABLE_NY][CDPR_TABLE_NX][CDPR_TABLE_CABLES] = {\n";
  std::size_t n = 0;
  for (int z = 0; z < g.n[2]; ++z) {
    out << "  {\n";
    for (int y = 0; y < g.n[1]; ++y) {
      out << "    {";
      for (int x = 0; x < g.n[0]; ++x, ++n) {
        out << '{';
        for (int i = 0; i < table.cables; ++i) out << (i ? "," : "") << c_number(table.records[n].correction[i]);
        out << "},";
      }
      out << "},\n";
    }
    out << "  },\n";
  }
  out << "};\n\n#endif\n";
}

}  // namespace

void write_correction_table(const std::string& dir, const core::Robot& robot, const core::EvaluationOptions& options,
                            const CorrectionTable& table, const InterpolationStudy& study) {
  std::filesystem::create_directories(dir);
  write_csv(dir + "/corrections.csv", table);
  write_json(dir + "/table.json", with_build(header_json(robot, options, table, study)));
  write_c_header(dir + "/corrections.h", table);
}

}  // namespace cdpr::studies
