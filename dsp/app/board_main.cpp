// The DSP's main program on the core board: the firmware over the FPGA's EMIF window (the third
// platform behind dsp::hal::Bus, beside the model FPGA and the virtual platform), in the same main
// loop (main_loop.hpp). Built on the host only to prove that it compiles against the same sources
// (target nf_dsp_board_main); the board's start-up code (clocks, EMIFA CE2 timing, the GPIO
// interrupt behind MmioBus's wait hook, the calibration from flash) is outside this repository.
#include "dsp/app/config.hpp"
#include "dsp/app/firmware.hpp"
#include "dsp/app/main_loop.hpp"
#include "dsp/hal/mmio_bus.hpp"

int main() {
  nf::dsp::hal::MmioBus bus;
  nf::dsp::app::Firmware fw(bus, nf::dsp::app::FirmwareConfig{});
  nf::dsp::app::run_main_loop_forever(fw, bus);
}
