#include "hal/wam/can_frame.h"

#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace grounded::hal::wam {

namespace {
[[noreturn]] void bad(const std::string& what) { throw std::invalid_argument("can frame: " + what); }

void check_node(int v, const char* field) {
  if (v < 0 || v > 31) bad(std::string(field) + " " + std::to_string(v) + " outside 0..31");
}
void check_property(int p) {
  if (p < 0 || p > 127) bad("property " + std::to_string(p) + " outside 0..127");
}
// Sign-extends the low `bits` bits of v.
std::int32_t sign_extend(std::uint32_t v, int bits) {
  const std::uint32_t m = 1u << (bits - 1);
  v &= (bits == 32) ? 0xFFFFFFFFu : ((1u << bits) - 1);
  return static_cast<std::int32_t>((v ^ m) - m);
}
void put_position(std::uint8_t* d, std::int32_t counts) {
  if (counts < kPositionMin || counts > kPositionMax)
    bad("position " + std::to_string(counts) + " outside the 22-bit range");
  const auto u = static_cast<std::uint32_t>(counts) & 0x3FFFFF;
  d[0] = static_cast<std::uint8_t>(u >> 16);
  d[1] = static_cast<std::uint8_t>(u >> 8);
  d[2] = static_cast<std::uint8_t>(u);
}
std::int32_t get_position(const std::uint8_t* d) {
  if (d[0] & 0xC0) bad("position reply with marker bits set in byte 0");
  return sign_extend((std::uint32_t(d[0]) << 16) | (std::uint32_t(d[1]) << 8) | d[2], 22);
}
}  // namespace

bool operator==(const CanFrame& a, const CanFrame& b) {
  return a.id == b.id && a.dlc == b.dlc && std::memcmp(a.data, b.data, a.dlc <= 8 ? a.dlc : 8) == 0;
}

std::string to_string(const CanFrame& f) {
  char buf[64];
  int n = std::snprintf(buf, sizeof buf, "0x%03X [", static_cast<unsigned>(f.id));
  for (int i = 0; i < f.dlc && i < 8; ++i)
    n += std::snprintf(buf + n, sizeof buf - n, i ? " %02X" : "%02X", f.data[i]);
  std::snprintf(buf + n, sizeof buf - n, "]");
  return buf;
}

std::uint32_t make_id(int from, int to, bool to_group) {
  check_node(from, "from");
  check_node(to, "to");
  return (to_group ? 0x400u : 0u) | (static_cast<std::uint32_t>(from) << 5) | static_cast<std::uint32_t>(to);
}

Address decode_id(std::uint32_t id) {
  if (id > 0x7FF) bad("id " + std::to_string(id) + " is not an 11-bit standard id");
  return Address{(id & 0x400) != 0, static_cast<int>((id >> 5) & 0x1F), static_cast<int>(id & 0x1F)};
}

CanFrame encode_get(int from, int to, bool to_group, int property) {
  check_property(property);
  CanFrame f;
  f.id = make_id(from, to, to_group);
  f.dlc = 1;
  f.data[0] = static_cast<std::uint8_t>(property);
  return f;
}

CanFrame encode_set(int from, int to, bool to_group, int property, std::int32_t value, int value_bytes) {
  check_property(property);
  if (value_bytes != 2 && value_bytes != 4) bad("value_bytes " + std::to_string(value_bytes) + " is not 2 or 4");
  if (value_bytes == 2 && (value < -32768 || value > 32767))
    bad("value " + std::to_string(value) + " does not fit in 2 bytes");
  CanFrame f;
  f.id = make_id(from, to, to_group);
  f.dlc = static_cast<std::uint8_t>(2 + value_bytes);
  f.data[0] = static_cast<std::uint8_t>(0x80 | property);
  f.data[1] = 0;
  const auto u = static_cast<std::uint32_t>(value);
  for (int i = 0; i < value_bytes; ++i) f.data[2 + i] = static_cast<std::uint8_t>(u >> (8 * i));
  return f;
}

CanFrame encode_property_reply(int puck, int property, std::int32_t value, int value_bytes) {
  return encode_set(puck, kGroupPropertyReply, true, property, value, value_bytes);
}

PropertyMessage decode_property(const CanFrame& f) {
  PropertyMessage m;
  if (f.dlc == 1) {
    if (f.data[0] & 0x80) bad("get (dlc 1) with the set bit in byte 0: " + to_string(f));
    m.property = f.data[0];
    return m;
  }
  if (f.dlc != 4 && f.dlc != 6) bad("property message dlc " + std::to_string(f.dlc) + " is not 1, 4 or 6: " + to_string(f));
  if (!(f.data[0] & 0x80)) bad("property set/reply without the set bit in byte 0: " + to_string(f));
  if (f.data[1] != 0) bad("property set/reply with non-zero byte 1: " + to_string(f));
  m.is_set = true;
  m.property = f.data[0] & 0x7F;
  const int n = f.dlc - 2;
  std::uint32_t u = 0;
  for (int i = 0; i < n; ++i) u |= std::uint32_t(f.data[2 + i]) << (8 * i);
  m.value = sign_extend(u, 8 * n);
  return m;
}

CanFrame encode_position_reply(int puck, std::int32_t counts) {
  CanFrame f;
  f.id = make_id(puck, kGroupPositionReply, true);
  f.dlc = 3;
  put_position(f.data, counts);
  return f;
}

CanFrame encode_position_reply(int puck, std::int32_t primary, std::int32_t secondary) {
  CanFrame f;
  f.id = make_id(puck, kGroupPositionReply, true);
  f.dlc = 6;
  put_position(f.data, primary);
  put_position(f.data + 3, secondary);
  return f;
}

PositionReply decode_position_reply(const CanFrame& f) {
  if (f.dlc != 3 && f.dlc != 6) bad("position reply dlc " + std::to_string(f.dlc) + " is not 3 or 6: " + to_string(f));
  PositionReply r;
  r.primary = get_position(f.data);
  if (f.dlc == 6) {
    r.has_secondary = true;
    r.secondary = get_position(f.data + 3);
  }
  return r;
}

CanFrame encode_torques(int group, const std::array<std::int32_t, 4>& v) {
  if (group != kGroupLowerTorque && group != kGroupUpperTorque)
    bad("torque group " + std::to_string(group) + " is not 1 or 2");
  for (int i = 0; i < 4; ++i)
    if (v[i] < kTorqueMin || v[i] > kTorqueMax)
      bad("torque slot " + std::to_string(i) + " value " + std::to_string(v[i]) + " outside [-8191, 8191]");
  std::uint32_t a = static_cast<std::uint32_t>(v[0]) & 0x3FFF, b = static_cast<std::uint32_t>(v[1]) & 0x3FFF;
  std::uint32_t c = static_cast<std::uint32_t>(v[2]) & 0x3FFF, d = static_cast<std::uint32_t>(v[3]) & 0x3FFF;
  CanFrame f;
  f.id = make_id(kHost, group, true);
  f.dlc = 8;
  f.data[0] = static_cast<std::uint8_t>(0x80 | prop::T);
  f.data[1] = static_cast<std::uint8_t>(a >> 6);
  f.data[2] = static_cast<std::uint8_t>(((a << 2) & 0xFC) | ((b >> 12) & 0x03));
  f.data[3] = static_cast<std::uint8_t>(b >> 4);
  f.data[4] = static_cast<std::uint8_t>(((b << 4) & 0xF0) | ((c >> 10) & 0x0F));
  f.data[5] = static_cast<std::uint8_t>(c >> 2);
  f.data[6] = static_cast<std::uint8_t>(((c << 6) & 0xC0) | ((d >> 8) & 0x3F));
  f.data[7] = static_cast<std::uint8_t>(d);
  return f;
}

std::array<std::int32_t, 4> decode_torques(const CanFrame& f) {
  if (f.dlc != 8) bad("packed torque dlc " + std::to_string(f.dlc) + " is not 8: " + to_string(f));
  if (f.data[0] != (0x80 | prop::T)) bad("packed torque frame does not start with 0xAA: " + to_string(f));
  const std::uint8_t* x = f.data;
  const std::uint32_t a = (std::uint32_t(x[1]) << 6) | (x[2] >> 2);
  const std::uint32_t b = ((std::uint32_t(x[2]) & 0x03) << 12) | (std::uint32_t(x[3]) << 4) | (x[4] >> 4);
  const std::uint32_t c = ((std::uint32_t(x[4]) & 0x0F) << 10) | (std::uint32_t(x[5]) << 2) | (x[6] >> 6);
  const std::uint32_t d = ((std::uint32_t(x[6]) & 0x3F) << 8) | x[7];
  return {sign_extend(a, 14), sign_extend(b, 14), sign_extend(c, 14), sign_extend(d, 14)};
}

}  // namespace grounded::hal::wam
