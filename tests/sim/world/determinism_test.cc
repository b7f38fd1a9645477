// Determinism (issue 5): two separate processes (this test binary re-executed with a filter)
// given the same seed end in bit-identical world states; a different seed changes the state.
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "sim/objects/object_spec.h"
#include "sim/robot/robot.h"
#include "sim/world/sensor_rig.h"
#include "sim/world/world.h"

extern char** environ;

namespace grounded::sim {
namespace {

void fnv(std::uint64_t& h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
}

// A short chapter-5-like episode: the arm moves over a bucket and closes its hand while a block
// drops in and rattles, with the sensors on for the last 0.15 s. Returns a hash of the world's
// state and of every stream: proprioception, contact events, audio, ZCam colour and depth, head
// images.
std::uint64_t episode(std::uint64_t seed) {
  WorldConfig c;
  c.seed = seed;
  World w(c);
  const ObjectSpec bucket = find_object(load_shipped_object_set("ch5"), "red_bucket").spec;
  const int obj = w.load_object(bucket, Placement{0.55, -0.1, 0.0});
  w.load_block(find_block(load_shipped_blocks(), "small_block"), Placement{0.56, -0.09, 0.4, 0.27});
  Vector7d q = WamModel::ready_pose();
  q[0] += 0.3;
  w.robot().arm(0).set_joint_targets(q);
  w.robot().arm(0).hand().close();
  w.step_for(0.6);
  w.set_velocity(obj, Eigen::Vector3d(0.0, 0.3, 0.0), Eigen::Vector3d(0, 0, 2.0));
  w.step_for(0.25);
  SensorRig rig(w, SensorRigConfig{.seed = seed});
  rig.run_for(0.15);
  std::uint64_t h = w.state_hash();
  for (const auto& s : w.robot().drain_proprioception())
    for (std::size_t a = 0; a < s.q.size(); ++a) {
      fnv(h, s.q[a].data(), 7 * sizeof(double));
      fnv(h, s.tau[a].data(), 7 * sizeof(double));
    }
  std::vector<ContactEvent> events = w.drain_contact_events();
  for (const ContactEvent& e : rig.drain_contact_events()) events.push_back(e);
  const std::vector<std::int16_t> audio = rig.drain_audio();
  EXPECT_GT(audio.size(), 6000u);  // 0.15 s at 44.1 kHz, less the two-step lag
  fnv(h, audio.data(), audio.size() * sizeof(std::int16_t));
  for (const ContactEvent& e : events) {
    fnv(h, &e.time_s, sizeof e.time_s);
    fnv(h, &e.normal_impulse, sizeof e.normal_impulse);
    fnv(h, &e.sliding_speed, sizeof e.sliding_speed);
  }
  int frames = 0;
  for (const auto& f : rig.drain_rgbd()) {
    fnv(h, f.frame.colour.data, f.frame.colour.total() * f.frame.colour.elemSize());
    fnv(h, f.frame.depth.data, f.frame.depth.total() * f.frame.depth.elemSize());
    ++frames;
  }
  for (const auto& f : rig.drain_head_images()) fnv(h, f.image.data, f.image.total() * f.image.elemSize());
  EXPECT_EQ(frames, 4);  // 0.85, 0.90, 0.95, 1.00 s
  return h;
}

std::string child_hash(std::uint64_t seed, const std::string& out) {
  std::remove(out.c_str());
  const std::string filter = "--gtest_filter=Determinism.ChildWritesHash";
  const std::string env_seed = "GROUNDED_SIM_CHILD_SEED=" + std::to_string(seed);
  const std::string env_out = "GROUNDED_SIM_CHILD_OUT=" + out;
  std::vector<std::string> env_strings{env_seed, env_out};
  for (char** e = environ; *e; ++e) env_strings.emplace_back(*e);
  std::vector<char*> envp;
  for (auto& s : env_strings) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::string self = "/proc/self/exe";
  std::vector<char*> argv{self.data(), const_cast<char*>(filter.c_str()), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, "/proc/self/exe", nullptr, nullptr, argv.data(), envp.data()) != 0) return "spawn failed";
  int status = 0;
  waitpid(pid, &status, 0);
  std::ifstream in(out);
  std::string h;
  in >> h;
  return h;
}

TEST(Determinism, ChildWritesHash) {
  const char* seed = std::getenv("GROUNDED_SIM_CHILD_SEED");
  const char* out = std::getenv("GROUNDED_SIM_CHILD_OUT");
  if (!seed || !out) GTEST_SKIP() << "run by Determinism.SeparateProcessesSameSeedSameState";
  std::ofstream(out) << episode(std::stoull(seed));
}

TEST(Determinism, SeparateProcessesSameSeedSameState) {
  const std::string dir = GROUNDED_BINARY_DIR;
  const std::string a = child_hash(42, dir + "/sim_det_a.txt");
  const std::string b = child_hash(42, dir + "/sim_det_b.txt");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, std::to_string(episode(42)));  // and this process agrees
}

TEST(Determinism, ReseedingReproducesInOneProcessAndSeedMatters) {
  const std::uint64_t x = episode(5), y = episode(5);
  EXPECT_EQ(x, y);
  EXPECT_NE(episode(5), episode(6));
}

}  // namespace
}  // namespace grounded::sim
