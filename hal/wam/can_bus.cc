#include "hal/wam/can_bus.h"

#include <cstring>

namespace grounded::hal::wam {

void serialize_frame(const CanFrame& f, std::uint8_t out[16]) {
  for (int i = 0; i < 4; ++i) out[i] = static_cast<std::uint8_t>(f.id >> (8 * i));
  out[4] = f.dlc;
  out[5] = out[6] = out[7] = 0;
  std::memcpy(out + 8, f.data, 8);
}

CanFrame deserialize_frame(const std::uint8_t in[16]) {
  CanFrame f;
  f.id = std::uint32_t(in[0]) | (std::uint32_t(in[1]) << 8) | (std::uint32_t(in[2]) << 16) | (std::uint32_t(in[3]) << 24);
  f.dlc = in[4];
  if (f.id > 0x7FF) throw std::invalid_argument("can frame: id " + std::to_string(f.id) + " is not an 11-bit standard id");
  if (f.dlc > 8) throw std::invalid_argument("can frame: dlc " + std::to_string(f.dlc) + " > 8");
  std::memcpy(f.data, in + 8, 8);
  return f;
}

}  // namespace grounded::hal::wam
