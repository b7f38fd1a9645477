// Data files of the simulated world: every shipped object set and material loads, with the
// thesis's object counts, and bad files are rejected with a message naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "sim/objects/object_spec.h"
#include "sim/objects/shell.h"
#include "sim/world/materials.h"

namespace grounded::sim {
namespace {

TEST(ObjectSets, ShipTheThesisSetsWithBothPoses) {
  // ch4: 5 containers + flipped; its 20 novel; ch5: 10 + flipped; 30 novel; ch6: 10 + flipped.
  const std::pair<const char*, int> sets[] = {{"ch4", 10}, {"ch4_novel", 20}, {"ch5", 20}, {"ch5_novel", 30}, {"ch6", 20}};
  const MaterialTable materials = MaterialTable::load_default();
  for (const auto& [name, count] : sets) {
    const auto objects = load_shipped_object_set(name);
    ASSERT_EQ(static_cast<int>(objects.size()), count) << name;
    int containers = 0;
    for (const auto& o : objects) {
      EXPECT_TRUE(materials.contains(o.spec.material)) << o.spec.name;
      EXPECT_EQ(o.label == Label::Container, o.spec.pose == Pose::Upright) << o.spec.name;
      containers += o.label == Label::Container;
      // Every inside must take the 4 cm block of chapters 4-5.
      const double inside = std::min(o.spec.top.minCoeff(), o.spec.bottom.minCoeff()) - 2 * o.spec.wall;
      EXPECT_GT(inside, 0.05) << o.spec.name;
    }
    EXPECT_EQ(containers, count / 2) << name;
  }
  const auto ch5 = load_shipped_object_set("ch5");
  EXPECT_EQ(find_object(ch5, "metal_trash_can/flipped").spec.material, "metal");
  EXPECT_NO_THROW(find_object(load_shipped_object_set("ch5_novel"), "mixing_bowl"));
  EXPECT_NO_THROW(find_object(load_shipped_object_set("ch5_novel"), "flower_pot"));
}

TEST(ObjectSets, BlocksOfChaptersFourToSix) {
  const auto blocks = load_shipped_blocks();
  for (const char* n : {"small_block", "tennis_ball", "rubber_ball", "mega_block", "foam_cube", "purple_block"})
    EXPECT_NO_THROW(find_block(blocks, n)) << n;
  EXPECT_EQ(find_block(blocks, "tennis_ball").shape, BlockShape::Sphere);
  EXPECT_NEAR(find_block(blocks, "tennis_ball").size.x(), 0.067, 1e-9);
}

TEST(Materials, AllSevenKindsWithSoundAndPairRules) {
  const MaterialTable t = MaterialTable::load_default();
  for (const char* n : {"plastic", "metal", "wicker", "styrofoam", "foam", "terracotta", "ceramic", "rubber"})
    ASSERT_TRUE(t.contains(n)) << n;
  // Metal rings long, wicker is muffled (decay rate per the data file).
  EXPECT_LT(t.get("metal").sound.damping * 10, t.get("wicker").sound.damping);
  const ContactSurface s = combine(t.get("rubber"), t.get("plastic"));
  EXPECT_NEAR(s.mu, std::sqrt(1.0 * 0.45), 1e-12);
  // The pair takes the smaller restitution (Gazebo's rule): here plastic's, below rubber's.
  ASSERT_LT(t.get("plastic").restitution, t.get("rubber").restitution);
  EXPECT_EQ(s.restitution, t.get("plastic").restitution);
  EXPECT_NEAR(s.kp, 1.0 / (1.0 / 2e5 + 1.0 / 2e6), 1e-6);
  EXPECT_THROW(t.get("unobtainium"), std::invalid_argument);
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = std::string(GROUNDED_BINARY_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(ObjectSets, BadFilesNameTheField) {
  const std::string head = "set: t\nposes: [upright]\nlabels: {upright: container}\nobjects:\n";
  const std::string good = "  - {name: b, shape: round, height: 0.2, top: 0.2, bottom: 0.2, wall: 0.01, base: 0.01, mass: 0.3, material: plastic, colour: [1, 0, 0]}\n";
  EXPECT_EQ(load_object_set(write_temp("sim_ok.yaml", head + good)).size(), 1u);
  auto message = [&](const std::string& body) {
    try {
      load_object_set(write_temp("sim_bad.yaml", head + body));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string m = good;
  EXPECT_NE(message(m.replace(m.find("height: 0.2"), 11, "height: -1")).find("'height'"), std::string::npos);
  m = good;
  EXPECT_NE(message(m.replace(m.find("round"), 5, "hexagon")).find("'shape'"), std::string::npos);
  m = good;
  EXPECT_NE(message(m.replace(m.find("wall: 0.01"), 10, "wall: 0.15")).find("'wall'"), std::string::npos);
  m = good;
  EXPECT_NE(message(m.replace(m.find("colour: [1, 0, 0]"), 17, "colour: [1, 0]")).find("'colour'"), std::string::npos);
}

// Every message starts with the file and the line of the object, and a misspelt field is an
// error (left alone, an optional one would silently keep its default).
TEST(ObjectSets, BadFilesNameTheLineAndTheField) {
  const std::string head = "set: t\nposes: [upright]\nlabels: {upright: container}\nobjects:\n";
  const std::string good = "  - {name: b, shape: round, height: 0.2, top: 0.2, bottom: 0.2, wall: 0.01, base: 0.01, mass: 0.3, material: plastic, colour: [1, 0, 0]}\n";
  const std::string path = write_temp("sim_bad_line.yaml", "");
  auto message = [&](const std::string& text) {
    std::ofstream(path) << text;
    try {
      load_object_set(path);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  auto with = [&](const std::string& from, const std::string& to) {
    std::string m = good;
    return head + good + m.replace(m.find(from), from.size(), to);
  };
  EXPECT_EQ(message(with("wall: 0.01", "wal: 0.01")),
            path + ":6: object 'b': unknown field 'wal' (the fields: name, shape, top, bottom, height, wall, base, "
                   "mass, material, colour, open_top, wall_segments)");
  EXPECT_EQ(message(with("base: 0.01, ", "")), path + ":6: object 'b': missing field 'base'");
  EXPECT_EQ(message(with("colour: [1, 0, 0]", "colour: [1, red, 0]")),
            path + ":6: object 'b': field 'colour' entry 1 is not a number");
  EXPECT_EQ(message(with("mass: 0.3", "mass: 0.3, wall_segments: many")),
            path + ":6: object 'b': field 'wall_segments' must be a whole number");
  EXPECT_EQ(message("sett: t\n" + head.substr(7) + good),
            path + ":1: object set: unknown field 'sett' (the fields: set, description, poses, labels, objects)");
  EXPECT_EQ(message(head + "  - [b, round]\n"), path + ":5: object 0: expected a mapping of the object's fields");
  EXPECT_EQ(message(head + good + "  - {name: [c]}\n"), path + ":6: object 1: field 'name' must be text");
  EXPECT_EQ(message("objects: [\n"), path + ":2: end of sequence flow not found");
}

TEST(ObjectSets, BadBlockAndMaterialFilesNameTheLineAndTheField) {
  const std::string blocks = write_temp("sim_bad_blocks.yaml",
                                        "set: blocks\nblocks:\n  - {name: cube, shape: box, size: 0.05, mass: 0.05, "
                                        "material: foam, color: [1, 0, 0]}\n");
  try {
    load_blocks(blocks);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), blocks + ":3: block 'cube': unknown field 'color' (the fields: name, shape, size, "
                                              "mass, material, colour)");
  }
  const std::string materials = write_temp("sim_bad_materials.yaml",
                                           "materials:\n  foam: {friction: 0.7, restitution: 0.1, density: 30, "
                                           "stiffness: 5.0e4, damping: 1.0e3,\n"
                                           "         sound: {f0_hz: 200, damping: 500, gain: 0.1, mode: 3}}\n");
  try {
    MaterialTable::load(materials);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), materials + ":3: material 'foam', sound: unknown field 'mode' (the fields: f0_hz, "
                                                 "damping, gain, modes)");
  }
}

TEST(Shell, RoundBucketIsBottomPlusOverlappingWalls) {
  ObjectSpec s;
  s.top = {0.30, 0.30};
  s.bottom = {0.24, 0.24};
  s.height = 0.25;
  s.wall = 0.008;
  s.base = 0.01;
  s.wall_segments = 16;
  const auto parts = build_shell(s);
  ASSERT_EQ(parts.size(), 2u + 16u);  // disc + inscribed square + 16 walls
  // Neighbouring walls overlap: width >= the chord of the widest ring.
  const double chord = 2 * (0.15 - 0.004) * std::tan(M_PI / 16);
  for (std::size_t i = 2; i < parts.size(); ++i) {
    EXPECT_GE(2 * parts[i].half_extents.y(), chord);
    // Walls start on the bottom plate: nothing of a wall below z = 0 (only the bottom meets the table).
    const Eigen::Vector3d c = parts[i].world_from_local.translation();
    EXPECT_GT(c.z() - parts[i].half_extents.z(), 0.0);
  }
  // Tapered walls lean outwards: the top of wall 0 (along +x) is further out than its bottom.
  const Eigen::Vector3d axis = parts[2].world_from_local.rotation().col(2);
  EXPECT_GT(axis.x(), 0.0);
  const Eigen::Isometry3d flip = rest_from_construction([&] { ObjectSpec f = s; f.pose = Pose::Flipped; return f; }());
  EXPECT_NEAR((flip * Eigen::Vector3d(0, 0, s.height)).z(), 0.0, 1e-12);  // the rim rests on the table
}

}  // namespace
}  // namespace grounded::sim
