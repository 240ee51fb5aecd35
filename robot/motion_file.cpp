#include "robot/motion_file.hpp"
#include "common/angles.hpp"
#include "common/input_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "common/error.hpp"
#include "common/yaml_reader.hpp"

namespace spotkick::robot {

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kMaxKeyMs = 60000.0;
// Angles are written with 3 decimals; a key solved exactly at a limit may round past it.
constexpr double kLimitSlackDeg = 1e-3;

// Fixed-point text of X with DECIMALS digits; never "-0.000".
std::string fixed(double x, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  std::string s = buf;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

MotionKind parse_kind(const YamlValue& v) {
  const std::string s = v.as_string();
  if (s == "stand") return MotionKind::stand;
  if (s == "walk") return MotionKind::walk;
  if (s == "kick") return MotionKind::kick;
  if (s == "dive") return MotionKind::dive;
  if (s == "get_up") return MotionKind::get_up;
  v.fail("unknown motion kind " + v.text() + " (stand, walk, kick, dive, get_up)");
}

Interpolation parse_interpolation(const YamlValue& v) {
  const std::string s = v.as_string();
  if (s == "linear") return Interpolation::linear;
  if (s == "smooth") return Interpolation::smooth;
  v.fail("unknown interpolation " + v.text() + " (linear, smooth)");
}

// Reads one key and checks every angle against its joint's limits.
Keyframe parse_key(const YamlValue& item, bool first, const Motion& m, const RobotModel& model) {
  YamlMap k = item.as_map();
  Keyframe key;
  const YamlValue d = k.at("duration_ms");
  const double ms = d.as_double();
  if (first && ms != 0.0) d.fail("the first key's duration must be 0 ms, got " + d.text());
  if (!first && !(ms > 0.0 && ms <= kMaxKeyMs))
    d.fail("duration " + d.text() + " ms must be in (0, 60000]");
  key.duration_s = ms / 1000.0;
  const YamlValue a = k.at("angles_deg");
  const std::vector<YamlValue> angles = a.as_list();
  if (angles.size() != m.joints.size())
    a.fail("expected " + std::to_string(m.joints.size()) + " angles (one per joint), got " +
           std::to_string(angles.size()));
  for (size_t i = 0; i < angles.size(); ++i) {
    const double deg = angles[i].as_double();
    const Joint& j = model.joints()[m.joints[i]];
    const double lo = j.lower_rad / kDeg, hi = j.upper_rad / kDeg;
    if (deg < lo - kLimitSlackDeg || deg > hi + kLimitSlackDeg)
      angles[i].fail(j.name + " = " + angles[i].text() + " deg outside its limits [" +
                     fixed(lo, 3) + ", " + fixed(hi, 3) + "] deg");
    key.angles_rad.push_back(std::clamp(deg * kDeg, j.lower_rad, j.upper_rad));
  }
  key.swing = k.get_bool("swing", false);
  if (key.swing && m.kind != MotionKind::kick) k.fail("'swing' keys exist only in kicks");
  k.finish();
  return key;
}

}  // namespace

const char* to_string(MotionKind k) {
  switch (k) {
    case MotionKind::stand:
      return "stand";
    case MotionKind::walk:
      return "walk";
    case MotionKind::kick:
      return "kick";
    case MotionKind::dive:
      return "dive";
    case MotionKind::get_up:
      return "get_up";
  }
  return "?";
}

const char* to_string(Interpolation i) { return i == Interpolation::linear ? "linear" : "smooth"; }

double Motion::duration_s(double swing_stretch) const {
  double t = 0.0;
  for (const Keyframe& k : keys) t += k.swing ? k.duration_s * swing_stretch : k.duration_s;
  return t;
}

void Motion::sample(double t, double swing_stretch, JointAngles& q) const {
  SPOTKICK_ASSERT(!keys.empty());
  const Keyframe* from = &keys.front();
  double start = 0.0;
  for (size_t i = 1; i < keys.size(); ++i) {
    const Keyframe& to = keys[i];
    const double d = to.swing ? to.duration_s * swing_stretch : to.duration_s;
    if (t < start + d) {
      double s = (t - start) / d;
      s = std::clamp(s, 0.0, 1.0);
      if (interpolation == Interpolation::smooth) s = cosine_ease(s);
      for (size_t j = 0; j < joints.size(); ++j)
        q[joints[j]] = from->angles_rad[j] + s * (to.angles_rad[j] - from->angles_rad[j]);
      return;
    }
    start += d;
    from = &to;
  }
  for (size_t j = 0; j < joints.size(); ++j) q[joints[j]] = keys.back().angles_rad[j];
}

namespace {

// Reads and checks the motion in DOC.
Motion from_document(const YamlDocument& doc, const RobotModel& model) {
  YamlMap top = doc.root_map();
  Motion m;
  m.name = top.get_string("name");
  m.kind = parse_kind(top.at("kind"));
  m.interpolation = parse_interpolation(top.at("interpolation"));
  m.pelvis_height_m = top.get_required_double("pelvis_height_m", 0.05, 1.0);
  const YamlValue joints = top.at("joints");
  std::set<std::string> seen;
  for (const YamlValue& j : joints.as_list()) {
    const std::string name = j.as_string();
    const int index = model.joint_index(name);
    if (index < 0) j.fail("unknown joint " + j.text() + " (not in " + model.name() + ")");
    if (!seen.insert(name).second) j.fail("joint " + j.text() + " listed twice");
    m.joint_names.push_back(name);
    m.joints.push_back(index);
  }
  if (m.joints.empty()) joints.fail("a motion needs at least one joint");
  const YamlValue keys = top.at("keys");
  const std::vector<YamlValue> items = keys.as_list();
  if (items.empty()) keys.fail("a motion needs at least one key");
  for (size_t i = 0; i < items.size(); ++i) m.keys.push_back(parse_key(items[i], i == 0, m, model));
  if (m.kind == MotionKind::walk) {
    YamlMap s = top.at("step").as_map();
    const YamlValue period = s.at("period_ms");
    m.step.period_s = period.as_double() / 1000.0;
    if (!(m.step.period_s > 0.0 && m.step.period_s <= 10.0))
      period.fail("step period " + period.text() + " ms must be in (0, 10000]");
    m.step.dx_m = s.get_required_double("dx_m", -0.5, 0.5);
    m.step.dy_m = s.get_required_double("dy_m", -0.5, 0.5);
    m.step.dyaw_rad = s.get_required_double("dyaw_deg", -90.0, 90.0) * kDeg;
    s.finish();
  }
  top.finish();
  return m;
}

}  // namespace

Motion parse_motion(const std::string& text, const std::string& file_name,
                    const RobotModel& model) {
  return from_document(YamlDocument::parse(text, file_name), model);
}

Motion load_motion(const std::string& path, const RobotModel& model) {
  Motion m = from_document(YamlDocument::load(path), model);
  if (m.name != file_stem(path))
    throw_input_error(
        path, 0, "name",
        "motion '" + m.name + "' must live in " + m.name + ".yaml (one motion per file)");
  return m;
}

std::string format_motion(const Motion& m, const std::string& header) {
  std::string out;
  size_t from = 0;
  while (from < header.size()) {
    const size_t nl = header.find('\n', from);
    const std::string line = header.substr(from, nl == std::string::npos ? nl : nl - from);
    out += line.empty() ? "#\n" : "# " + line + "\n";
    if (nl == std::string::npos) break;
    from = nl + 1;
  }
  out += "name: " + m.name + "\n";
  out += std::string("kind: ") + to_string(m.kind) + "\n";
  out += std::string("interpolation: ") + to_string(m.interpolation) + "\n";
  out += "pelvis_height_m: " + fixed(m.pelvis_height_m, 4) + "\n";
  if (m.kind == MotionKind::walk)
    out += "step: {period_ms: " + fixed(m.step.period_s * 1000.0, 1) +
           ", dx_m: " + fixed(m.step.dx_m, 4) + ", dy_m: " + fixed(m.step.dy_m, 4) +
           ", dyaw_deg: " + fixed(m.step.dyaw_rad / kDeg, 3) + "}\n";
  out += "joints: [";
  for (size_t j = 0; j < m.joint_names.size(); ++j) out += (j ? ", " : "") + m.joint_names[j];
  out += "]\nkeys:\n";
  for (const Keyframe& k : m.keys) {
    out += "  - {duration_ms: " + fixed(k.duration_s * 1000.0, 1) + ", angles_deg: [";
    for (size_t j = 0; j < k.angles_rad.size(); ++j)
      out += (j ? ", " : "") + fixed(k.angles_rad[j] / kDeg, 3);
    out += "]";
    if (k.swing) out += ", swing: true";
    out += "}\n";
  }
  return out;
}

}  // namespace spotkick::robot
