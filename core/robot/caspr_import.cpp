#include "core/robot/caspr_import.hpp"

#include <fmt/format.h>
#include <tinyxml2.h>

#include <algorithm>
#include <fmt/ranges.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace cdpr::core {

namespace {

using tinyxml2::XMLElement;

// One file: its name for messages, and the element being read.
struct XmlSource {
  std::string name;
  [[noreturn]] void fail(const XMLElement* at, const std::string& what) const {
    throw std::invalid_argument(fmt::format("{}:{}: <{}>: {}", name, at->GetLineNum(), at->Name(), what));
  }
  const XMLElement* child(const XMLElement* parent, const char* tag) const {
    const XMLElement* c = parent->FirstChildElement(tag);
    if (c == nullptr) fail(parent, fmt::format("missing <{}>", tag));
    return c;
  }
  std::vector<double> numbers(const XMLElement* at, const char* text, std::size_t count) const {
    std::istringstream in(text == nullptr ? "" : text);
    std::vector<double> out;
    for (double v; in >> v;) out.push_back(v);
    std::string rest;
    if (out.size() != count || (in.clear(), in >> rest, !rest.empty())) {
      fail(at, fmt::format("expected {} number{}, got \"{}\"", count, count == 1 ? "" : "s", text == nullptr ? "" : text));
    }
    for (double v : out) {
      if (!std::isfinite(v)) fail(at, fmt::format("a value is not finite: \"{}\"", text));
    }
    return out;
  }
  double number(const XMLElement* at) const { return numbers(at, at->GetText(), 1).front(); }
  Vec3 point(const XMLElement* at) const {
    const std::vector<double> v = numbers(at, at->GetText(), 3);
    return Vec3(v[0], v[1], v[2]);
  }
};

// Parses `text` into *doc; its root must be <root>.
void parse(const std::string& text, const std::string& name, const char* root, tinyxml2::XMLDocument* doc) {
  if (doc->Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw std::invalid_argument(fmt::format("{}:{}: malformed XML: {}", name, doc->ErrorLineNum(), doc->ErrorStr()));
  }
  if (doc->RootElement() == nullptr || std::string(doc->RootElement()->Name()) != root) {
    throw std::invalid_argument(fmt::format("{}: the root element must be <{}> (a CASPR {} file), got <{}>", name, root,
                                            root, doc->RootElement() ? doc->RootElement()->Name() : ""));
  }
}

// True for UTF-8 text: each lead byte followed by as many continuation bytes as it announces.
bool valid_utf8(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
    if (extra < 0) return false;
    if (extra > 0 && i + static_cast<std::size_t>(extra) >= text.size()) return false;  // cut short
    for (int k = 1; k <= extra; ++k) {
      if ((static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]) >> 6) != 0x2) return false;
    }
    i += static_cast<std::size_t>(extra) + 1;
  }
  return true;
}

// The one body of a single-body spatial model.
struct CasprBody {
  std::string name;
  double mass = 0.0;
  Vec3 com = Vec3::Zero();
  std::optional<Vec3> start, lower, upper;  ///< q_initial, q_min, q_max: their positions
};

std::optional<Vec3> joint_position(const XmlSource& src, const XMLElement* joint, const char* attribute) {
  const char* text = joint->Attribute(attribute);
  if (text == nullptr) return std::nullopt;
  const std::vector<double> q = src.numbers(joint, text, 6);
  return Vec3(q[0], q[1], q[2]);
}

CasprBody read_body(const std::string& xml, const std::string& name) {
  const XmlSource src{name};
  tinyxml2::XMLDocument doc;
  parse(xml, name, "bodies_system", &doc);
  const XMLElement* links = src.child(doc.RootElement(), "links");
  std::vector<const XMLElement*> bodies;
  for (const XMLElement* e = links->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    if (std::string(e->Name()) != "link_rigid") src.fail(e, "cdpr imports rigid links only (link_rigid)");
    bodies.push_back(e);
  }
  if (bodies.size() != 1) {
    src.fail(links, fmt::format("{} links: cdpr imports single-body models (one link_rigid), a multi-link model has no "
                                "equivalent in its platform model", bodies.size()));
  }
  const XMLElement* link = bodies.front();
  const XMLElement* joint = src.child(link, "joint");
  const std::string type = joint->Attribute("type") ? joint->Attribute("type") : "";
  if (type.rfind("SPATIAL", 0) != 0) {
    src.fail(joint, fmt::format("joint type \"{}\": cdpr imports spatial joints (SPATIAL_*), six degrees of freedom", type));
  }
  const XMLElement* physical = src.child(link, "physical");
  CasprBody body;
  body.name = link->Attribute("name") ? link->Attribute("name") : "";
  if (!valid_utf8(body.name)) src.fail(link, "the link's name is not UTF-8 text (found by fuzzing: a robot file is JSON)");
  body.mass = src.number(src.child(physical, "mass"));
  body.com = src.point(src.child(physical, "com_location"));
  body.start = joint_position(src, joint, "q_initial");
  body.lower = joint_position(src, joint, "q_min");
  body.upper = joint_position(src, joint, "q_max");
  if (const XMLElement* parent = link->FirstChildElement("parent")) {
    if (src.number(src.child(parent, "num")) != 0.0) src.fail(parent, "the body must hang from the base (parent 0)");
  }
  return body;
}

// One cable_ideal: its two attachments and bounds.
struct CasprCable {
  Vec3 base = Vec3::Zero(), platform = Vec3::Zero();
  double force_min = 0.0, force_max = 0.0;
};

CasprCable read_cable(const XmlSource& src, const XMLElement* cable, const Vec3& com) {
  const std::string reference = cable->Attribute("attachment_reference") ? cable->Attribute("attachment_reference") : "joint";
  if (reference != "joint" && reference != "com") {
    src.fail(cable, fmt::format("attachment_reference \"{}\": expected joint or com", reference));
  }
  for (const XMLElement* e = cable->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag != "properties" && tag != "attachments") {
      src.fail(e, "cdpr does not import this part of a cable (its pulleys come from --joint, --h, --rp and --axis)");
    }
  }
  CasprCable c;
  const XMLElement* properties = src.child(cable, "properties");
  c.force_min = src.number(src.child(properties, "force_min"));
  c.force_max = src.number(src.child(properties, "force_max"));
  int seen = 0;
  for (const XMLElement* a = src.child(src.child(cable, "attachments"), "attachment"); a != nullptr;
       a = a->NextSiblingElement("attachment")) {
    const double link = src.number(src.child(a, "link"));
    const Vec3 location = src.point(src.child(a, "location"));
    if (link != 0.0 && link != 1.0) src.fail(a, fmt::format("attachment to link {}: cdpr imports single-body models (links 0 and 1)", link));
    const int bit = link == 0.0 ? 1 : 2;
    if ((seen & bit) != 0) src.fail(a, fmt::format("a second attachment to link {}: a cable runs from one frame point to one platform point", link));
    seen |= bit;
    if (link == 0.0) c.base = location;
    else c.platform = reference == "com" ? Vec3(location + com) : location;
  }
  if (seen != 3) src.fail(cable, "each cable needs one attachment on link 0 (the frame) and one on link 1 (the platform)");
  return c;
}

const XMLElement* cable_set(const XmlSource& src, const XMLElement* root, const std::string& wanted) {
  const std::string id = !wanted.empty() ? wanted : (root->Attribute("default_cable_set") ? root->Attribute("default_cable_set") : "");
  std::vector<std::string> ids;
  for (const XMLElement* s = root->FirstChildElement("cable_set"); s != nullptr; s = s->NextSiblingElement("cable_set")) {
    const std::string sid = s->Attribute("id") ? s->Attribute("id") : "";
    if (sid == id) return s;
    ids.push_back(sid);
  }
  src.fail(root, fmt::format("no cable_set \"{}\"; the file has {}", id, fmt::join(ids, ", ")));
}

std::vector<CasprCable> read_cables(const std::string& xml, const std::string& name, const std::string& wanted, const Vec3& com) {
  const XmlSource src{name};
  tinyxml2::XMLDocument doc;
  parse(xml, name, "cables", &doc);
  std::vector<CasprCable> cables;
  const XMLElement* set = cable_set(src, doc.RootElement(), wanted);
  for (const XMLElement* e = set->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    if (std::string(e->Name()) != "cable_ideal") {
      src.fail(e, "cdpr models ideal cables (cable_ideal) with its own cable law; this cable type is not imported");
    }
    cables.push_back(read_cable(src, e, com));
  }
  if (cables.empty()) src.fail(set, "the cable set has no cable");
  return cables;
}

std::string vec_text(const Vec3& v) { return fmt::format("({:g}, {:g}, {:g})", v.x(), v.y(), v.z()); }

// The tension bounds: T_a the smallest force_max, t_min the largest force_min (every cable's
// bounds hold then).
void set_tension_bounds(const std::vector<CasprCable>& cables, const std::string& file, Robot* robot) {
  double lo = cables.front().force_min, hi = cables.front().force_max;
  for (const CasprCable& c : cables) lo = std::max(lo, c.force_min), hi = std::min(hi, c.force_max);
  robot->cable.max_tension = hi;
  robot->cable.min_tension = std::max(0.0, lo);
  robot->sources.emplace_back("cable.max_tension", file + ": the smallest force_max of the cables");
  robot->sources.emplace_back("cable.min_tension", file + ": the largest force_min of the cables");
}

// The height the robot starts at: q_initial's, else the middle of q_min and q_max, else the
// highest pulley (every pulley then counts as an upper one).
double start_height(const CasprBody& body, const Robot& robot) {
  if (body.start) return body.start->z();
  if (body.lower && body.upper) return 0.5 * (body.lower->z() + body.upper->z());
  double highest = robot.pulleys.front().z();
  for (const Vec3& a : robot.pulleys) highest = std::max(highest, a.z());
  return highest;
}

// Floor and ceiling: suspended (every pulley at or above the start pose) hangs below its
// lowest pulley, down to q_min's z; fully constrained spans its pulleys' heights within q_min
// and q_max.
void set_frame(const CasprBody& body, const std::string& file, Robot* robot) {
  double lowest = robot->pulleys.front().z(), highest = lowest;
  for (const Vec3& a : robot->pulleys) lowest = std::min(lowest, a.z()), highest = std::max(highest, a.z());
  const double start = start_height(body, *robot);
  const double floor = body.lower ? body.lower->z() : 0.0;
  if (lowest >= start) {
    robot->floor = std::min(floor, lowest - 1e-3);
    robot->sources.emplace_back("floor", body.lower ? file + ": q_min's z" : "0 m (the file gives no q_min)");
    return;
  }
  robot->floor = std::max(floor, lowest);
  robot->ceiling = body.upper ? std::min(body.upper->z(), highest) : highest;
  robot->sources.emplace_back("floor", "the larger of q_min's z and the lowest pulley (a fully constrained robot)");
  robot->sources.emplace_back("ceiling", "the smaller of q_max's z and the highest pulley (a fully constrained robot)");
}

void add_mounts(const std::vector<CasprCable>& cables, const CasprBody& body, const CasprImportOptions& o, Robot* robot) {
  for (const CasprCable& c : cables) robot->pulleys.push_back(c.base);
  const double start = start_height(body, *robot);
  robot->pulleys.clear();
  bool any_tilted = false;
  for (const CasprCable& c : cables) {
    const Vec3 axis = (o.lower_axis && c.base.z() < start) ? *o.lower_axis : o.axis;
    robot->pulleys.push_back(c.base);
    robot->winches.push_back(c.base - o.dead_length * axis);
    robot->pulley_axes.push_back(axis);
    any_tilted = any_tilted || axis != Vec3::UnitZ();
    robot->anchors.push_back(c.platform);
  }
  if (!any_tilted) robot->pulley_axes.clear();  // every axis +z: the default, written as such
}

}  // namespace

Robot import_caspr(const std::string& bodies_xml, const std::string& bodies_name, const std::string& cables_xml,
                   const std::string& cables_name, const CasprImportOptions& o) {
  const CasprBody body = read_body(bodies_xml, bodies_name);
  const std::vector<CasprCable> cables = read_cables(cables_xml, cables_name, o.cable_set, body.com);
  Robot robot;
  robot.name = body.name.empty() ? "caspr" : body.name;
  robot.platform_mass = body.mass;
  robot.center_of_mass = body.com;
  robot.cable.young_modulus = o.young_modulus;
  robot.cable.diameter = o.diameter;
  robot.cable.law_e2 = o.law_e2;
  robot.cable.law_e3 = o.law_e3;
  robot.pulley = o.pulley;
  add_mounts(cables, body, o, &robot);
  set_tension_bounds(cables, cables_name, &robot);
  set_frame(body, bodies_name, &robot);
  robot.sources.emplace_back("name, platform.mass, platform.center_of_mass", bodies_name + ": link_rigid, mass, com_location");
  robot.sources.emplace_back("pulleys, platform.anchors", cables_name + ": the link-0 and link-1 attachments");
  robot.sources.emplace_back("pulley", fmt::format("--joint {} --h {:g} --rp {:g} (CASPR has no pulleys)", to_string(o.pulley.joint),
                                                   o.pulley.lever_arm, o.pulley.radius));
  robot.sources.emplace_back("axes", fmt::format("--axis {}{} (CASPR has no pulleys)", vec_text(o.axis),
                                                 o.lower_axis ? ", --lower-axis " + vec_text(*o.lower_axis) : ""));
  robot.sources.emplace_back("winches", fmt::format("A_i - {:g} m along the axis (--dead-length)", o.dead_length));
  robot.sources.emplace_back("cable", fmt::format("--E {:g} Pa, --diameter {:g} m, law E2 {:g} Pa, E3 {:g} Pa (CASPR's cables are ideal)",
                                                  o.young_modulus, o.diameter, o.law_e2, o.law_e3));
  try {
    validate(robot);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("{} with {}: {}", bodies_name, cables_name, e.what()));
  }
  return robot;
}

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(fmt::format("cannot read CASPR file \"{}\"", path));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

Robot import_caspr_files(const std::string& bodies_path, const std::string& cables_path, const CasprImportOptions& options) {
  return import_caspr(read_text(bodies_path), bodies_path, read_text(cables_path), cables_path, options);
}

}  // namespace cdpr::core
