#include "sim/objects/object_spec.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <stdexcept>

#include "sim/world/materials.h"
#include "sim/world/yaml_fields.h"

namespace grounded::sim {
namespace {

YAML::Node load_yaml(const std::string& path, const char* kind) {
  const YAML::Node root = yaml_load_file(path, kind);
  if (!root.IsMap()) throw std::invalid_argument(path + ": expected a mapping (the " + std::string(kind) + " file's keys)");
  return root;
}

// A size: one number (diameter / cube side) or a list of `dims` numbers.
Eigen::Vector3d sizes(const YAML::Node& n, const std::string& where, const char* key, int dims) {
  if (!n[key]) throw std::invalid_argument(where + ": missing field '" + key + "'");
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  const YAML::Node& v = n[key];
  try {
    if (v.IsScalar()) {
      out.setConstant(v.as<double>());
    } else if (v.IsSequence() && static_cast<int>(v.size()) == dims) {
      for (int i = 0; i < dims; ++i) out[i] = v[i].as<double>();
      for (int i = dims; i < 3; ++i) out[i] = out[dims - 1];
    } else {
      throw std::invalid_argument(where + ": field '" + key + "' must be a number or a list of " +
                                  std::to_string(dims));
    }
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(where + ": field '" + key + "' is not numeric");
  }
  for (int i = 0; i < dims; ++i)
    if (!std::isfinite(out[i]) || out[i] <= 0)
      throw std::invalid_argument(where + ": field '" + key + "' entry " + std::to_string(i) + " must be positive");
  return out;
}

Eigen::Vector3f colour(const YAML::Node& n, const std::string& where) {
  if (!n["colour"] || !n["colour"].IsSequence() || n["colour"].size() != 3)
    throw std::invalid_argument(where + ": field 'colour' must be [r, g, b]");
  Eigen::Vector3f c;
  for (int i = 0; i < 3; ++i) {
    try {
      c[i] = n["colour"][i].as<float>();
    } catch (const YAML::Exception&) {
      throw std::invalid_argument(where + ": field 'colour' entry " + std::to_string(i) + " is not a number");
    }
    if (!(c[i] >= 0 && c[i] <= 1))
      throw std::invalid_argument(where + ": field 'colour' entry " + std::to_string(i) + " must be in 0..1");
  }
  return c;
}

// An entry of the file's list of `kind`s (row 0, 1, ...): checks that it is a mapping of known
// fields with a name, sets `name`, and returns the prefix of every later message about it,
// "FILE:LINE: kind 'name'".
std::string entry(const YAML::Node& n, const std::string& path, const std::string& kind, int row,
                  std::initializer_list<const char*> fields, std::string& name) {
  const std::string where = yaml_where(path, n, kind + " " + std::to_string(row));
  if (!n.IsMap()) throw std::invalid_argument(where + ": expected a mapping of the " + kind + "'s fields");
  name = yaml_text(n, where, "name");
  const std::string what = kind + " '" + name + "'";
  yaml_known_keys(n, path, what, fields);
  return yaml_where(path, n, what);
}

Label parse_label(const std::string& s, const std::string& where) {
  if (s == "container") return Label::Container;
  if (s == "non-container") return Label::NonContainer;
  throw std::invalid_argument(where + ": label must be 'container' or 'non-container', got '" + s + "'");
}

}  // namespace

std::vector<LabelledObject> load_object_set(const std::string& path) {
  const YAML::Node root = load_yaml(path, "object set");
  yaml_known_keys(root, path, "object set", {"set", "description", "poses", "labels", "objects"});
  const std::string set = yaml_text(root, path, "set");
  if (!root["objects"] || !root["objects"].IsSequence())
    throw std::invalid_argument(path + ": missing list 'objects'");
  std::vector<std::string> poses{"upright"};
  if (root["poses"])
    poses = yaml_as<std::vector<std::string>>(root, yaml_where(path, root["poses"], "poses"), "poses",
                                              "a list of poses (upright, flipped)");
  if (!root["labels"] || !root["labels"].IsMap())
    throw std::invalid_argument(path + ": missing map 'labels' (pose -> label)");
  const std::string labels_at = yaml_where(path, root["labels"], "labels");

  // Each object is read (and checked) once, then listed in every pose.
  std::vector<ObjectSpec> specs;
  int row = 0;
  for (const YAML::Node& n : root["objects"]) {
    ObjectSpec s;
    const std::string w = entry(n, path, "object", row++,
                                {"name", "shape", "top", "bottom", "height", "wall", "base", "mass", "material",
                                 "colour", "open_top", "wall_segments"},
                                s.base_name);
    s.set = set;
    const std::string shape = yaml_text(n, w, "shape");
    if (shape == "round") s.profile = Profile::Round;
    else if (shape == "rectangular") s.profile = Profile::Rectangular;
    else throw std::invalid_argument(w + ": field 'shape' must be 'round' or 'rectangular', got '" + shape + "'");
    const int dims = s.profile == Profile::Round ? 1 : 2;
    s.top = sizes(n, w, "top", dims).head<2>();
    s.bottom = sizes(n, w, "bottom", dims).head<2>();
    s.height = yaml_positive(n, w, "height");
    s.wall = yaml_positive(n, w, "wall");
    s.base = yaml_positive(n, w, "base");
    s.mass = yaml_positive(n, w, "mass");
    s.material = yaml_text(n, w, "material");
    s.rgb = colour(n, w);
    if (n["open_top"]) s.open_top = yaml_as<bool>(n, w, "open_top", "true or false");
    if (n["wall_segments"]) s.wall_segments = yaml_as<int>(n, w, "wall_segments", "a whole number");
    if (s.wall_segments < 6) throw std::invalid_argument(w + ": field 'wall_segments' must be >= 6");
    const double min_side = std::min(s.top.minCoeff(), s.bottom.minCoeff());
    if (2 * s.wall >= min_side) throw std::invalid_argument(w + ": field 'wall' leaves no inside");
    if (s.base >= s.height) throw std::invalid_argument(w + ": field 'base' must be less than 'height'");
    specs.push_back(s);
  }

  std::vector<LabelledObject> out;
  for (const std::string& pose : poses) {
    if (pose != "upright" && pose != "flipped")
      throw std::invalid_argument(yaml_where(path, root["poses"], "poses") + ": pose must be 'upright' or 'flipped', got '" +
                                  pose + "'");
    if (!root["labels"][pose]) throw std::invalid_argument(labels_at + ": no label for pose '" + pose + "'");
    const Label label = parse_label(yaml_text(root["labels"], labels_at, pose.c_str()), labels_at);
    for (ObjectSpec s : specs) {
      s.name = pose == "upright" ? s.base_name : s.base_name + "/" + pose;
      s.pose = pose == "upright" ? Pose::Upright : Pose::Flipped;
      out.push_back({s, label});
    }
  }
  return out;
}

std::vector<LabelledObject> load_shipped_object_set(const std::string& set_name) {
  return load_object_set(sim_data_path("objects/" + set_name + ".yaml"));
}

std::vector<BlockSpec> load_blocks(const std::string& path) {
  const YAML::Node root = load_yaml(path, "block");
  yaml_known_keys(root, path, "block set", {"set", "description", "blocks"});
  if (!root["blocks"] || !root["blocks"].IsSequence())
    throw std::invalid_argument(path + ": missing list 'blocks'");
  std::vector<BlockSpec> out;
  int row = 0;
  for (const YAML::Node& n : root["blocks"]) {
    BlockSpec b;
    const std::string w = entry(n, path, "block", row++, {"name", "shape", "size", "mass", "material", "colour"}, b.name);
    const std::string shape = yaml_text(n, w, "shape");
    if (shape == "box") {
      b.shape = BlockShape::Box;
      b.size = sizes(n, w, "size", 3);
    } else if (shape == "sphere") {
      b.shape = BlockShape::Sphere;
      b.size = sizes(n, w, "size", 1);
    } else {
      throw std::invalid_argument(w + ": field 'shape' must be 'box' or 'sphere', got '" + shape + "'");
    }
    b.mass = yaml_positive(n, w, "mass");
    b.material = yaml_text(n, w, "material");
    b.rgb = colour(n, w);
    out.push_back(b);
  }
  return out;
}

std::vector<BlockSpec> load_shipped_blocks() { return load_blocks(sim_data_path("objects/blocks.yaml")); }

const LabelledObject& find_object(const std::vector<LabelledObject>& set, const std::string& name) {
  for (const auto& o : set)
    if (o.spec.name == name) return o;
  throw std::invalid_argument("no object '" + name + "' in the object set");
}

const BlockSpec& find_block(const std::vector<BlockSpec>& blocks, const std::string& name) {
  for (const auto& b : blocks)
    if (b.name == name) return b;
  throw std::invalid_argument("no block '" + name + "' in the block set");
}

}  // namespace grounded::sim
