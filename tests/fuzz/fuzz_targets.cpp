#include "tests/fuzz/fuzz_targets.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/robot/caspr_import.hpp"
#include "core/robot/robot_file.hpp"
#include "engine/build_id.hpp"
#include "engine/checkpoint.hpp"
#include "engine/hash.hpp"
#include "engine/stage_cache.hpp"
#include "studies/plan/plan_file.hpp"
#include "studies/plan/plan_run.hpp"
#include "studies/text_input.hpp"
#include "tests/temp_dir.hpp"

namespace cdpr::fuzz {

namespace {

std::string text_of(const std::uint8_t* data, std::size_t size) { return std::string(reinterpret_cast<const char*>(data), size); }

// A property that must hold for every input: report it the way a sanitizer would.
void require(bool holds, const char* what) {
  if (holds) return;
  std::fprintf(stderr, "fuzz property violated: %s\n", what);
  std::abort();
}

// A file of this process for the readers that take a path (libFuzzer runs one input at a
// time), in one folder per process removed at exit with what the targets wrote into it.
std::string scratch_file(const char* name) {
  static const test::TempDir dir;
  return dir.file(name);
}

void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

void robot_file(const std::uint8_t* data, std::size_t size) {
  core::Robot robot;
  try {
    robot = core::parse_robot_json(text_of(data, size), "fuzz.json");
  } catch (const std::invalid_argument&) {
    return;
  }
  // A robot that was read is valid, and writes a file that reads back.
  try {
    core::validate(robot);
    const core::Robot again = core::parse_robot_json(core::robot_to_json(robot), "again.json");
    require(again.pulleys == robot.pulleys && again.winches == robot.winches, "robot file round trip");
  } catch (const std::invalid_argument&) {
    require(false, "a robot read from a file is refused when written back");
  }
}

void plan_file(const std::uint8_t* data, std::size_t size) {
  try {
    const studies::Plan plan = studies::parse_plan(text_of(data, size), "fuzz.toml");
    studies::StudyContext ctx;
    studies::validate_plan(ctx, plan);  // every limit checked before any run or allocation
  } catch (const std::invalid_argument&) {
  }
}

// First byte even: the bytes are the whole file. Odd: they follow a valid header of this
// build (so that the fuzzer reaches the blocks).
void checkpoint_file(const std::uint8_t* data, std::size_t size) {
  const engine::CheckpointShape shape{7, 1000, 100, sizeof(double)};
  std::string bytes;
  if (size > 0 && (data[0] & 1) != 0) {
    const std::string path = scratch_file("header.bin");
    { engine::Checkpoint fresh(path, shape, false); }
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    bytes += text_of(data + 1, size - 1);
  } else {
    bytes = text_of(data, size);
  }
  const std::string path = scratch_file("checkpoint.bin");
  write_file(path, bytes);
  try {
    const engine::Checkpoint resumed(path, shape, true);
    for (const auto& [chunk, records] : resumed.finished()) {
      require(chunk < 10 && records.size() == 100 * sizeof(double), "a resumed chunk has its shape");
    }
  } catch (const std::invalid_argument&) {
  }
}

void stage_file(const std::uint8_t* data, std::size_t size) {
  const std::string path = scratch_file("stages.json");
  write_file(path, text_of(data, size));
  try {
    const engine::StageCache stages(path, true);
    (void)stages.find("values_run_1", "key");
  } catch (const std::invalid_argument&) {
  }
}

// The text as one number, as "x,y,z" and as a list of four.
void numbers(const std::uint8_t* data, std::size_t size) {
  const std::string text = text_of(data, size);
  try {
    const double x = studies::parse_number(text, "--fuzz");
    require(!std::isnan(x) || text.find_first_of("nN") != std::string::npos, "a NaN from text without one");
  } catch (const std::invalid_argument&) {
  }
  try {
    (void)studies::parse_point(text, "--at");
  } catch (const std::invalid_argument&) {
  }
  try {
    require(studies::parse_numbers(text, 4, "--fuzz", "four numbers").size() == 4, "four numbers parsed");
  } catch (const std::invalid_argument&) {
  }
}

namespace {

// A valid pair for the CASPR target to hold fixed while it varies the other file.
constexpr const char* kCasprBodies = R"(<bodies_system><links><link_rigid num="1" name="fuzz">
<joint type="SPATIAL_EULER_XYZ" q_initial="0 0 1 0 0 0" q_min="-1 -1 0 -3 -3 -3" q_max="1 1 2 3 3 3"/>
<physical><mass>5</mass><com_location>0 0 0</com_location></physical><parent><num>0</num></parent>
</link_rigid></links></bodies_system>)";

std::string caspr_cable(const char* base, const char* platform) {
  return std::string("<cable_ideal name=\"c\" attachment_reference=\"joint\"><properties><force_min>1</force_min>"
                     "<force_max>100</force_max></properties><attachments><attachment><link>0</link><location>") +
         base + "</location></attachment><attachment><link>1</link><location>" + platform +
         "</location></attachment></attachments></cable_ideal>";
}

std::string caspr_cables() {
  return "<cables default_cable_set=\"s\"><cable_set id=\"s\">" + caspr_cable("-2 -2 3", "-0.1 -0.1 0") +
         caspr_cable("2 -2 3", "0.1 -0.1 0") + caspr_cable("2 2 3", "0.1 0.1 0") + caspr_cable("-2 2 3", "-0.1 0.1 0") +
         caspr_cable("-2 -2 0.5", "-0.1 -0.1 0") + caspr_cable("2 -2 0.5", "0.1 -0.1 0") +
         caspr_cable("2 2 0.5", "0.1 0.1 0") + caspr_cable("-2 2 0.5", "-0.1 0.1 0") + "</cable_set></cables>";
}

}  // namespace

// First byte even: the rest is the cables file beside a valid bodies file; odd: the bodies
// file beside valid cables. An imported robot is valid and its robot file reads back.
void caspr_file(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  const std::string text = text_of(data + 1, size - 1);
  const bool cables = (data[0] & 1) == 0;
  core::Robot robot;
  try {
    robot = cables ? core::import_caspr(kCasprBodies, "b.xml", text, "fuzz.xml", {})
                   : core::import_caspr(text, "fuzz.xml", caspr_cables(), "c.xml", {});
  } catch (const std::invalid_argument&) {
    return;
  }
  try {
    const core::Robot again = core::parse_robot_json(core::robot_to_json(robot), "again.json");
    require(again.pulleys == robot.pulleys && again.anchors == robot.anchors, "imported robot round trip");
  } catch (const std::invalid_argument&) {
    require(false, "an imported robot is refused when written back");
  }
}

const std::vector<Target>& targets() {
  static const std::vector<Target> all = {{"robot_file", robot_file}, {"plan_file", plan_file},
                                          {"checkpoint_file", checkpoint_file}, {"stage_file", stage_file},
                                          {"numbers", numbers}, {"caspr_file", caspr_file}};
  return all;
}

}  // namespace cdpr::fuzz
