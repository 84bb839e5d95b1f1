#include "vp/bus_check.hpp"

#include <fmt/core.h>
#include <systemc>

#include "dsp/hal/fpga.hpp"
#include "dsp/hal/registers.hpp"

namespace nf::vp {

namespace reg = dsp::hal::reg;

void bus_check_main(dsp::hal::Bus& bus, BusCheckReport& r) {
  auto check = [&](bool ok, const std::string& what) {
    r.log.push_back(
        fmt::format("[{:9.6f} s] {} {}", sc_core::sc_time_stamp().to_seconds(), ok ? "ok  " : "FAIL", what));
    if (!ok) ++r.failures;
  };
  auto read32 = [&](std::uint16_t lo) {
    const std::uint32_t l = bus.read(lo);
    return l | std::uint32_t{bus.read(static_cast<std::uint16_t>(lo + 1))} << 16;
  };

  const std::uint16_t id = bus.read(reg::sys::addr(reg::sys::kId));
  check(id == reg::sys::kIdReset, fmt::format("sys.id = {:#06x}", id));
  const std::uint16_t ver = bus.read(reg::sys::addr(reg::sys::kVersion));
  check(ver == reg::sys::kVersionReset, fmt::format("sys.version = {:#06x}", ver));
  for (std::uint16_t v : {std::uint16_t{0xA5C3}, std::uint16_t{0x5A3C}, std::uint16_t{0xFFFF}, std::uint16_t{0}}) {
    bus.write(reg::sys::addr(reg::sys::kScratch), v);
    const std::uint16_t got = bus.read(reg::sys::addr(reg::sys::kScratch));
    check(got == v, fmt::format("sys.scratch wrote {:#06x} read {:#06x}", v, got));
  }
  // The microsecond counter against SystemC time.
  const std::uint32_t t0 = read32(reg::sys::addr(reg::sys::kTimeLo));
  const double s0 = sc_core::sc_time_stamp().to_seconds();
  bus.wait_for_interrupt(500);  // nothing enabled: the timeout
  const std::uint32_t t1 = read32(reg::sys::addr(reg::sys::kTimeLo));
  const double ds_us = (sc_core::sc_time_stamp().to_seconds() - s0) * 1e6;
  check(t1 - t0 + 2 >= ds_us && t1 - t0 <= ds_us + 2,
        fmt::format("sys.time advanced {} us over {:.2f} us of SystemC time", t1 - t0, ds_us));

  // The encoder ADC: 20 kS/s for 2 ms.
  bus.write(reg::enc::addr(reg::enc::kAdcPeriod), 5000);
  bus.write(reg::enc::addr(reg::enc::kCtrl), reg::enc::ctrl::kAdcEn);
  bus.wait_for_interrupt(2000);
  const std::uint16_t st = bus.read(reg::enc::addr(reg::enc::kStatus));
  check(((st & reg::enc::status::kSampleCountMask) >> reg::enc::status::kSampleCountShift) != 0,
        fmt::format("enc.status = {:#06x} (sample count moving)", st));
  read32(reg::enc::addr(reg::enc::kPositionLo));  // captures the sample's phase and magnitude
  const std::uint16_t mag = bus.read(reg::enc::addr(reg::enc::kMagnitude));
  check(mag > 20000 && mag < 28000, fmt::format("enc.magnitude = {} (the ADC model's 24000 LSB amplitude)", mag));

  // The PWM: enabled with a small duty, the period interrupt must come.
  bus.write(reg::pwm::addr(reg::pwm::kTop), 2500);
  bus.write(reg::pwm::addr(reg::pwm::kDeadtime), 50);
  bus.write(reg::pwm::addr(reg::pwm::kDuty), 100);
  bus.write(reg::sys::addr(reg::sys::kIrqEnable), reg::sys::irq_status::kPwmPeriod);
  bus.write(reg::pwm::addr(reg::pwm::kCtrl), reg::pwm::ctrl::kEnable);
  const bool irq = bus.wait_for_interrupt(200);
  check(irq, "irq_o rose for the PWM period");
  const std::uint16_t status = bus.read(reg::sys::addr(reg::sys::kIrqStatus));
  check((status & reg::sys::irq_status::kPwmPeriod) != 0, fmt::format("sys.irq_status = {:#06x}", status));
  bus.write(reg::pwm::addr(reg::pwm::kCtrl), 0);
  bus.write(reg::sys::addr(reg::sys::kIrqEnable), 0);
  bus.write(reg::sys::addr(reg::sys::kIrqStatus), 0xFFFF);
  const std::uint16_t after = bus.read(reg::sys::addr(reg::sys::kIrqStatus));
  check((after & reg::sys::irq_status::kPwmPeriod) == 0, fmt::format("irq_status cleared (w1c): {:#06x}", after));
  // The FOG's frames through the frame assembler and frame FIFO, as the firmware's driver sets
  // the port up (hal::Fpga, the FOG profile): raw words first, then the driver's pop_frame().
  {
    dsp::hal::Fpga fpga(bus);
    fpga.configure_instrument_ports();
    bus.wait_for_interrupt(3000);  // nothing enabled: 3 ms, two or three frames
    namespace u = reg::uart;
    const auto fog = u::Port::kFog;
    const std::uint16_t count = bus.read(u::addr(fog, u::kFrameFifoCount));
    const auto pc = fpga.counters(fog);
    check(pc.good >= 2,
          fmt::format("FOG port: {} good frames, {} checksum, {} skipped; frame FIFO count {}, status {:#06x}", pc.good,
                      pc.checksum, pc.skipped, count, fpga.port_status(fog)));
    std::string words;
    for (int i = 0; i < 21; ++i) words += fmt::format(" {:04x}", bus.read(u::addr(fog, u::kFrameData)));
    r.log.push_back("    frame_data words:" + words);
    bus.wait_for_interrupt(2000);
    const auto f = fpga.pop_frame(fog);
    check(f && f->size == 19 && f->bytes[0] == 0xEB && f->bytes[1] == 0x90,
          fmt::format("pop_frame: {} ({} bytes)", f ? "a frame" : "none", f ? f->size : 0));
  }
  r.done = true;
  for (;;) bus.wait_for_interrupt(1000000);
}

}  // namespace nf::vp
