// The Barrett puck CAN protocol's frame codec (issue 8), written from the protocol facts of the
// WAM Arm User's Manual D1001 section 7 as summarised in shared/reference/sim-and-wam.md 3 (no
// libbarrett code is used; libbarrett is GPL).
//
// A CanFrame has exactly the 16-byte layout of Linux's `struct can_frame` (u32 id, u8 dlc, 3 pad
// bytes, 8 data bytes), so SocketCAN, the UDP transport and the in-process bus share it unchanged.
// Identifiers are 11-bit standard ids `[G FFFFF TTTTT]`: G = 1 when the destination is a group,
// F = source node (the host is node 0), T = destination node or group.
//
// Every encoder checks its arguments and throws std::invalid_argument naming the field; every
// decoder checks the frame it is given (id range, dlc, marker bits) and throws
// std::invalid_argument naming what is wrong, so a corrupt frame is an error, never a value.
// All functions are pure and thread-safe.
#pragma once
#include <array>
#include <cstdint>
#include <string>

namespace grounded::hal::wam {

struct CanFrame {
  std::uint32_t id = 0;  // 11-bit standard identifier (struct can_frame's can_id, no flags)
  std::uint8_t dlc = 0;  // 0..8
  std::uint8_t pad[3] = {0, 0, 0};
  std::uint8_t data[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  friend bool operator==(const CanFrame& a, const CanFrame& b);
};
static_assert(sizeof(CanFrame) == 16, "CanFrame must match struct can_frame");

// "0x404 [30]": for logs and error messages.
std::string to_string(const CanFrame& f);

// Node ids and groups (sim-and-wam.md 3.1).
inline constexpr int kHost = 0;
inline constexpr int kFirstArmPuck = 1, kLastArmPuck = 7;
inline constexpr int kSafetyModule = 10;
inline constexpr int kFirstHandPuck = 11, kLastHandPuck = 14;  // F1, F2, F3, spread
inline constexpr int kGroupBroadcast = 0;     // whole bus except the safety module
inline constexpr int kGroupLowerTorque = 1;   // packed torques, pucks 1-4
inline constexpr int kGroupUpperTorque = 2;   // packed torques, pucks 5-7
inline constexpr int kGroupPositionReply = 3; // position replies go here
inline constexpr int kGroupWam = 4;           // all WAM pucks
inline constexpr int kGroupHand = 5;          // all hand pucks
inline constexpr int kGroupPropertyReply = 6; // property replies go here
inline constexpr std::uint32_t kSafetyHeartbeatId = 0x540;  // from 10 to group 0

// Property ids for motor firmware >= 175 and safety firmware >= 61 (sim-and-wam.md 3.2).
namespace prop {
inline constexpr int VERS = 0, ROLE = 1, SN = 2, ID = 3, ERROR = 4, STAT = 5, MODE = 8, TEMP = 9;
inline constexpr int SG = 25, GRPA = 26, GRPB = 27, GRPC = 28, CMD = 29;
inline constexpr int T = 42, MT = 43, V = 44, P = 48, E = 52, CTS = 68, HOLD = 77, IPNM = 86;
// Safety module.
inline constexpr int SAFETY_MODE = 8, ZERO = 42, PEN = 43, SAFE = 44, VL1 = 45, VL2 = 46, TL1 = 47, TL2 = 48;
inline constexpr int IFAULT = 55;
}  // namespace prop

namespace stat {
inline constexpr int RESET = 0, READY = 2;
}
namespace mode {  // motor puck MODE
inline constexpr int IDLE = 0, TORQUE = 2, PID = 3, VELOCITY = 4, TRAPEZOIDAL = 5;
}
namespace safety_mode {  // safety module MODE
inline constexpr int ESTOP = 0, IDLE = 1, ACTIVE = 2;
}
namespace hand_cmd {  // BarrettHand CMD values
inline constexpr int HI = 13, CLOSE = 18, OPEN = 20;
}

struct Address {
  bool to_group = false;
  int from = 0;  // 0..31
  int to = 0;    // node id or group, 0..31
};
// Throws std::invalid_argument ("from" / "to" out of 0..31).
std::uint32_t make_id(int from, int to, bool to_group);
// Throws std::invalid_argument if id > 0x7FF.
Address decode_id(std::uint32_t id);

// Property messages. GET: dlc 1, data[0] = prop (bit 7 clear). SET and replies: data[0] =
// 0x80 | prop, data[1] = 0, then the value little-endian in 2 (dlc 4) or 4 (dlc 6) bytes.
// A reply is a "set-shaped" frame from a puck to group 6.
CanFrame encode_get(int from, int to, bool to_group, int property);
// value_bytes 2 or 4; a value that does not fit in value_bytes (signed) throws.
CanFrame encode_set(int from, int to, bool to_group, int property, std::int32_t value, int value_bytes = 4);
CanFrame encode_property_reply(int puck, int property, std::int32_t value, int value_bytes = 4);

struct PropertyMessage {
  bool is_set = false;  // false: a GET request
  int property = 0;     // 0..127
  std::int32_t value = 0;  // sign-extended from the top byte sent (sets and replies only)
};
// Throws std::invalid_argument for a dlc other than 1, 4 or 6, a GET with bit 7 set, a set with
// bit 7 clear or a non-zero data[1].
PropertyMessage decode_property(const CanFrame& f);

// Position replies: 22-bit two's-complement counts `[00MMMMMM][MMMMMMMM][MMMMMMMM]` (dlc 3), or
// two of them (primary then secondary encoder, dlc 6), from puck n to group 3.
inline constexpr std::int32_t kPositionMin = -(1 << 21), kPositionMax = (1 << 21) - 1;
CanFrame encode_position_reply(int puck, std::int32_t counts);
CanFrame encode_position_reply(int puck, std::int32_t primary, std::int32_t secondary);
struct PositionReply {
  std::int32_t primary = 0;
  bool has_secondary = false;
  std::int32_t secondary = 0;
};
// Throws std::invalid_argument for a dlc other than 3 or 6 or set marker bits (top two bits).
PositionReply decode_position_reply(const CanFrame& f);

// Packed torques: four 14-bit two's-complement values in 8 bytes after 0x80|T (0xAA), to group
// 1 (pucks 1-4) or 2 (pucks 5-7); a puck takes the slot of its position in its group.
inline constexpr int kTorqueMin = -8191, kTorqueMax = 8191;
// Values outside [-8191, 8191] throw: saturation is the caller's decision, not the codec's.
CanFrame encode_torques(int group, const std::array<std::int32_t, 4>& values);
// Throws std::invalid_argument for dlc != 8 or data[0] != 0xAA.
std::array<std::int32_t, 4> decode_torques(const CanFrame& f);

}  // namespace grounded::hal::wam
