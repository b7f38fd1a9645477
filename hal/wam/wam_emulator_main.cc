// grounded-wam-emulator: the emulated WAM as a second process, CAN over UDP on 127.0.0.1
// (hal/wam/udp_emulator.h, docs/hal.md). Usage:
//   grounded-wam-emulator --udp PORT [--seed S] [--rigid] [--activate-after S | --no-activate]
#include <string>
#include <vector>

#include "hal/wam/udp_emulator.h"

int main(int argc, char** argv) {
  return grounded::hal::wam::run_udp_emulator_main(std::vector<std::string>(argv + 1, argv + argc));
}
