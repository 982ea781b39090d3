#include "studies/output/records_csv.hpp"

#include <fmt/format.h>
#include <fmt/os.h>

#include <algorithm>
#include <stdexcept>


namespace cdpr::studies {

void write_records_csv(const std::string& path, const std::vector<PointRecord>& records,
                       const std::string& leading_name, const std::vector<double>& leading) {
  if (!leading_name.empty() && leading.size() != records.size()) {
    throw std::invalid_argument("write_records_csv: leading column size mismatch");
  }
  // A rigid platform's records add its orientation error; a point mass's keep the paper's columns.
  const bool rigid = std::any_of(records.begin(), records.end(), [](const PointRecord& r) { return r.rigid(); });
  auto out = fmt::output_file(path);
  if (!leading_name.empty()) out.print("{},", leading_name);
  out.print("x_des,y_des,z_des,x,y,z,error,set,t1,t2,t3,status,iterations,residual{}\n", rigid ? ",orientation_error" : "");
  for (std::size_t i = 0; i < records.size(); ++i) {
    const PointRecord& r = records[i];
    if (!leading_name.empty()) out.print("{:.9g},", leading[i]);
    out.print("{:.9g},{:.9g},{:.9g},{:.10g},{:.10g},{:.10g},{:.9g},{},{:.6g},{:.6g},{:.6g},{},{},{:.3g}",
              r.p_des.x(), r.p_des.y(), r.p_des.z(), r.p.x(), r.p.y(), r.p.z(), r.error,
              set_label(r), r.tensions[0], r.tensions[1], r.tensions[2], to_string(r.status),
              r.iterations, r.residual);
    if (rigid) out.print(",{:.9g}", r.orientation_error);
    out.print("\n");
  }
}

}  // namespace cdpr::studies
