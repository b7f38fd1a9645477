// hal::Session on the wam bindings (issue 8): one chapter-5 trial of one object run end to end on
// `wam:emulated` (behaviours -> HAL wam -> WAM driver -> CAN frames on the virtual bus -> puck
// emulator -> the ODE world's arm, cameras and microphone from the world's sensor rig) and on
// `sim`, compared interaction by interaction; every torque frame the host sent over the whole
// session within the limits. Also: one clock for the driver and the rig, a protocol recording a
// sensor the binding lacks refused naming the step and the sensor, a robot without a world set up
// by its operator (or refused, "not supported yet"), and errors for unknown bindings.
//
// Stated tolerances (the two bindings move the same arm with different controllers: the sim's
// velocity servo, the WAM's 500 Hz joint PD through the bus, so contacts differ in detail):
//   - the same interactions in the same order; each one's duration within one driver cycle
//     (2 ms) of sim's, its RGB-D frames within one frame, its audio within 1 % of its span;
//   - while the hand holds the object (drop block .. flip): at the end of each behaviour the
//     same block outcome (inside / outside / off the table) as on sim (after the flip: tipped
//     out) and the object within kHeldObjectTolerance of sim's; the object at the end of the flip
//     is the trial's last pose compared. Both reach in the posture family reach_object asks for;
//     before it did, the IK's own choice of family differed between the bindings and the flip's
//     outcome with it (docs/hal.md);
//   - drop object is run and recorded but not compared: where a released object falls and rolls
//     is a matter of contact detail;
//   - no torque frame beyond a puck or joint limit over the whole session; no driver fault.
// The seed is one whose drop lands the block inside on sim, so that "still inside" is tested.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hal/session/protocol.h"
#include "hal/session/session.h"
#include "hal/wam/emulated_wam_robot.h"
#include "hal/wam/socket_can_bus.h"
#include "tests/hal/wam/rig.h"

namespace grounded::hal {
namespace {

constexpr std::uint64_t kSeed = 3;
constexpr std::int64_t kDurationTolerance = 2'000'000;  // ns: one driver cycle
// m. Measured: 0.2 cm after grasp object and move right, 3.5 cm after the shake and 3.4 cm after
// the flip (the held bucket
// slides in the hand while it swings: 2.6 cm along -y on sim, 1.8 cm along +x on wam). It was 1.7
// cm before the driver followed streamed paths smoothly (the grasp itself now lands closer to
// sim's; the shake's contact outcome is sensitive to it).
constexpr double kHeldObjectTolerance = 0.04;

using wam::testing::error_of;

struct SessionRun {
  std::vector<RecordedInteraction> interactions;  // without their RGB-D pixels
  std::vector<std::size_t> rgbd_frames;           // per interaction
  SessionProgress progress;
};

SessionRun run_session(const std::string& binding, std::vector<wam::testing::SentFrame>* host_frames = nullptr,
                wam::WamDriver** driver = nullptr, std::unique_ptr<Session>* keep = nullptr) {
  Protocol p = load_shipped_protocol("ch5");
  p.objects = {"red_bucket"};
  p.select_line = 0;
  SessionOptions o;
  o.seed = kSeed;
  o.trials = 1;
  o.binding = binding;
  if (host_frames)
    o.wam_bus_monitor = [host_frames](const wam::CanFrame& f, int sender, std::int64_t t) {
      if (sender == wam::VirtualCanBus::kHostSender) host_frames->push_back({t, f});
    };
  auto session = std::make_unique<Session>(p, o);
  SessionRun run;
  RecordedInteraction r;
  while (session->next(r)) {
    run.rgbd_frames.push_back(r.rgbd.size());
    r.rgbd.clear();  // their pixels are not compared (and would hold ~1 GB)
    run.interactions.push_back(std::move(r));
  }
  run.progress = session->progress();
  if (driver) *driver = &dynamic_cast<wam::EmulatedWamRobot&>(session->binding().robot()).driver();
  if (keep) *keep = std::move(session);
  return run;
}

const char* outcome(const InteractionTruth& t) {
  return t.block_off_table ? "off table" : t.block_inside ? "inside" : "outside";
}

TEST(WamSession, Chapter5TrialOnWamEmulatedMatchesSim) {
  const SessionRun sim = run_session("sim");
  std::vector<wam::testing::SentFrame> frames;
  wam::WamDriver* driver = nullptr;
  std::unique_ptr<Session> keep;
  const SessionRun wam = run_session("wam:emulated", &frames, &driver, &keep);

  ASSERT_EQ(sim.progress.trials_done, 1);
  ASSERT_EQ(wam.progress.trials_done, 1) << "failed attempts " << wam.progress.failed_attempts;
  ASSERT_EQ(wam.interactions.size(), sim.interactions.size());
  bool held = true;  // the hand holds the object: from grasp object through the flip
  for (std::size_t i = 0; i < sim.interactions.size(); ++i) {
    const RecordedInteraction &s = sim.interactions[i], &w = wam.interactions[i];
    const std::int64_t ds = s.end_ns - s.start_ns, dw = w.end_ns - w.start_ns;
    const Eigen::Vector3d so = s.truth.object_pose.translation(), wo = w.truth.object_pose.translation();
    std::printf("%-13s sim %6.3f s %3zu frames %-9s object (%.3f %.3f) | wam %6.3f s %3zu frames %-9s object (%.3f %.3f)\n",
                s.behaviour.c_str(), ds * 1e-9, sim.rgbd_frames[i], outcome(s.truth), so.x(), so.y(), dw * 1e-9,
                wam.rgbd_frames[i], outcome(w.truth), wo.x(), wo.y());
    EXPECT_EQ(w.behaviour, s.behaviour);
    EXPECT_EQ(w.object, s.object);
    EXPECT_EQ(w.trial, s.trial);
    EXPECT_TRUE(w.truth.known);
    EXPECT_LE(std::llabs(dw - ds), kDurationTolerance) << s.behaviour;
    EXPECT_LE(std::abs(double(wam.rgbd_frames[i]) - double(sim.rgbd_frames[i])), 1.0) << s.behaviour;
    EXPECT_NEAR(double(w.audio.samples.size()), double(s.audio.samples.size()), 0.01 * 44100 * ds * 1e-9) << s.behaviour;
    if (s.behaviour != "look") {
      EXPECT_NEAR(double(w.audio.samples.size()), dw * 1e-9 * 44100, 0.01 * 44100) << s.behaviour;
    }
    if (s.behaviour == "drop_object") held = false;
    if (held) {
      EXPECT_EQ(outcome(w.truth), std::string(outcome(s.truth))) << s.behaviour;
      EXPECT_LT((wo - so).norm(), kHeldObjectTolerance) << s.behaviour;
    }
  }
  EXPECT_TRUE(sim.interactions[1].truth.block_inside) << "the seed's drop should land inside on sim (see the header)";
  EXPECT_FALSE(held) << "the trial ran through its drop";
  for (std::size_t i = 0; i < sim.interactions.size(); ++i) {
    if (sim.interactions[i].behaviour == "flip") {
      EXPECT_FALSE(sim.interactions[i].truth.block_inside) << "the flip did not tip the block out";
    }
  }

  ASSERT_NE(driver, nullptr);
  EXPECT_FALSE(driver->fault().has_value()) << *driver->fault();
  wam::testing::Rig check_only;
  check_only.host_frames = frames;
  check_only.expect_every_torque_frame_within_limits(*driver);
}

// Issue 8's flipped-object gap: on wam:emulated every flipped trial failed its object grasp in a
// session. The cause was the straight-line descent, not the session: its path was streamed as a
// staircase (the IK returned a converged seed unchanged) into a driver whose reference stopped at
// every streamed point, and the feedforward of that stop-and-go swung the torques between the
// joint limits: the hand came down up to 2 cm off its line, F1 and F2 caught the flipped base's
// edge instead of pressing on it, and closed past it (not a grasp by the sim's rule). A rim
// grasp tolerated the offset. Now the same two trials (upright, then flipped: the second after
// the first's go-home) grasp on both bindings with F1 and F2 resting on the base.
TEST(WamSession, AFlippedObjectIsGraspedOnWamEmulatedAsOnSim) {
  Protocol p;
  p.name = "grasp_flipped";
  p.object_set = "ch5";
  p.objects = {"red_bucket", "red_bucket/flipped"};
  p.trials = 1;
  p.look_first = false;
  p.grasp_retries = 0;  // a failed grasp is skipped, not retried: counted below
  p.sequence = {ProtocolStep{"reach_object", {}}, ProtocolStep{"grasp_object", {}},
                ProtocolStep{"lift_object", {SensorKind::Proprio}}};
  for (const char* binding : {"sim", "wam:emulated"}) {
    SCOPED_TRACE(binding);
    SessionOptions o;
    o.seed = kSeed;
    o.binding = binding;
    std::vector<wam::testing::SentFrame> frames;
    if (std::string(binding) != "sim")
      o.wam_bus_monitor = [&frames](const wam::CanFrame& f, int sender, std::int64_t t) {
        if (sender == wam::VirtualCanBus::kHostSender) frames.push_back({t, f});
      };
    Session session(p, o);
    std::vector<RecordedInteraction> got;
    RecordedInteraction r;
    while (session.next(r)) got.push_back(std::move(r));
    EXPECT_EQ(session.progress().failed_attempts, 0);
    ASSERT_EQ(got.size(), 2u);
    for (const RecordedInteraction& g : got) {
      ASSERT_FALSE(g.proprio.empty());
      const Eigen::VectorXd& hand = g.proprio.back().hand;
      std::printf("%-13s %-19s object lifted to z %.3f, inner fingers %.2f %.2f %.2f rad\n", binding, g.object.c_str(),
                  g.truth.object_pose.translation().z(), hand[2], hand[3], hand[4]);
      EXPECT_GT(g.truth.object_pose.translation().z(), 0.12) << g.object << ": lifted with the hand (15 cm)";
    }
    // Flipped: F1 and F2 press on the base (they stop at once, as on sim), F3 hooks its side.
    const Eigen::VectorXd& flipped = got[1].proprio.back().hand;
    EXPECT_LT(flipped[2], 0.5);
    EXPECT_LT(flipped[3], 0.5);
    if (!frames.empty()) {
      auto& driver = dynamic_cast<wam::EmulatedWamRobot&>(session.binding().robot()).driver();
      EXPECT_FALSE(driver.fault().has_value());
      wam::testing::Rig check_only;
      check_only.host_frames = frames;
      check_only.expect_every_torque_frame_within_limits(driver);
    }
  }
}

TEST(WamSession, FramesCountFollowTheSpanAndOneClockServesDriverAndRig) {
  sim::WorldConfig wc;
  wc.seed = 3;
  sim::World world(wc);
  world.step();  // the bus starts at 0 while the world does not
  wam::EmulatedWamRobotConfig c;
  c.rig.head_cameras = false;
  c.rig.microphone = false;
  wam::EmulatedWamRobot robot(world, c);
  // Start-up (~1.3 s of bus time) advanced the world with the bus.
  EXPECT_GT(world.time(), 1.0);
  robot.set_cameras_active(true);
  robot.rgbd()->drain();
  robot.proprioception().drain();
  const std::int64_t start = robot.now_ns();
  robot.wait(0.5);
  const std::int64_t end = robot.now_ns();
  EXPECT_EQ(end - start, 500'000'000);
  const std::int64_t world_ns = std::llround(world.time() * 1e9);
  EXPECT_LE(world_ns, end);
  EXPECT_GT(world_ns, end - 1'000'000) << "the world lags the bus by less than one 1 ms step";
  const auto frames = robot.rgbd()->drain();
  EXPECT_NEAR(double(frames.size()), 0.5 * 20, 1.0);
  for (const auto& f : frames) {
    EXPECT_GT(f.time_ns, start - 1'000'000);
    EXPECT_LE(f.time_ns, end);
  }
  const auto samples = robot.proprioception().drain();
  ASSERT_EQ(samples.size(), 250u);  // one per 2 ms driver cycle
  for (std::size_t i = 1; i < samples.size(); ++i) EXPECT_EQ(samples[i].time_ns - samples[i - 1].time_ns, 2'000'000);
  EXPECT_GT(samples.front().time_ns, start);
  EXPECT_LE(samples.back().time_ns, end);
}

TEST(WamSession, ARecordedSensorTheBindingLacksIsRefusedNamingStepAndSensor) {
  Protocol p = load_shipped_protocol("ch5");
  p.objects = {"red_bucket"};
  auto binding = make_robot_only_binding("wam:test", wam::make_wam_robot("emulated"), nullptr);
  const std::string e = error_of([&] { Session s(p, {}, std::move(binding)); });
  // ch5.yaml's first recorded step is sequence[2], drop_block, on line 17.
  EXPECT_NE(e.find("ch5.yaml:17: sequence[2]: 'drop_block' records audio, but the wam:test binding has no audio sensor"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("CAN bus carries only the arm's and the hand's"), std::string::npos) << e;
}

Protocol wave_protocol() {
  Protocol p;
  p.name = "wave_proprio";
  p.object_set = "ch5";
  p.objects = {"red_bucket/flipped"};
  p.trials = 1;
  p.look_first = false;
  p.sequence = {ProtocolStep{"wave", {SensorKind::Proprio}}};
  return p;
}

TEST(WamSession, WithoutAWorldTheOperatorSetsTrialsUpOrTheSessionRefuses) {
  {
    Session refused(wave_protocol(), {}, make_robot_only_binding("wam:test", wam::make_wam_robot("emulated"), nullptr));
    RecordedInteraction r;
    const std::string e = error_of([&] { refused.next(r); });
    EXPECT_NE(e.find("binding wam:test: setting a trial up"), std::string::npos) << e;
    EXPECT_NE(e.find("not supported yet"), std::string::npos) << e;
  }
  std::vector<std::string> asked;
  Session s(wave_protocol(), {},
            make_robot_only_binding("wam:test", wam::make_wam_robot("emulated"),
                                    [&](const std::string& text) { asked.push_back(text); }));
  RecordedInteraction r;
  ASSERT_TRUE(s.next(r));
  ASSERT_EQ(asked.size(), 1u);
  EXPECT_NE(asked[0].find("place red_bucket/flipped (flipped over) with its centre at x=0.550 y=-0.100"), std::string::npos)
      << asked[0];
  EXPECT_NE(asked[0].find("block small_block at x=0.450 y=-0.350"), std::string::npos) << asked[0];
  EXPECT_EQ(r.behaviour, "wave");
  EXPECT_FALSE(r.truth.known);
  EXPECT_EQ(r.truth.label, "non-container");  // the object set's label, not a measurement
  // The driver's 500 Hz proprioception over the behaviour's span.
  EXPECT_NEAR(double(r.proprio.size()), (r.end_ns - r.start_ns) * 1e-9 * 500, 2.0);
  EXPECT_FALSE(s.next(r));
  EXPECT_EQ(s.progress().sim_seconds, 0.0);  // a real robot's clock is not simulated
}

TEST(WamSession, UnknownBindingsNameTheValueAndTheValidOnes) {
  const SessionBindingSettings settings;
  for (const char* bad : {"simulation", "wam:", "wam", ""}) {
    const std::string e = error_of([&] { make_session_binding(bad, settings); });
    EXPECT_NE(e.find(std::string("hal binding '") + bad + "': unknown (valid: sim, wam:emulated, wam:<CAN interface>"),
              std::string::npos)
        << e;
  }
  EXPECT_NE(error_of([&] { make_session_binding("replay:x.log", settings); }).find("--hal replay:x.log"), std::string::npos);
  // No CAN interfaces on our machines: the error names the interface.
  const std::string e = error_of([&] { make_session_binding("wam:can0", settings); });
  EXPECT_NE(e.find("can0"), std::string::npos) << e;
  Protocol p = wave_protocol();
  SessionOptions o;
  o.binding = "wam:emulatd";
  EXPECT_NE(error_of([&] { Session s(p, o); }).find("emulatd"), std::string::npos);
}

}  // namespace
}  // namespace grounded::hal
