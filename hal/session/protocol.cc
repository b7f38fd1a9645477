#include "hal/session/protocol.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "hal/session/behaviour_params.h"
#include "sim/world/materials.h"
#include "sim/world/yaml_fields.h"

namespace grounded::hal {
namespace {

const std::set<std::string> kBehaviours = {"grasp_block",  "position_above", "drop_block", "push",
                                           "reach_object", "grasp_object",   "lift_object", "move_right",
                                           "shake",        "flip",           "drop_object", "wave",
                                           "look"};
const std::set<std::string> kTopKeys = {"protocol", "description", "objects", "select", "blocks", "trials", "order",
                                        "drop_points", "grasp_assist", "grasp_retries", "replace_block",
                                        "look_first", "sequence", "record_trial", "colours", "zcam",
                                        "behaviour_params"};

// "FILE:LINE: field: reason" for a node of the file.
[[noreturn]] void fail(const std::string& file, const YAML::Node& at, const std::string& field,
                       const std::string& reason) {
  const int line = at.IsDefined() && at.Mark().line >= 0 ? at.Mark().line + 1 : 0;
  throw std::invalid_argument(file + ":" + std::to_string(line) + ": " + field + ": " + reason);
}

template <typename T>
T scalar(const std::string& file, const YAML::Node& n, const std::string& field, const char* what) {
  if (!n.IsScalar()) fail(file, n, field, std::string("expected ") + what);
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    fail(file, n, field, std::string("expected ") + what + ", got '" + n.Scalar() + "'");
  }
}

std::vector<std::string> string_list(const std::string& file, const YAML::Node& n, const std::string& field) {
  if (!n.IsSequence()) fail(file, n, field, "expected a list of names");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i)
    out.push_back(scalar<std::string>(file, n[i], field + "[" + std::to_string(i) + "]", "a name"));
  return out;
}

SensorKind sensor_kind(const std::string& file, const YAML::Node& n, const std::string& field) {
  const auto s = scalar<std::string>(file, n, field, "a sensor name");
  for (SensorKind k : {SensorKind::Rgbd, SensorKind::Camera, SensorKind::Audio, SensorKind::Proprio})
    if (s == sensor_kind_name(k)) return k;
  fail(file, n, field, "unknown sensor '" + s + "' (rgbd, camera, audio, proprio)");
}

Eigen::Vector3d point(const std::string& file, const YAML::Node& n, const std::string& field) {
  if (!n || !n.IsSequence() || n.size() != 3) fail(file, n, field, "expected [x, y, z] in metres");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    v[i] = scalar<double>(file, n[i], field + "[" + std::to_string(i) + "]", "a number");
    if (!std::isfinite(v[i])) fail(file, n[i], field + "[" + std::to_string(i) + "]", "must be finite");
  }
  return v;
}

CameraMount camera_mount(const std::string& file, const YAML::Node& n, const std::string& field) {
  if (!n.IsMap()) fail(file, n, field, "expected {eye: [x, y, z], look_at: [x, y, z]}");
  for (const auto& kv : n)
    if (kv.first.Scalar() != "eye" && kv.first.Scalar() != "look_at")
      fail(file, kv.first, field + "." + kv.first.Scalar(), "unknown key (eye, look_at)");
  if (!n["eye"]) fail(file, n, field + ".eye", "missing");
  if (!n["look_at"]) fail(file, n, field + ".look_at", "missing");
  CameraMount m{point(file, n["eye"], field + ".eye"), point(file, n["look_at"], field + ".look_at")};
  const Eigen::Vector3d d = m.look_at - m.eye;
  if (d.norm() < 0.05) fail(file, n["look_at"], field + ".look_at", "must be at least 5 cm from the eye");
  if (d.head<2>().norm() < 1e-3 * d.norm())
    fail(file, n["look_at"], field + ".look_at", "the camera must not look straight up or down (tilt it a little)");
  return m;
}

ProtocolStep step(const std::string& file, const YAML::Node& n, const std::string& field) {
  ProtocolStep st;
  YAML::Node name = n;
  if (n.IsMap()) {
    for (const auto& kv : n)
      if (kv.first.Scalar() != "behaviour" && kv.first.Scalar() != "record")
        fail(file, kv.first, field, "unknown key '" + kv.first.Scalar() + "' (behaviour, record)");
    if (!n["behaviour"]) fail(file, n, field, "missing 'behaviour'");
    name.reset(n["behaviour"]);  // a Node assignment would overwrite the node it refers to
    if (const auto r = n["record"]) {
      if (!r.IsSequence()) fail(file, r, field + ".record", "expected a list of sensors");
      for (std::size_t i = 0; i < r.size(); ++i)
        st.record.push_back(sensor_kind(file, r[i], field + ".record[" + std::to_string(i) + "]"));
    }
  }
  st.behaviour = scalar<std::string>(file, name, field, "a behaviour name");
  if (!kBehaviours.count(st.behaviour))
    fail(file, name, field, "unknown behaviour '" + st.behaviour + "' (" + sim::listed(kBehaviours) + ")");
  return st;
}

std::pair<int, int> bounds(const std::string& file, const YAML::Node& n, const std::string& field, int hi) {
  if (!n.IsSequence() || n.size() != 2) fail(file, n, field, "expected [min, max]");
  const int a = scalar<int>(file, n[0], field, "an integer"), b = scalar<int>(file, n[1], field, "an integer");
  if (a < 0 || b < 0 || a > hi || b > hi) fail(file, n, field, "bounds must lie in 0.." + std::to_string(hi));
  return {a, b};
}

ColourRange colour(const std::string& file, const YAML::Node& n, const std::string& field) {
  if (!n.IsMap()) fail(file, n, field, "expected {h: [min, max], s: [min, max], v: [min, max]}");
  ColourRange c;
  for (const auto& kv : n) {
    const std::string k = kv.first.Scalar();
    if (k == "h") std::tie(c.h_min, c.h_max) = bounds(file, kv.second, field + ".h", 179);
    else if (k == "s") std::tie(c.s_min, c.s_max) = bounds(file, kv.second, field + ".s", 255);
    else if (k == "v") std::tie(c.v_min, c.v_max) = bounds(file, kv.second, field + ".v", 255);
    else fail(file, kv.first, field, "unknown key '" + k + "' (h, s, v)");
  }
  if (c.s_min > c.s_max || c.v_min > c.v_max) fail(file, n, field, "min above max in s or v");
  return c;
}

// behaviour_params: {behaviour.field: number, ...}, each checked here, so that a misspelt field
// or a bad value names its line of the protocol file rather than failing the first trial.
std::vector<std::string> behaviour_assignments(const std::string& file, const YAML::Node& n) {
  if (!n.IsMap()) fail(file, n, "behaviour_params", "expected a mapping of behaviour.field: value (docs/hal.md)");
  std::vector<std::string> out;
  BehaviourParams scratch;
  for (const auto& kv : n) {
    const std::string field = "behaviour_params." + kv.first.Scalar();
    const std::string assignment = kv.first.Scalar() + "=" + scalar<std::string>(file, kv.second, field, "a number");
    try {
      set_behaviour_param(scratch, assignment);
    } catch (const std::invalid_argument& e) {
      const std::string why = e.what(), prefix = "behaviour_params: ";  // the graph param's prefix
      fail(file, kv.first, field, why.rfind(prefix, 0) == 0 ? why.substr(prefix.size()) : why);
    }
    out.push_back(assignment);
  }
  return out;
}

}  // namespace

bool names_a_file(const std::string& reference) {
  return reference.find('/') != std::string::npos || reference.find(".yaml") != std::string::npos;
}

const char* sensor_kind_name(SensorKind kind) {
  switch (kind) {
    case SensorKind::Rgbd: return "rgbd";
    case SensorKind::Camera: return "camera";
    case SensorKind::Audio: return "audio";
    case SensorKind::Proprio: return "proprio";
  }
  return "?";
}

bool ProtocolStep::records(SensorKind k) const { return std::find(record.begin(), record.end(), k) != record.end(); }

bool protocol_records(const Protocol& p, SensorKind kind) {
  if (kind == SensorKind::Rgbd && p.look_first) return true;
  if (std::find(p.record_trial.begin(), p.record_trial.end(), kind) != p.record_trial.end()) return true;
  return std::any_of(p.sequence.begin(), p.sequence.end(), [&](const ProtocolStep& s) { return s.records(kind); });
}

Protocol load_protocol(const std::string& path) {
  const YAML::Node root = sim::yaml_load_file(path, "protocol");
  if (!root.IsMap()) fail(path, root, "protocol", "expected a mapping");
  for (const auto& kv : root)
    if (!kTopKeys.count(kv.first.Scalar()))
      fail(path, kv.first, kv.first.Scalar(), "unknown key (the keys: " + sim::listed(kTopKeys) + ")");
  Protocol p;
  p.file = path;
  if (!root["protocol"]) fail(path, root, "protocol", "missing (the protocol's name)");
  p.name = scalar<std::string>(path, root["protocol"], "protocol", "a name");
  if (!root["objects"]) fail(path, root, "objects", "missing (an object set name or file)");
  p.object_set = scalar<std::string>(path, root["objects"], "objects", "an object set");
  if (names_a_file(p.object_set) && std::filesystem::path(p.object_set).is_relative())
    p.object_set = (std::filesystem::path(path).parent_path() / p.object_set).string();
  if (const auto n = root["select"]) p.objects = string_list(path, n, "select"), p.select_line = n.Mark().line + 1;
  if (const auto n = root["blocks"]) p.blocks = string_list(path, n, "blocks"), p.blocks_line = n.Mark().line + 1;
  if (p.blocks.empty()) fail(path, root["blocks"], "blocks", "needs at least one block");
  if (const auto n = root["trials"]) {
    p.trials = scalar<int>(path, n, "trials", "an integer");
    if (p.trials < 1) fail(path, n, "trials", "must be >= 1");
  }
  if (const auto n = root["order"]) {
    const auto s = scalar<std::string>(path, n, "order", "round_robin or object_by_object");
    if (s == "round_robin") p.order = TrialOrder::RoundRobin;
    else if (s == "object_by_object") p.order = TrialOrder::ObjectByObject;
    else fail(path, n, "order", "expected round_robin or object_by_object, got '" + s + "'");
  }
  if (const auto n = root["drop_points"]) {
    const YAML::Node kind = n.IsMap() ? n["kind"] : n;
    const auto s = scalar<std::string>(path, kind, "drop_points", "ch4, ch5 or ch6");
    if (s == "ch4") p.drop_points.kind = DropPointSpec::Kind::Ch4;
    else if (s == "ch5") p.drop_points.kind = DropPointSpec::Kind::Ch5;
    else if (s == "ch6") p.drop_points.kind = DropPointSpec::Kind::Ch6;
    else fail(path, kind, "drop_points", "expected ch4, ch5 or ch6, got '" + s + "'");
    const bool uniform = p.drop_points.kind != DropPointSpec::Kind::Ch5;
    if (n.IsMap())
      for (const auto& kv : n) {
        const std::string key = kv.first.Scalar();
        if (key != "kind" && key != "sd_per_width" && key != "width")
          fail(path, kv.first, "drop_points." + key, "unknown key (kind, sd_per_width for ch5, width for ch4 and ch6)");
        if (key == "sd_per_width" && uniform)
          fail(path, kv.first, "drop_points.sd_per_width", "only for kind ch5 (a Gaussian); " + s + " is a uniform square: width");
        if (key == "width" && !uniform)
          fail(path, kv.first, "drop_points.width", "only for kinds ch4 and ch6 (a uniform square); ch5 is a Gaussian: sd_per_width");
      }
    if (n.IsMap() && n["sd_per_width"]) {
      p.drop_points.sd_per_width = scalar<double>(path, n["sd_per_width"], "drop_points.sd_per_width", "a number");
      if (!(p.drop_points.sd_per_width >= 0) || !std::isfinite(p.drop_points.sd_per_width))
        fail(path, n["sd_per_width"], "drop_points.sd_per_width", "must be a finite number >= 0");
    }
    if (n.IsMap() && n["width"]) {
      p.drop_points.width_m = scalar<double>(path, n["width"], "drop_points.width", "a number (metres)");
      if (!(p.drop_points.width_m > 0) || !std::isfinite(p.drop_points.width_m) || p.drop_points.width_m > 2.0)
        fail(path, n["width"], "drop_points.width", "must be a side in metres, > 0 and at most 2");
    }
  }
  if (const auto n = root["grasp_assist"]) p.grasp_assist = scalar<bool>(path, n, "grasp_assist", "true or false");
  if (const auto n = root["grasp_retries"]) {
    p.grasp_retries = scalar<int>(path, n, "grasp_retries", "an integer");
    if (p.grasp_retries < 0) fail(path, n, "grasp_retries", "must be >= 0");
  }
  if (const auto n = root["replace_block"]) p.replace_block = scalar<bool>(path, n, "replace_block", "true or false");
  if (const auto n = root["look_first"])
    p.look_first = scalar<bool>(path, n, "look_first", "true or false"), p.look_first_line = n.Mark().line + 1;
  const auto seq = root["sequence"];
  if (!seq || !seq.IsSequence() || seq.size() == 0) fail(path, seq ? seq : root, "sequence", "expected a non-empty list of behaviours");
  for (std::size_t i = 0; i < seq.size(); ++i) {
    p.sequence.push_back(step(path, seq[i], "sequence[" + std::to_string(i) + "]"));
    p.sequence.back().line = seq[i].Mark().line + 1;
  }
  if (const auto r = root["record_trial"]) {
    p.record_trial_line = r.Mark().line + 1;
    if (!r.IsSequence()) fail(path, r, "record_trial", "expected a list of sensors");
    for (std::size_t i = 0; i < r.size(); ++i)
      p.record_trial.push_back(sensor_kind(path, r[i], "record_trial[" + std::to_string(i) + "]"));
    for (std::size_t i = 0; i < p.sequence.size(); ++i)
      if (!p.sequence[i].record.empty())
        fail(path, seq[i], "sequence[" + std::to_string(i) + "].record",
             "a protocol with record_trial records the whole trial; remove the step's record");
  }
  if (const auto n = root["colours"]) {
    if (!n.IsMap()) fail(path, n, "colours", "expected a mapping of feature: {h, s, v}");
    for (const auto& kv : n) p.colours[kv.first.Scalar()] = colour(path, kv.second, "colours." + kv.first.Scalar());
  }
  if (const auto n = root["zcam"]) p.zcam = camera_mount(path, n, "zcam"), p.zcam_line = n.Mark().line + 1;
  if (const auto n = root["behaviour_params"]) p.behaviour_params = behaviour_assignments(path, n);
  check_grasp_steps(p);
  return p;
}

std::string protocol_where(const Protocol& p, int line, const std::string& field) {
  return (p.file.empty() ? "protocol '" + p.name + "'" : p.file + (line > 0 ? ":" + std::to_string(line) : "")) + ": " +
         field + ": ";
}

void check_grasp_steps(const Protocol& p) {
  const auto& seq = p.sequence;
  auto is = [&](std::size_t i, const char* b) { return i < seq.size() && seq[i].behaviour == b; };
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const bool ok = is(i, "reach_object")   ? is(i + 1, "grasp_object") && is(i + 2, "lift_object")
                    : is(i, "grasp_object") ? i >= 1 && is(i - 1, "reach_object") && is(i + 1, "lift_object")
                    : is(i, "lift_object")  ? i >= 2 && is(i - 1, "grasp_object") && is(i - 2, "reach_object")
                                            : true;
    if (!ok) {
      throw std::invalid_argument(protocol_where(p, seq[i].line, "sequence[" + std::to_string(i) + "]") + seq[i].behaviour +
                                  ": the object grasp is reach_object, grasp_object, lift_object, together and in "
                                  "this order (grasp_object closes the hand where reach_object put it; lift_object "
                                  "tells whether it holds)");
    }
  }
}

Protocol load_shipped_protocol(const std::string& name) { return load_protocol(sim::sim_data_path("protocols/" + name + ".yaml")); }

namespace {
// The camera writes sRGB, which lifts dark channels and so lowers saturation (the teal table,
// linear saturation 0.8, images at about 0.5): colours are judged as the camera shows them.
double to_srgb(float c) {
  const double x = std::clamp(static_cast<double>(c), 0.0, 1.0);
  return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055;
}
}  // namespace

CameraHsv camera_hsv(float r, float g, float b, float light) {
  const double R = to_srgb(r * light), G = to_srgb(g * light), B = to_srgb(b * light);
  const double mx = std::max({R, G, B}), mn = std::min({R, G, B});
  double h = 0;  // degrees
  if (mx > mn) {
    if (mx == R) h = 60.0 * std::fmod((G - B) / (mx - mn) + 6.0, 6.0);
    else if (mx == G) h = 60.0 * ((B - R) / (mx - mn) + 2.0);
    else h = 60.0 * ((R - G) / (mx - mn) + 4.0);
  }
  auto byte = [](double x) { return std::clamp(static_cast<int>(std::lround(x * 255.0)), 0, 255); };
  return {static_cast<int>(std::lround(h / 2.0)) % 180, byte(mx > 0 ? (mx - mn) / mx : 0.0), byte(mx)};
}

bool contains(const ColourRange& range, const CameraHsv& c) {
  const bool hue = range.h_min <= range.h_max ? (c.h >= range.h_min && c.h <= range.h_max)
                                              : (c.h >= range.h_min || c.h <= range.h_max);  // wraps past 179
  return hue && c.s >= range.s_min && c.s <= range.s_max && c.v >= range.v_min && c.v <= range.v_max;
}

ColourRange colour_range_for(float r, float g, float b, double jitter) {
  const double R = to_srgb(r), G = to_srgb(g), B = to_srgb(b);
  const double mx = std::max({R, G, B}), mn = std::min({R, G, B});
  const double v = mx, s = mx > 0 ? (mx - mn) / mx : 0.0;
  ColourRange c;
  auto byte = [](double x) { return std::clamp(static_cast<int>(std::lround(x * 255.0)), 0, 255); };
  if (s < 0.2) {
    // A grey: hue is meaningless; keep a low saturation (rendered greys stay below 0.1 with the
    // camera's noise; the table, the wall and the robot's paint are above 0.4) and a band around
    // its brightness (Lambert shading darkens faces turned from the light, so it reaches well below).
    // The saturation reaches the most tinted the object's colour gets between trials: the same
    // +-jitter on each linear channel tints a dark grey far more than a light one, as sRGB lifts
    // dark channels (the car trash can, (0.10, 0.10, 0.12), reaches 0.30; with the band at 0.18
    // the tracker lost it in 2 of 10 trials, all five behaviours of each).
    const double lo = std::min({r, g, b}) - jitter, hi = std::max({r, g, b}) + jitter;
    const double tinted = hi > 0 ? 1.0 - to_srgb(static_cast<float>(lo)) / to_srgb(static_cast<float>(hi)) : 0.0;
    c.s_max = byte(std::max(0.18, tinted + 0.05));
    c.v_min = byte(std::max(0.0, v * 0.45 - 0.02));
    c.v_max = byte(std::min(1.0, v * 1.25 + 0.05));
    return c;
  }
  double h = 0;  // degrees
  if (mx == R) h = 60.0 * std::fmod((G - B) / (mx - mn) + 6.0, 6.0);
  else if (mx == G) h = 60.0 * ((B - R) / (mx - mn) + 2.0);
  else h = 60.0 * ((R - G) / (mx - mn) + 4.0);
  const int centre = static_cast<int>(std::lround(h / 2.0)) % 180;  // OpenCV hue 0..179
  c.h_min = (centre - 8 + 180) % 180;
  c.h_max = (centre + 8) % 180;
  c.s_min = byte(s * 0.55);
  c.v_min = byte(v * 0.30);
  return c;
}

ColourRange tracked_colour(const Protocol& protocol, const std::string& key, const Eigen::Vector3f& rgb,
                           double jitter) {
  const auto it = protocol.colours.find(key);
  return it != protocol.colours.end() ? it->second : colour_range_for(rgb[0], rgb[1], rgb[2], jitter);
}

double grasp_width(const sim::ObjectSpec& object) {
  const Eigen::Vector2d& upper = object.pose == sim::Pose::Upright ? object.top : object.bottom;
  return object.profile == sim::Profile::Round ? upper.x() : upper.y();
}

namespace {
// The width of the object's upper edge that the ch5 drop-point spread is proportional to: the
// rim upright, the former base flipped over.
double upper_width(const sim::ObjectSpec& s) { return s.pose == sim::Pose::Upright ? s.top.x() : s.bottom.x(); }
}  // namespace

DropPointDistribution drop_points(const DropPointSpec& d, const sim::ObjectSpec& s) {
  switch (d.kind) {
    case DropPointSpec::Kind::Ch4:
    case DropPointSpec::Kind::Ch6: {
      DropPointDistribution u = d.kind == DropPointSpec::Kind::Ch4 ? DropPointDistribution::ch4() : DropPointDistribution::ch6();
      if (d.width_m > 0) u.half_extent_m = d.width_m / 2;
      return u;
    }
    case DropPointSpec::Kind::Ch5: return DropPointDistribution::ch5(upper_width(s), d.sd_per_width);
  }
  return DropPointDistribution::ch5(upper_width(s), d.sd_per_width);
}

}  // namespace grounded::hal
