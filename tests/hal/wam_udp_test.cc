// The wam binding over CAN-over-UDP to the emulator in a second process (issue 8): the test
// starts bin/grounded-wam-emulator (the puck emulator over the ODE world's arm, bus time on the
// wall clock), the driver wakes the pucks over UDP, its 500 Hz cycle runs on its own thread
// (threaded_cycle: absolute clock_nanosleep deadlines), moves the arm to a target and reads the
// hand; then the emulator process is killed and the driver's watchdog commands the arm safe and
// stops with a clear error. Every torque frame the host sent is checked against the limits.
// Also: the cycle keeps time while the caller is busy, bad specs and emulator arguments are
// refused naming the field, and a session on wam:udp refuses protocols recording sensors.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <mutex>
#include <thread>

#include "hal/session/protocol.h"
#include "hal/session/session.h"
#include "hal/wam/udp_can_bus.h"
#include "hal/wam/udp_emulator.h"
#include "hal/wam/wam_robot.h"
#include "tests/hal/wam/rig.h"

extern char** environ;

namespace grounded::hal::wam {
namespace {

// The emulator process: started with --udp 0, its port read from the line it prints.
struct EmulatorProcess {
  pid_t pid = -1;
  int port = 0;
  explicit EmulatorProcess(std::vector<std::string> extra = {}) {
    int out[2];
    if (pipe(out) != 0) throw std::runtime_error("pipe");
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, out[1], 1);
    posix_spawn_file_actions_addclose(&fa, out[0]);
    std::vector<std::string> args{GROUNDED_WAM_EMULATOR, "--udp", "0", "--seed", "3"};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ) != 0) throw std::runtime_error("spawn " + args[0]);
    posix_spawn_file_actions_destroy(&fa);
    close(out[1]);
    std::string line;
    char c;
    while (read(out[0], &c, 1) == 1 && c != '\n') line += c;
    close(out[0]);
    const auto at = line.find("127.0.0.1:");
    if (at == std::string::npos) throw std::runtime_error("emulator said: '" + line + "'");
    port = std::stoi(line.substr(at + 10));
  }
  void kill_now() {
    if (pid > 0) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
      pid = -1;
    }
  }
  ~EmulatorProcess() {
    if (pid > 0) {
      kill(pid, SIGTERM);
      waitpid(pid, nullptr, 0);
    }
  }
};

struct Recorded {
  std::mutex mutex;
  std::vector<testing::SentFrame> frames;
  void attach(UdpCanBus& bus) {
    bus.set_monitor([this](const CanFrame& f, std::int64_t t) {
      std::lock_guard<std::mutex> g(mutex);
      frames.push_back({t, f});
    });
  }
};

// The cycle period of these tests: 4 ms (250 Hz, the driver's slowest) with replies due in 3 ms,
// and 20 ms per id at enumeration, unless GROUNDED_WAM_UDP_PERIOD_MS says otherwise (2 = the
// WAM's 500 Hz). Loopback UDP between two processes on a shared 2-core machine under load
// (load average 5-8 while these were written) delays a datagram or a wake-up by 1-3 ms now and
// then, which at 500 Hz is, correctly, a fault (docs/hal.md). The code path is the same. Wake-ups
// of the cycle thread ran up to 6-7 ms late here without SCHED_FIFO (load average ~2), so these
// tests let a cycle run up to 5 periods late before the watchdog stops the arm (the driver's
// default, for a real-time host, is 1); what they test is the transport and the stop, not the host.
WamRobotConfig threaded_config() {
  WamRobotConfig c;
  c.threaded_cycle = true;
  const char* p = std::getenv("GROUNDED_WAM_UDP_PERIOD_MS");
  c.driver.period_s = (p ? std::atof(p) : 4.0) * 1e-3;
  c.driver.late_cycle_periods = 5;
  c.driver.reply_timeout_ns = std::llround(c.driver.period_s * 0.75e9);
  c.driver.enumerate_timeout_ns = 20'000'000;
  return c;
}

// A deadline the machine, not the code, missed: a wake-up or a datagram delayed past the driver's
// watchdogs before the test meant to stop anything.
bool timing_fault(const std::string& e) {
  for (const char* t : {"missed cycle", "did not answer", "late position reply", "heartbeat lost", "is silent", "did not become READY",
                        "did not activate"})
    if (e.find(t) != std::string::npos) return true;
  return false;
}

// Runs `body` up to three times while it stops on a timing fault (each attempt with a fresh
// emulator process; the body checks first that the watchdog commanded the arm safe); skips,
// naming the faults, if all three did. Other failures fail.
void with_retries(const std::function<void()>& body) {
  std::string faults;
  for (int attempt = 1; attempt <= 3; ++attempt) {
    try {
      body();
      return;
    } catch (const WamFault& e) {
      if (!timing_fault(e.what())) throw;
      std::printf("attempt %d stopped on a timing fault (machine load): %s\n", attempt, e.what());
      faults += std::string(" [") + e.what() + "]";
    }
  }
  GTEST_SKIP() << "this machine could not hold the cycle's deadlines in 3 attempts:" << faults;
}

using testing::error_of;

// The last frames the host sent: zero torques to both groups, then every arm puck idle (what the
// driver sends on any fault); and every torque frame it ever sent within the limits.
void expect_commanded_safe(Recorded& sent, const WamDriver& driver) {
  std::lock_guard<std::mutex> g(sent.mutex);
  const auto& f = sent.frames;
  const std::size_t n = f.size();
  ASSERT_GE(n, 3u);
  EXPECT_EQ(decode_torques(f[n - 3].frame), (std::array<std::int32_t, 4>{0, 0, 0, 0}));
  EXPECT_EQ(decode_torques(f[n - 2].frame), (std::array<std::int32_t, 4>{0, 0, 0, 0}));
  const PropertyMessage idle = decode_property(f[n - 1].frame);
  EXPECT_TRUE(decode_id(f[n - 1].frame.id).to_group);
  EXPECT_EQ(decode_id(f[n - 1].frame.id).to, kGroupWam);
  EXPECT_EQ(idle.property, prop::MODE);
  EXPECT_EQ(idle.value, mode::IDLE);
  testing::Rig check_only;
  check_only.host_frames = f;
  check_only.expect_every_torque_frame_within_limits(driver);
}

TEST(WamUdp, DriverOverUdpToASecondProcessMovesReadsTheHandAndStopsSafeWhenItDies) {
  with_retries([] {
  EmulatorProcess emulator;
  UdpCanBus bus(UdpCanBusOptions{.local_port = 0, .remote_port = emulator.port, .learn_remote = false});
  Recorded sent;
  sent.attach(bus);
  const WamRobotConfig c = threaded_config();
  auto robot = std::make_unique<WamRobot>(bus, c);  // start-up over UDP: enumeration, wake-up (~1.3 s)
  ASSERT_TRUE(robot->threaded());
  Eigen::VectorXd target = sim::WamModel::ready_pose();
  target[0] += 0.3;
  target[3] -= 0.2;
  try {
    ASSERT_TRUE(robot->wait_for_activation(5.0)) << "the emulator presses Shift-Activate after the host's start-up";
    robot->arm().move_joints(target, 1.0);
    ASSERT_TRUE(robot->wait_until_arrived(5.0, 0.01));
    EXPECT_LT((robot->arm().joint_state().q - target).cwiseAbs().maxCoeff(), 0.01);

    robot->hand().grasp(10.0);  // nothing in the hand: the fingers close all the way
    robot->wait(1.5);
    const Eigen::VectorXd closed = robot->hand().joint_positions();
    EXPECT_GT(closed[2], 1.5) << "hand feedback over UDP";
    robot->hand().open();
    robot->wait(1.0);
    EXPECT_LT(robot->hand().joint_positions()[2], 0.3);

    // Proprioception: one sample per cycle of the thread, on the robot's clock.
    const auto samples = robot->proprioception().drain();
    EXPECT_GT(double(samples.size()), 2.5 / c.driver.period_s);
    const CycleStats stats = robot->cycle_stats();
    std::printf("cycle thread: %llu cycles, %llu overruns, worst lateness %.3f ms, SCHED_FIFO %s\n",
                static_cast<unsigned long long>(stats.cycles), static_cast<unsigned long long>(stats.overruns),
                stats.worst_lateness_ns * 1e-6, stats.realtime ? "yes" : "no");
    EXPECT_GT(double(stats.cycles), 2.5 / c.driver.period_s);  // move, close, open: > 2.5 s of cycles
  } catch (const WamFault&) {
    expect_commanded_safe(sent, robot->driver());  // a deadline the machine missed: the watchdog commanded safe
    throw;                                         // with_retries: a fresh attempt
  }

  // The emulator dies: the next position request goes unanswered, the driver commands safe.
  const std::size_t before_kill = [&] {
    std::lock_guard<std::mutex> g(sent.mutex);
    return sent.frames.size();
  }();
  emulator.kill_now();
  const std::string e = error_of([&] { robot->wait(0.5); });
  EXPECT_NE(e.find("WAM fault"), std::string::npos) << e;
  EXPECT_NE(e.find("did not answer the position request"), std::string::npos) << e;
  EXPECT_NE(error_of([&] { robot->arm().move_joints(target, 1.0); }).find("fault"), std::string::npos);
  {
    std::lock_guard<std::mutex> g(sent.mutex);
    ASSERT_GT(sent.frames.size(), before_kill);
    ASSERT_GT(sent.frames.size(), before_kill);
  }
  expect_commanded_safe(sent, robot->driver());
  robot.reset();  // stops the thread (prints its statistics)
  });
}

TEST(WamUdp, TheCycleKeepsItsDeadlinesWhileTheCallerIsBusy) {
  with_retries([] {
  EmulatorProcess emulator({"--rigid"});
  UdpCanBus bus(UdpCanBusOptions{.local_port = 0, .remote_port = emulator.port, .learn_remote = false});
  const WamRobotConfig c = threaded_config();
  WamRobot robot(bus, c);
  ASSERT_TRUE(robot.wait_for_activation(5.0));
  Eigen::VectorXd target = sim::WamModel::ready_pose();
  target[0] -= 0.4;
  robot.arm().move_joints(target, 1.0);
  const std::uint64_t before = robot.cycle_stats().cycles;
  // A graph node busy for 0.8 s between two waits: on a stepped cycle that is a missed-cycle
  // fault; on the thread the arm carries on to its target.
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  const std::uint64_t during = robot.cycle_stats().cycles - before;
  robot.wait(0.01);  // no fault (a deadline the machine missed throws here: a fresh attempt)
  const double expected = 0.8 / c.driver.period_s;
  EXPECT_NEAR(double(during), expected, 0.2 * expected) << "one cycle per period of wall-clock time";
  ASSERT_TRUE(robot.wait_until_arrived(3.0, 0.01));
  const CycleStats s = robot.cycle_stats();
  std::printf("busy caller: %llu cycles in 0.8 s, %llu overruns in %llu cycles, worst lateness %.3f ms\n",
              static_cast<unsigned long long>(during), static_cast<unsigned long long>(s.overruns),
              static_cast<unsigned long long>(s.cycles), s.worst_lateness_ns * 1e-6);
  });
}

TEST(WamUdp, BadSpecsAndEmulatorArgumentsNameTheField) {
  EXPECT_NE(error_of([] { make_wam_robot("udp:10.0.0.7:5000"); }).find("host '10.0.0.7'"), std::string::npos);
  EXPECT_NE(error_of([] { make_wam_robot("udp:127.0.0.1:http"); }).find("port 'http'"), std::string::npos);
  EXPECT_NE(error_of([] { make_wam_robot("udp:127.0.0.1:70000"); }).find("port '70000'"), std::string::npos);
  EXPECT_NE(error_of([] { make_wam_robot("udp:5000"); }).find("no port"), std::string::npos);
  EXPECT_NE(error_of([] { parse_udp_emulator_args({"--udp", "x"}); }).find("--udp 'x'"), std::string::npos);
  EXPECT_NE(error_of([] { parse_udp_emulator_args({"--udp", "99999"}); }).find("0..65535"), std::string::npos);
  EXPECT_NE(error_of([] { parse_udp_emulator_args({"--seed", "1"}); }).find("--udp PORT is required"), std::string::npos);
  // Seeds past 2^53 stay exact; a sign, a fraction or a number past 2^64-1 is refused.
  EXPECT_EQ(parse_udp_emulator_args({"--udp", "0", "--seed", "18446744073709551615"}).seed, UINT64_MAX);
  EXPECT_EQ(parse_udp_emulator_args({"--udp", "0", "--seed", "9007199254740993"}).seed, 9007199254740993u);
  for (const char* bad : {"-1", "2.5", "18446744073709551616", "1e3", ""})
    EXPECT_NE(error_of([&] { parse_udp_emulator_args({"--udp", "0", "--seed", bad}); })
                  .find(std::string("--seed ") + bad + ": want a whole number from 0 to 18446744073709551615"),
              std::string::npos)
        << bad;
  EXPECT_NE(error_of([] { parse_udp_emulator_args({"--udp", "0", "--fast"}); }).find("unknown argument '--fast'"),
            std::string::npos);
  // The process: non-zero exit and the message on stderr.
  const std::string cmd = std::string(GROUNDED_WAM_EMULATOR) + " --udp 0 --activate-after -1 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[512] = {0};
  const std::size_t n = fread(buf, 1, sizeof buf - 1, p);
  const int status = pclose(p);
  EXPECT_NE(std::string(buf, n).find("--activate-after -1"), std::string::npos) << buf;
  EXPECT_EQ(WEXITSTATUS(status), 2);
  // Nobody on the port: start-up fails naming the bus.
  const std::string e = error_of([] {
    UdpCanBus bus(UdpCanBusOptions{.local_port = 0, .remote_port = 9, .learn_remote = false});
    WamRobot robot(bus);
  });
  EXPECT_NE(e.find("did not answer on udp CAN bus"), std::string::npos) << e;
}

// Also: the driver's own lines (its cycle statistics as the robot closes, a refused SCHED_FIFO)
// go to the session's robot log, which `grounded run` points at its progress display, and not
// to stderr, where they would break a terminal's status line.
TEST(WamUdp, ASessionOnUdpRefusesProtocolsRecordingSensors) {
  EmulatorProcess emulator({"--rigid"});
  Protocol p = load_shipped_protocol("ch5");
  p.objects = {"red_bucket"};
  SessionOptions o;
  o.binding = "wam:udp:127.0.0.1:" + std::to_string(emulator.port);
  std::mutex mutex;
  std::vector<std::string> lines;
  std::vector<RobotLogLevel> levels;
  o.robot_log = [&](RobotLogLevel level, const std::string& line) {
    std::lock_guard<std::mutex> g(mutex);  // the SCHED_FIFO line comes from the cycle thread
    lines.push_back(line);
    levels.push_back(level);
  };
  ::testing::internal::CaptureStderr();
  const std::string e = error_of([&] { Session s(p, o); });
  const std::string stderr_text = ::testing::internal::GetCapturedStderr();
  if (timing_fault(e)) GTEST_SKIP() << "the machine missed a deadline during start-up: " << e;
  EXPECT_NE(e.find("'drop_block' records audio, but the " + o.binding + " binding has no audio sensor"), std::string::npos) << e;

  EXPECT_EQ(stderr_text.find("wam:"), std::string::npos) << stderr_text;
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back().rfind("wam: cycle thread ran ", 0), 0u) << lines.back();
  for (const std::string& l : lines) EXPECT_EQ(l.find('\n'), std::string::npos) << "one line each, without its newline";
  // Warnings (which --quiet does not silence): a refused real-time priority, and cycles that
  // overran; a cycle thread that kept time is a note.
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const bool refused = lines[i].find("SCHED_FIFO") != std::string::npos;
    const bool overran = lines[i].find(" 0 overruns") == std::string::npos && lines[i].find("overruns") != std::string::npos;
    EXPECT_EQ(levels[i] == RobotLogLevel::Warning, refused || overran) << lines[i];
  }
}

}  // namespace
}  // namespace grounded::hal::wam
