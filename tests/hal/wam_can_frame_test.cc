// Byte-level tests of the puck CAN codec against the worked examples of the WAM manual section 7
// and the Barrett wiki (shared/reference/sim-and-wam.md 3), plus hand-worked packings.
#include <gtest/gtest.h>

#include <stdexcept>

#include "hal/wam/can_frame.h"
#include "tests/hal/wam/rig.h"

namespace grounded::hal::wam {
namespace {

std::vector<int> bytes(const CanFrame& f) { return std::vector<int>(f.data, f.data + f.dlc); }

using testing::error_of;

TEST(WamCanFrame, IdsFromSourceDestinationAndGroup) {
  EXPECT_EQ(make_id(kHost, kGroupWam, true), 0x404u);         // position request to the whole WAM
  EXPECT_EQ(make_id(3, kGroupPositionReply, true), 0x463u);   // puck 3's position reply
  EXPECT_EQ(make_id(kSafetyModule, 0, true), kSafetyHeartbeatId);  // 0x540 = 1344, the heartbeat
  EXPECT_EQ(make_id(kHost, 5, false), 0x005u);                // host to puck 5
  const Address a = decode_id(0x4C6);                         // from 6 to group 6
  EXPECT_TRUE(a.to_group);
  EXPECT_EQ(a.from, 6);
  EXPECT_EQ(a.to, 6);
  EXPECT_NE(error_of([] { make_id(32, 1, false); }).find("from 32"), std::string::npos);
  EXPECT_NE(error_of([] { decode_id(0x800); }).find("11-bit"), std::string::npos);
}

TEST(WamCanFrame, ManualExampleSetStatReady) {
  // Manual: waking every puck, STAT = 2 broadcast as a 16-bit set -> 0x400 [85 00 02 00].
  const CanFrame f = encode_set(kHost, kGroupBroadcast, true, prop::STAT, stat::READY, 2);
  EXPECT_EQ(f.id, 0x400u);
  EXPECT_EQ(bytes(f), (std::vector<int>{0x85, 0x00, 0x02, 0x00}));
  const PropertyMessage m = decode_property(f);
  EXPECT_TRUE(m.is_set);
  EXPECT_EQ(m.property, prop::STAT);
  EXPECT_EQ(m.value, 2);
}

TEST(WamCanFrame, WikiExampleSafetyTorqueWarningLimit) {
  // Wiki: "TL1 (property 47) ... bytes [AF 00 7B 12]" = 4731 puck units, to the safety module.
  const CanFrame f = encode_set(kHost, kSafetyModule, false, prop::TL1, 4731, 2);
  EXPECT_EQ(f.id, 0x00Au);
  EXPECT_EQ(bytes(f), (std::vector<int>{0xAF, 0x00, 0x7B, 0x12}));
  EXPECT_EQ(decode_property(f).value, 4731);
}

TEST(WamCanFrame, GetAndFourByteReplyAreLittleEndianAndSignExtended) {
  const CanFrame get = encode_get(kHost, kGroupWam, true, prop::P);
  EXPECT_EQ(to_string(get), "0x404 [30]");
  const PropertyMessage g = decode_property(get);
  EXPECT_FALSE(g.is_set);
  EXPECT_EQ(g.property, prop::P);

  const CanFrame r = encode_property_reply(4, prop::IPNM, -123456);
  EXPECT_EQ(r.id, 0x400u | (4u << 5) | 6u);
  // -123456 = 0xFFFE1DC0, little-endian.
  EXPECT_EQ(bytes(r), (std::vector<int>{0xD6, 0x00, 0xC0, 0x1D, 0xFE, 0xFF}));
  EXPECT_EQ(decode_property(r).value, -123456);

  const CanFrame r16 = encode_property_reply(4, prop::MODE, -2, 2);  // 16-bit: sign from byte 3
  EXPECT_EQ(bytes(r16), (std::vector<int>{0x88, 0x00, 0xFE, 0xFF}));
  EXPECT_EQ(decode_property(r16).value, -2);
}

TEST(WamCanFrame, ManualExamplePositionMinusTwo) {
  // Manual: P = -2 -> 3F FF FE (22-bit two's complement).
  const CanFrame f = encode_position_reply(2, -2);
  EXPECT_EQ(f.id, 0x443u);
  EXPECT_EQ(bytes(f), (std::vector<int>{0x3F, 0xFF, 0xFE}));
  EXPECT_EQ(decode_position_reply(f).primary, -2);
  // Extremes and a two-encoder reply.
  EXPECT_EQ(decode_position_reply(encode_position_reply(1, kPositionMax)).primary, kPositionMax);
  EXPECT_EQ(bytes(encode_position_reply(1, kPositionMin)), (std::vector<int>{0x20, 0x00, 0x00}));
  const PositionReply two = decode_position_reply(encode_position_reply(12, 100000, -7));
  EXPECT_TRUE(two.has_secondary);
  EXPECT_EQ(two.primary, 100000);
  EXPECT_EQ(two.secondary, -7);
  EXPECT_NE(error_of([] { encode_position_reply(1, kPositionMax + 1); }).find("22-bit"), std::string::npos);
}

TEST(WamCanFrame, PackedTorquesHandWorked) {
  // a = 1, b = -1, c = 8191, d = -8191 packed by the manual's rule (worked by hand):
  // d1 = a>>6 = 00; d2 = (a<<2)|(b>>12 & 3) = 04|03 = 07; d3 = b>>4 = FF; d4 = (b<<4 & F0)|(c>>10) = F7;
  // d5 = c>>2 = FF; d6 = (c<<6 & C0)|(d>>8 & 3F) = C0|20 = E0; d7 = d = 01.
  const CanFrame f = encode_torques(kGroupLowerTorque, {1, -1, 8191, -8191});
  EXPECT_EQ(f.id, 0x401u);
  EXPECT_EQ(bytes(f), (std::vector<int>{0xAA, 0x00, 0x07, 0xFF, 0xF7, 0xFF, 0xE0, 0x01}));
  EXPECT_EQ(decode_torques(f), (std::array<std::int32_t, 4>{1, -1, 8191, -8191}));
  EXPECT_EQ(encode_torques(kGroupUpperTorque, {0, 0, 0, 0}).id, 0x402u);
  // Round trip over a sweep of values in every slot.
  for (int v = -8191; v <= 8191; v += 97) {
    const std::array<std::int32_t, 4> in{v, -v, v / 3, 8191 - (v + 8191) / 2};
    EXPECT_EQ(decode_torques(encode_torques(kGroupUpperTorque, in)), in);
  }
}

TEST(WamCanFrame, BadInputNamesTheField) {
  EXPECT_NE(error_of([] { encode_torques(kGroupLowerTorque, {0, 8192, 0, 0}); }).find("slot 1 value 8192"),
            std::string::npos);
  EXPECT_NE(error_of([] { encode_torques(3, {0, 0, 0, 0}); }).find("group 3"), std::string::npos);
  EXPECT_NE(error_of([] { encode_set(0, 1, false, 128, 0); }).find("property 128"), std::string::npos);
  EXPECT_NE(error_of([] { encode_set(0, 1, false, 5, 70000, 2); }).find("2 bytes"), std::string::npos);
  CanFrame f = encode_property_reply(1, prop::P, 5);
  f.dlc = 5;
  EXPECT_NE(error_of([&] { decode_property(f); }).find("dlc 5"), std::string::npos);
  f = encode_property_reply(1, prop::P, 5);
  f.data[1] = 1;
  EXPECT_NE(error_of([&] { decode_property(f); }).find("byte 1"), std::string::npos);
  f = encode_position_reply(1, 5);
  f.data[0] |= 0x80;
  EXPECT_NE(error_of([&] { decode_position_reply(f); }).find("marker bits"), std::string::npos);
  f = encode_torques(kGroupLowerTorque, {0, 0, 0, 0});
  f.data[0] = 0x2A;
  EXPECT_NE(error_of([&] { decode_torques(f); }).find("0xAA"), std::string::npos);
}

}  // namespace
}  // namespace grounded::hal::wam
