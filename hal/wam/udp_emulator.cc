#include "hal/wam/udp_emulator.h"

#include <sched.h>

#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "hal/wam/arm_plant.h"
#include "hal/wam/fd_wait.h"
#include "hal/wam/puck_emulator.h"
#include "hal/wam/sim_world_plant.h"
#include "hal/wam/udp_can_bus.h"
#include "hal/wam/virtual_can_bus.h"
#include "sim/world/world.h"

namespace grounded::hal::wam {

namespace {
double number(const std::vector<std::string>& a, std::size_t& i, const std::string& flag) {
  if (i + 1 >= a.size()) throw std::invalid_argument("wam-emulator: " + flag + " needs a value");
  const std::string& v = a[++i];
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v.size() || !std::isfinite(x)) throw std::invalid_argument("wam-emulator: " + flag + " '" + v + "' is not a number");
  return x;
}
bool is_position_request(const CanFrame& f) {
  const Address a = decode_id(f.id);
  if (a.from != kHost || !a.to_group || a.to != kGroupWam) return false;
  try {
    const PropertyMessage m = decode_property(f);
    return !m.is_set && m.property == prop::P;
  } catch (const std::invalid_argument&) {
    return false;
  }
}
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop = true; }
}  // namespace

UdpEmulatorOptions parse_udp_emulator_args(const std::vector<std::string>& a) {
  UdpEmulatorOptions o;
  bool port_given = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string& f = a[i];
    if (f == "--udp") {
      const double p = number(a, i, f);
      if (p != std::floor(p) || p < 0 || p > 65535)
        throw std::invalid_argument("wam-emulator: --udp " + a[i] + ": a port is an integer in 0..65535 (0: any free port)");
      o.port = static_cast<int>(p);
      port_given = true;
    } else if (f == "--seed") {
      // Read as an integer, not through a double: past 2^53 a double would change the seed.
      if (i + 1 >= a.size()) throw std::invalid_argument("wam-emulator: --seed needs a value");
      const std::string& v = a[++i];
      const auto [at, error] = std::from_chars(v.data(), v.data() + v.size(), o.seed);
      if (v.empty() || error != std::errc() || at != v.data() + v.size())
        throw std::invalid_argument("wam-emulator: --seed " + v + ": want a whole number from 0 to 18446744073709551615");
    } else if (f == "--rigid") {
      o.rigid = true;
    } else if (f == "--activate-after") {
      o.activate_after_s = number(a, i, f);
      if (o.activate_after_s <= 0 || o.activate_after_s > 60)
        throw std::invalid_argument("wam-emulator: --activate-after " + a[i] + ": seconds in (0, 60] (--no-activate: never)");
    } else if (f == "--priority") {
      const double pr = number(a, i, f);
      if (pr != std::floor(pr) || pr < 0 || pr > 99) throw std::invalid_argument("wam-emulator: --priority " + a[i] + ": want 0..99 (0: normal)");
      o.realtime_priority = static_cast<int>(pr);
    } else if (f == "--no-activate") {
      o.activate_after_s = 0;
    } else {
      throw std::invalid_argument("wam-emulator: unknown argument '" + f +
                                  "' (usage: wam-emulator --udp PORT [--seed S] [--rigid] [--activate-after S | --no-activate] [--priority P])");
    }
  }
  if (!port_given) throw std::invalid_argument("wam-emulator: --udp PORT is required (0: any free port, printed on stdout)");
  return o;
}

struct UdpEmulator::Impl {
  explicit Impl(UdpEmulatorOptions o) : options(o), udp(UdpCanBusOptions{.local_port = o.port, .remote_port = 0, .learn_remote = true}) {
    if (!(o.activate_after_s >= 0 && o.activate_after_s <= 60)) throw std::invalid_argument("UdpEmulatorOptions: activate_after_s must be in [0, 60]");
    if (!(o.poll_s > 0 && o.poll_s <= 0.001)) throw std::invalid_argument("UdpEmulatorOptions: poll_s must be in (0, 0.001]");
    if (o.rigid) {
      plant = std::make_unique<RigidArmPlant>();
      emulator = std::make_unique<PuckEmulator>(bus, *plant);
    } else {
      sim::WorldConfig wc;
      wc.seed = o.seed;
      world = std::make_unique<sim::World>(wc);
      auto p = std::make_unique<SimWorldPlant>(*world);
      SimWorldPlant* hand = p.get();
      plant = std::move(p);
      emulator = std::make_unique<PuckEmulator>(bus, *plant, PuckEmulatorOptions{}, hand);
    }
  }
  void forward_until(std::int64_t t) {
    const std::int64_t begin = steady_now_ns();
    while (auto f = bus.receive(t))
      if (udp.remote_port() > 0) udp.send(*f);  // nobody to answer before the host's first datagram
    worst_step_ns = std::max(worst_step_ns, steady_now_ns() - begin);
  }

  UdpEmulatorOptions options;
  std::uint64_t datagrams = 0;
  std::int64_t worst_lag_ns = 0;  // longest the bus took to catch up with a datagram's arrival
  std::int64_t worst_step_ns = 0;  // longest one catch-up took (the physics of the steps in it)
  std::unique_ptr<sim::World> world;  // first: outlives the plant
  VirtualCanBus bus;
  std::unique_ptr<ArmPlant> plant;
  std::unique_ptr<PuckEmulator> emulator;
  UdpCanBus udp;
};

UdpEmulator::UdpEmulator(UdpEmulatorOptions options) : impl_(std::make_unique<Impl>(options)) {}
UdpEmulator::~UdpEmulator() = default;
int UdpEmulator::port() const { return impl_->udp.local_port(); }

void UdpEmulator::run(const std::atomic<bool>& stop) {
  Impl& m = *impl_;
  const std::int64_t t0 = steady_now_ns() - m.bus.now_ns();
  const std::int64_t poll_ns = std::llround(m.options.poll_s * 1e9);
  const std::int64_t activate_ns = std::llround(m.options.activate_after_s * 1e9);
  std::int64_t first_request = -1;
  bool pressed = false;
  while (!stop) {
    m.forward_until(steady_now_ns() - t0);
    if (!pressed && activate_ns > 0 && first_request >= 0 && m.bus.now_ns() >= first_request + activate_ns) {
      m.emulator->shift_activate();
      pressed = true;
    }
    const auto f = m.udp.receive(steady_now_ns() + poll_ns);
    if (!f) continue;
    const std::int64_t arrived = steady_now_ns() - t0;
    m.forward_until(arrived);  // the bus at the datagram's arrival
    ++m.datagrams;
    m.worst_lag_ns = std::max(m.worst_lag_ns, steady_now_ns() - t0 - arrived);
    if (first_request < 0 && is_position_request(*f)) first_request = m.bus.now_ns();
    m.bus.send(*f);
  }
  std::fprintf(stderr,
               "wam-emulator: %llu datagrams from the host; the bus caught up with an arrival in %.3f ms at worst, "
               "with the present in %.3f ms at worst\n",
               static_cast<unsigned long long>(m.datagrams), m.worst_lag_ns * 1e-6, m.worst_step_ns * 1e-6);
}

int run_udp_emulator_main(const std::vector<std::string>& args) {
  try {
    const UdpEmulatorOptions o = parse_udp_emulator_args(args);
    UdpEmulator emulator(o);
    if (o.realtime_priority > 0) {
      // Real pucks answer in microseconds whatever the host does: the emulator asks for real time
      // too, so that a loaded machine delays it less (a warning where not permitted).
      sched_param p{};
      p.sched_priority = o.realtime_priority;
      if (sched_setscheduler(0, SCHED_FIFO, &p) != 0)
        std::fprintf(stderr, "wam-emulator: SCHED_FIFO %d not permitted (%s): running at normal priority\n", o.realtime_priority,
                     std::strerror(errno));
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    std::printf("wam-emulator listening on udp 127.0.0.1:%d (%s arm, seed %llu, %s)\n", emulator.port(),
                o.rigid ? "rigid model" : "ODE world", static_cast<unsigned long long>(o.seed),
                o.activate_after_s > 0 ? "Shift-Activate after the host's start-up" : "never activated");
    std::fflush(stdout);
    emulator.run(g_stop);
    return 0;
  } catch (const std::invalid_argument& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "wam-emulator: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace grounded::hal::wam
