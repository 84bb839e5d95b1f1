#pragma once
// The board's Bus: the FPGA's registers in the C6748's EMIFA chip-select 2 window. The EMIFA runs
// the FPGA as 16-bit asynchronous memory, so register word address `a` is at byte address
// base + 2 a (EMIFA A[0] is the 16-bit word's address bit 0 on a 16-bit bus: the DSP's byte address
// bit 1). The strobe timings (setup, strobe, hold) and the extended wait (EMIFA_WAIT on the
// FPGA's emif_wait_o, rtl/top) are programmed in the EMIFA's CE2 configuration register by the
// board start-up code; every access here is then one volatile 16-bit load or store, which the
// EMIFA turns into one bus cycle (read side effects, such as a FIFO pop, happen exactly once).
//
// wait_for_interrupt() is the board's idle: the FPGA's irq_o is wired to a GPIO bank interrupt
// whose handler posts a semaphore (or the main loop executes IDLE with that interrupt enabled);
// a timer programmed for `timeout_us` ends the wait too. That part is platform code outside this
// repository; here it is a hook the board's start-up code installs. Not runnable on the host: the
// unit test builds it over an ordinary array standing in for the window.

#include <cstdint>

#include "dsp/hal/bus.hpp"

namespace nf::dsp::hal {

inline constexpr std::uintptr_t kEmifCs2Base = 0x60000000u;  // C6748 EMIFA CS2 data window

class MmioBus final : public Bus {
 public:
  // `wait` is the board's idle-until-interrupt-or-timeout (returns whether irq_o is high); without
  // one, wait_for_interrupt() returns false at once (the main loop then simply polls).
  using WaitHook = bool (*)(std::uint32_t timeout_us);

  explicit MmioBus(std::uintptr_t base = kEmifCs2Base, WaitHook wait = nullptr)
      : base_(reinterpret_cast<volatile std::uint16_t*>(base)), wait_(wait) {}  // NOLINT(performance-no-int-to-ptr)

  // Word address a -> byte address base + 2 a: indexing a 16-bit pointer does exactly that.
  std::uint16_t read(std::uint16_t addr) override { return base_[addr]; }
  void write(std::uint16_t addr, std::uint16_t value) override { base_[addr] = value; }
  bool wait_for_interrupt(std::uint32_t timeout_us) override { return wait_ != nullptr && wait_(timeout_us); }

  // The byte address of a register (for the board's memory map and the test).
  static constexpr std::uintptr_t byte_address(std::uintptr_t base, std::uint16_t addr) { return base + 2u * addr; }

 private:
  volatile std::uint16_t* base_;
  WaitHook wait_;
};

}  // namespace nf::dsp::hal
