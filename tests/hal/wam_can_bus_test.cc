// The transports: the virtual bus's timing, arbitration, broadcast and fault hooks; CAN over UDP
// with two loopback sockets; SocketCAN's open failing with a clear error on a machine without it.
#include <gtest/gtest.h>

#include <stdexcept>

#include "hal/wam/socket_can_bus.h"
#include "hal/wam/udp_can_bus.h"
#include "hal/wam/virtual_can_bus.h"

namespace grounded::hal::wam {
namespace {

// Records what it hears; answers a GET addressed to it with a reply after `latency_ns`.
struct Echo : VirtualNode {
  int node = 0, index = -1;
  std::int64_t latency_ns = 20000;
  std::vector<std::pair<std::int64_t, CanFrame>> heard;
  void on_frame(const CanFrame& f, std::int64_t t, VirtualCanBus& bus) override {
    heard.push_back({t, f});
    const Address a = decode_id(f.id);
    if (a.from == kHost && (a.to == node || (a.to_group && a.to == kGroupWam)) && f.dlc == 1)
      bus.transmit(encode_property_reply(node, f.data[0], node * 100), index, t + latency_ns);
  }
};

TEST(WamVirtualBus, FrameTimesAndArbitrationByLowestId) {
  VirtualCanBus bus;
  EXPECT_EQ(bus.frame_ns(0), 47000);
  EXPECT_EQ(bus.frame_ns(8), 111000);
  Echo a, b, c;
  a.node = 3, b.node = 1, c.node = 2;
  a.index = bus.attach(a), b.index = bus.attach(b), c.index = bus.attach(c);
  bus.send(encode_get(kHost, kGroupWam, true, prop::STAT));  // 55 us on the wire
  std::vector<std::pair<std::int64_t, int>> got;
  while (auto f = bus.receive(1000000)) got.push_back({bus.now_ns(), decode_id(f->id).from});
  // All three answer at 55 + 20 us; the wire takes them lowest id first, 95 us each (dlc 6).
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0], (std::pair<std::int64_t, int>{55000 + 20000 + 95000, 1}));
  EXPECT_EQ(got[1], (std::pair<std::int64_t, int>{55000 + 20000 + 2 * 95000, 2}));
  EXPECT_EQ(got[2], (std::pair<std::int64_t, int>{55000 + 20000 + 3 * 95000, 3}));
  EXPECT_EQ(bus.now_ns(), 1000000);  // nothing more came by the deadline
  // Broadcast: every node heard the request and the two other replies, never its own.
  EXPECT_EQ(a.heard.size(), 3u);
  for (const auto& [t, f] : a.heard) EXPECT_NE(decode_id(f.id).from, 3);
}

TEST(WamVirtualBus, FaultHookDropsDelaysAndCorruptsAndMonitorSeesTheOriginal) {
  VirtualCanBus bus;
  Echo a, b;
  a.node = 1, b.node = 2;
  a.index = bus.attach(a), b.index = bus.attach(b);
  std::vector<CanFrame> monitored;
  bus.set_monitor([&](const CanFrame& f, int, std::int64_t) { monitored.push_back(f); });
  bus.set_fault_hook([](const CanFrame& f, int sender, std::int64_t) {
    FrameFault x;
    if (sender == 0) x.drop = true;  // node 1 is silent
    if (sender == 1) {
      x.delay_ns = 500000;
      CanFrame bad = f;
      bad.dlc = 5;
      x.replace = bad;
    }
    return x;
  });
  bus.send(encode_get(kHost, kGroupWam, true, prop::STAT));
  auto f = bus.receive(2000000);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(decode_id(f->id).from, 2);
  EXPECT_EQ(f->dlc, 5);
  EXPECT_EQ(bus.now_ns(), 55000 + 20000 + 500000 + 87000);
  EXPECT_FALSE(bus.receive(3000000).has_value());
  ASSERT_EQ(monitored.size(), 3u);  // request + both replies as sent
  EXPECT_EQ(monitored[2].dlc, 6);
}

TEST(WamVirtualBus, IsDeterministic) {
  auto run = [] {
    VirtualCanBus bus;
    Echo a, b;
    a.node = 5, b.node = 4;
    a.index = bus.attach(a), b.index = bus.attach(b);
    std::vector<std::int64_t> times;
    for (int k = 0; k < 50; ++k) {
      bus.send(encode_get(kHost, kGroupWam, true, prop::P));
      while (auto f = bus.receive((k + 1) * 2000000LL)) times.push_back(bus.now_ns() * 100 + decode_id(f->id).from);
    }
    return times;
  };
  EXPECT_EQ(run(), run());
  EXPECT_EQ(run().size(), 100u);
}

TEST(WamUdpBus, TwoLoopbackSocketsExchangeFrames) {
  UdpCanBus host(UdpCanBusOptions{});
  UdpCanBus puck(UdpCanBusOptions{0, host.local_port()});
  host.set_remote_port(puck.local_port());
  const CanFrame request = encode_get(kHost, kGroupWam, true, prop::P);
  host.send(request);
  auto got = puck.receive(puck.now_ns() + 2000000000LL);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(*got, request);
  const CanFrame reply = encode_position_reply(4, -123456);
  puck.send(reply);
  got = host.receive(host.now_ns() + 2000000000LL);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(*got, reply);
  EXPECT_EQ(decode_position_reply(*got).primary, -123456);
  // Nothing more: receive returns at the deadline.
  const std::int64_t t0 = host.now_ns();
  EXPECT_FALSE(host.receive(t0 + 20000000).has_value());
  EXPECT_GE(host.now_ns(), t0 + 20000000);
  EXPECT_NE(host.describe().find(std::to_string(host.local_port())), std::string::npos);
}

TEST(WamUdpBus, WireFormatIsStructCanFrame) {
  CanFrame f = encode_torques(kGroupUpperTorque, {1, 2, 3, 4});
  std::uint8_t wire[16];
  serialize_frame(f, wire);
  EXPECT_EQ(wire[0], 0x02);
  EXPECT_EQ(wire[1], 0x04);
  EXPECT_EQ(wire[4], 8);
  EXPECT_EQ(wire[8], 0xAA);
  EXPECT_EQ(deserialize_frame(wire), f);
  wire[4] = 9;
  EXPECT_THROW(deserialize_frame(wire), std::invalid_argument);
}

TEST(WamSocketCan, OpenFailsWithAClearErrorNamingTheInterface) {
  // Our machines have no CAN sockets (EAFNOSUPPORT) and no can0: either way the error names it.
  try {
    SocketCanBus bus("can0");
    GTEST_SKIP() << "this machine has a can0: SocketCAN is testable here";
  } catch (const CanBusError& e) {
    EXPECT_NE(std::string(e.what()).find("'can0'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SocketCanBus(""), std::invalid_argument);
  EXPECT_THROW(SocketCanBus("a-very-long-interface-name"), std::invalid_argument);
}

}  // namespace
}  // namespace grounded::hal::wam
