// The trackers segment by colour alone (issue 6, the experimenter's knowledge of which colour the
// block, the object and the hand have), so every shipped protocol must give each tracked feature a
// colour range that nothing else in its trials falls into: not the other features of the same
// trial, not the robot's paint, the table or the lab behind it. Judged the way the camera shows
// colours (sRGB, hal::camera_hsv) under the lighting the renderer produces (ambient only up to
// both lights full on) and the experimenter's colour jitter (+-0.03 per channel, its corners),
// and each feature's own colour must stay in its range on its lit faces at every jitter.
// A pair that fails here is one the tracker would merge: e.g. a block the colour of the object it
// is dropped into moves "with" the object whatever happens.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "hal/session/protocol.h"
#include "sim/robot/robot.h"
#include "sim/world/experimenter.h"
#include "sim/world/world.h"

namespace grounded::hal {
namespace {

struct Surface {
  std::string name;
  Eigen::Vector3f rgb;
  bool jittered = false;  // the experimenter's colour jitter applies (objects and blocks)
};

// Light factors from faces lit by the ambient term alone to faces both lights hit (with the
// experimenter's lighting jitter).
constexpr float kLight[] = {0.3f, 0.45f, 0.6f, 0.8f, 1.0f, 1.15f, 1.3f};
// The faces a light falls on: the ones the tracker must see.
constexpr float kLitFaces[] = {0.8f, 1.0f, 1.15f};

std::vector<Eigen::Vector3f> jitter_corners(const Surface& s) {
  if (!s.jittered) return {s.rgb};
  const float d = static_cast<float>(sim::DomainRandomisation{}.colour_jitter);
  std::vector<Eigen::Vector3f> out;
  for (int k = 0; k < 8; ++k)
    out.push_back((s.rgb + Eigen::Vector3f(k & 1 ? d : -d, k & 2 ? d : -d, k & 4 ? d : -d)).cwiseMax(0.f).cwiseMin(1.f));
  return out;
}

// The first lighting and jitter at which `s` falls into `range`, or "" if none does.
std::string falls_into(const ColourRange& range, const Surface& s) {
  for (const Eigen::Vector3f& c : jitter_corners(s))
    for (float light : kLight) {
      const CameraHsv hsv = camera_hsv(c[0], c[1], c[2], light);
      if (contains(range, hsv))
        return s.name + " (HSV " + std::to_string(hsv.h) + "," + std::to_string(hsv.s) + "," + std::to_string(hsv.v) +
               " at light " + std::to_string(light) + ")";
    }
  return "";
}

// The robot's paint (links, torso, hand), the table and the lab behind it, as the world renders them.
std::vector<Surface> fixed_surfaces(std::vector<Surface>& hand) {
  sim::World world;
  std::vector<Surface> out;
  std::set<std::string> seen;
  auto add = [&](std::vector<Surface>& to, const std::string& name, const Eigen::Vector3f& rgb) {
    const std::string key = name + std::to_string(rgb[0]) + std::to_string(rgb[1]) + std::to_string(rgb[2]);
    if (seen.insert(key).second) to.push_back({name, rgb});
  };
  const sim::SceneView view = world.scene_view();
  for (const sim::Primitive& p : view.primitives) {
    if (p.body_id < 0) {
      add(out, "table or torso", p.rgb);
    } else if (world.body(p.body_id).hand_part) {
      add(hand, "the hand", p.rgb);
    } else {
      add(out, "robot " + world.body(p.body_id).name, p.rgb);
    }
  }
  add(out, "the lab background", view.background_rgb);
  return out;
}

// As a session with the default experimenter gives its trackers.
ColourRange range_of(const Protocol& p, const std::string& key, const Eigen::Vector3f& rgb) {
  return tracked_colour(p, key, rgb, sim::DomainRandomisation{}.colour_jitter);
}

class ShippedProtocol : public testing::TestWithParam<std::string> {};

TEST_P(ShippedProtocol, TracksEveryFeatureByAColourNothingElseInItsTrialsHas) {
  const Protocol p = load_shipped_protocol(GetParam());
  std::vector<Surface> hand;
  const std::vector<Surface> fixed = fixed_surfaces(hand);
  ASSERT_FALSE(hand.empty());
  const auto objects = sim::load_shipped_object_set(p.object_set);
  const auto all_blocks = sim::load_shipped_blocks();
  int pairs = 0;
  for (const sim::LabelledObject& lo : objects) {
    if (!p.objects.empty() && std::find(p.objects.begin(), p.objects.end(), lo.spec.name) == p.objects.end()) continue;
    const Surface object{lo.spec.name, lo.spec.rgb, true};
    for (const std::string& block_name : p.blocks) {
      const Surface block{block_name, sim::find_block(all_blocks, block_name).rgb, true};
      struct Feature {
        std::string name;
        ColourRange range;
        std::vector<Surface> own;
      };
      std::vector<Feature> features = {{"block " + block.name, range_of(p, "block", block.rgb), {block}},
                                       {"object " + object.name, range_of(p, lo.spec.base_name, object.rgb), {object}}};
      if (p.colours.count("hand")) features.push_back({"the hand", p.colours.at("hand"), hand});
      std::vector<Surface> everything = fixed;
      everything.push_back(object);
      everything.push_back(block);
      everything.insert(everything.end(), hand.begin(), hand.end());
      for (const Feature& f : features) {
        // Its own colour must be in its range on its lit faces, at every jitter of its colour
        // (else it is lost in the trials that draw it: the car trash can was, in 2 of 10).
        for (const Surface& own : f.own)
          for (const Eigen::Vector3f& c : jitter_corners(own))
            for (float light : kLitFaces) {
              const CameraHsv lit = camera_hsv(c[0], c[1], c[2], light);
              EXPECT_TRUE(contains(f.range, lit))
                  << GetParam() << ": " << f.name << " is not in its own range at colour " << c.transpose()
                  << ", light " << light << " (HSV " << lit.h << "," << lit.s << "," << lit.v << ")";
            }
        for (const Surface& s : everything) {
          bool own = false;
          for (const Surface& o : f.own) own = own || (o.name == s.name && o.rgb == s.rgb);
          if (own) continue;
          const std::string hit = falls_into(f.range, s);
          EXPECT_EQ(hit, "") << GetParam() << ": the range of " << f.name << " takes in " << hit;
        }
      }
      ++pairs;
    }
  }
  EXPECT_GT(pairs, 0);
}

// The protocols whose graphs track colours; the novel-object sets are only looked at, and their
// crops come from background subtraction (vision.ObjectCrop), not from colour.
INSTANTIATE_TEST_SUITE_P(Protocols, ShippedProtocol, testing::Values("ch4", "ch5", "ch6"),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace grounded::hal
