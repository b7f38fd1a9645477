// Objects and blocks of the thesis, described by data files (graphs/objects/*.yaml), never by code.
//
// An ObjectSpec is one physical object in one pose: the same bucket upright (a container) and
// flipped (a non-container) are two specs that share every dimension. The ground-truth label
// comes from the data file and is kept apart from what the simulation exposes to behaviours: read
// it only through ObjectSpec::label (evaluation and tests), never from a node's sensor stream.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <vector>

namespace grounded::sim {

enum class Pose { Upright, Flipped };
enum class Profile { Round, Rectangular };
enum class Label { Container, NonContainer };

struct ObjectSpec {
  std::string name;        // "red_bucket" upright, "red_bucket/flipped" flipped
  std::string base_name;   // "red_bucket" for both poses
  std::string set;         // "ch5", "ch5_novel", ...
  Profile profile = Profile::Round;
  Pose pose = Pose::Upright;
  // Outer sizes in metres. Round: x = diameter (y ignored). Rectangular: x and y side lengths.
  Eigen::Vector2d top{0.2, 0.2};     // at the rim
  Eigen::Vector2d bottom{0.2, 0.2};  // at the base; differs from top for a tapered object
  double height = 0.15;
  double wall = 0.008;    // wall thickness
  double base = 0.010;    // bottom thickness
  bool open_top = true;   // false adds a lid (a closed box is never a container)
  double mass = 0.3;      // kg
  std::string material = "plastic";
  Eigen::Vector3f rgb{0.5f, 0.5f, 0.5f};
  int wall_segments = 16; // round walls: number of boxes around the rim

  bool tapered() const { return (top - bottom).cwiseAbs().maxCoeff() > 1e-9; }
  double size_m() const { return std::max({top.maxCoeff(), bottom.maxCoeff(), height}); }
};

// Ground truth from the data file (evaluation and tests only).
struct LabelledObject {
  ObjectSpec spec;
  Label label = Label::Container;
};

enum class BlockShape { Box, Sphere };
struct BlockSpec {
  std::string name;
  BlockShape shape = BlockShape::Box;
  Eigen::Vector3d size{0.04, 0.04, 0.04};  // box: full side lengths; sphere: diameter in x
  double mass = 0.04;
  std::string material = "plastic";
  Eigen::Vector3f rgb{0.2f, 0.3f, 0.8f};
  double size_m() const { return size.maxCoeff(); }
};

// Loads an object set: every object once per pose in the file's `poses`, upright first.
// Throws std::invalid_argument naming the file, the object and the offending field.
std::vector<LabelledObject> load_object_set(const std::string& path);
// Shipped set by name ("ch4", "ch4_novel", "ch5", "ch5_novel", "ch6").
std::vector<LabelledObject> load_shipped_object_set(const std::string& set_name);
std::vector<BlockSpec> load_blocks(const std::string& path);
std::vector<BlockSpec> load_shipped_blocks();
// Finds by name; throws std::invalid_argument("no object 'x' in ...") when absent.
const LabelledObject& find_object(const std::vector<LabelledObject>& set, const std::string& name);
const BlockSpec& find_block(const std::vector<BlockSpec>& blocks, const std::string& name);

}  // namespace grounded::sim
