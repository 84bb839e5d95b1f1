// The FPGA model's blocks behind the register file (regfile::Hardware): the values they show,
// the FIFOs they pop and push, the commands and the writes they take.
#include "sim/fpga_model_impl.hpp"

namespace nf::sim {

std::uint32_t FpgaModel::Impl::value(Id id, int p) {
  const Port& pt = ports[static_cast<std::size_t>(p)];
  const ref::encoder::Output& o = enc.tracker.output();
  const ref::encoder::Stats& s = enc.stats.stats();
  auto bits = [](std::int32_t v, int shift) { return static_cast<std::uint32_t>(v >> shift) & 0xFFFFu; };
  switch (id) {
    case Id::kSysTime: return us(now);
    case Id::kSysIrqRaw: {
      std::uint16_t v = static_cast<std::uint16_t>(bit(fault_any(), irq::kFault) | bit(tx.fifo.empty(), irq::kTxEmpty));
      for (int k = 0; k < kPorts; ++k)
        v = static_cast<std::uint16_t>(v | bit(readable(k), kPortIrq[static_cast<std::size_t>(k)]));
      return v;
    }
    case Id::kUartStatus: {
      namespace f = reg::uart::status;
      return place(static_cast<unsigned>(std::min<std::size_t>(pt.rx.size(), 63)), f::kFifoCountMask,
                   f::kFifoCountShift) |
             bit(pt.overrun, f::kOverrun) | bit(!pt.rx.empty(), f::kByteValid) |
             bit(!pt.frames.empty(), f::kFrameValid) | bit(pt.frame_overflow, f::kFrameOverflow);
    }
    case Id::kUartByteTime: return pt.byte_time;
    case Id::kUartFrameTime: return pt.frame_time;
    case Id::kUartOverrunCount: return pt.overrun_count;
    case Id::kUartCntGood: return pt.cnt_good;
    case Id::kUartCntChecksum: return pt.cnt_checksum;
    case Id::kUartCntSkipped: return pt.cnt_skipped;
    case Id::kUartCntOverrun: return pt.cnt_overrun;
    case Id::kUartCntLineErr: return pt.cnt_line_err;
    case Id::kUartFrameFifoCount: return static_cast<std::uint32_t>(pt.frames.size());
    case Id::kUartFrameDropCount: return pt.frame_drop_count;
    case Id::kTxStatus: {
      namespace f = reg::tx::status;
      return place(static_cast<unsigned>(std::min<std::size_t>(cfg.tx_fifo_bytes - tx.fifo.size(), 255)), f::kFreeMask,
                   f::kFreeShift) |
             bit(tx.busy, f::kBusy) | bit(tx.fifo.empty(), f::kEmpty) | bit(tx.dropped, f::kDropped);
    }
    case Id::kEncPosition:  // its read_strobe: phase and magnitude captured with it
      enc.cap_phase = o.phase;
      enc.cap_magnitude = o.magnitude;
      return static_cast<std::uint32_t>(o.position);
    case Id::kEncPhase: return enc.cap_phase;
    case Id::kEncMagnitude: return enc.cap_magnitude;
    case Id::kEncIndexPosition: return static_cast<std::uint32_t>(o.index_position);
    case Id::kEncStatus: {
      namespace f = reg::enc::status;
      return bit(o.index_seen, f::kIndexSeen) | bit(o.fault_amplitude, f::kFaultAmplitude) |
             bit(o.fault_overspeed, f::kFaultOverspeed) | bit(enc.amplitude_now, f::kAmplitudeNow) |
             place(enc.sample_count, f::kSampleCountMask, f::kSampleCountShift);
    }
    // The calibration extremes: bits 16:1 (sin, cos) and 17:2 (sum, diff) of the registers.
    case Id::kEncStatSinMin: return bits(s.sin.min, 1);
    case Id::kEncStatSinMax: return bits(s.sin.max, 1);
    case Id::kEncStatCosMin: return bits(s.cos.min, 1);
    case Id::kEncStatCosMax: return bits(s.cos.max, 1);
    case Id::kEncStatSumMin: return bits(s.sum.min, 2);
    case Id::kEncStatSumMax: return bits(s.sum.max, 2);
    case Id::kEncStatDiffMin: return bits(s.diff.min, 2);
    case Id::kEncStatDiffMax: return bits(s.diff.max, 2);
    case Id::kPwmStatus:
      return bit(pwm.fault_latched, reg::pwm::status::kFaultLatched) | bit(pwm.wd_tripped, reg::pwm::status::kWatchdog);
    case Id::kPwmPeriodCount: return pwm.period_count;
    default: return 0;
  }
}

std::uint16_t FpgaModel::Impl::pop(Id id, int p) {
  Port& pt = ports[static_cast<std::size_t>(p)];
  if (id == Id::kUartRxData) {
    namespace f = reg::uart::rx_data;
    if (pt.rx.empty()) return 0;
    const RxByte b = pt.rx.front();
    pt.rx.pop_front();
    pt.byte_time = b.time_us;
    return static_cast<std::uint16_t>(f::kValid | place(b.data, f::kDataMask, f::kDataShift) |
                                      place(b.flags, f::kFlagsMask, f::kFlagsShift) | bit(b.gap, f::kGap));
  }
  if (id == Id::kUartFrameData) {
    if (pt.frames.empty()) return 0;
    const FrameWord w = pt.frames.front();
    pt.frames.pop_front();
    if (w.word & reg::uart::frame_data::kFirst) {
      pt.frame_time = w.time_us;
      --pt.frames_waiting;
    }
    return static_cast<std::uint16_t>(reg::uart::frame_data::kValid | w.word);
  }
  return 0;
}

void FpgaModel::Impl::push(Id id, int, std::uint16_t v) {
  if (id == Id::kSysWdogKick && ref::top::Watchdog::is_kick(v)) {
    wdog_restart = now;
    wdog_level = false;
  }
  if (id == Id::kTxData) {
    if (tx.fifo.size() >= cfg.tx_fifo_bytes) {
      tx.dropped = true;
    } else {
      tx.fifo.push_back(static_cast<std::uint8_t>(v));
      tx_start_next();
    }
  }
}

void FpgaModel::Impl::pulse(Id id, int p, std::uint16_t v) {
  Port& pt = ports[static_cast<std::size_t>(p)];
  switch (id) {
    case Id::kUartCmd:
      if (v & reg::uart::cmd::kClearOverrun) pt.overrun = false;
      if (v & reg::uart::cmd::kClearFrameOverflow) pt.frame_overflow = false;
      break;
    case Id::kTxCmd:
      if (v & reg::tx::cmd::kClearDropped) tx.dropped = false;
      break;
    case Id::kEncCmd: {
      // clear and fault_clear both drive nf_encoder_interp's clear_i (the sticky faults and
      // index_seen; the position keeps counting), as rtl/top wires them; stat_clear the extremes.
      namespace f = reg::enc::cmd;
      if (v & f::kStatClear) enc.stats.update(false, 0, 0, true);
      if (v & (f::kClear | f::kFaultClear))
        enc.tracker.update(false, 0, 0, false, enc.cfg.amp_min, enc.cfg.amp_max, true);
      break;
    }
    case Id::kPwmCmd:
      if (v & reg::pwm::cmd::kFaultClear) {
        if (!plant.over_current()) pwm.fault_latched = false;
        pwm.wd_tripped = false;
        pwm.wd_count = 0;
      }
      break;
    default: break;
  }
}

void FpgaModel::Impl::written(Id id, int, std::uint32_t old) {
  const std::uint32_t v = get(id);
  switch (id) {
    case Id::kSysIrqEnable:
      if ((v & reg::sys::irq_status::kPwmPeriod) && !stepping_with(old)) pwm_idle_catch_up();
      break;
    case Id::kSysWdogTimeout:
      if (old == 0) wdog_restart = now;  // the count was held at zero
      break;
    case Id::kSysWdogStatus:
      if (wdog_level) regs.raise(Id::kSysWdogStatus, reg::sys::wdog_status::kExpired);  // set again at once
      break;
    case Id::kTxBaud: tx_start_next(); break;
    case Id::kEncCtrl:
      if ((v & reg::enc::ctrl::kAdcEn) && !(old & reg::enc::ctrl::kAdcEn)) enc.next = now + enc_period();
      if (!(v & reg::enc::ctrl::kAdcEn)) enc.next = kNever;
      break;
    case Id::kEncAdcPeriod:
      if (adc_en()) enc.next = now + enc_period();
      break;
    case Id::kEncSinOffset: enc.cfg.sin_offset = static_cast<std::int16_t>(v); break;
    case Id::kEncCosOffset: enc.cfg.cos_offset = static_cast<std::int16_t>(v); break;
    case Id::kEncSinGain: enc.cfg.sin_gain = static_cast<std::uint16_t>(v); break;
    case Id::kEncCosGain: enc.cfg.cos_gain = static_cast<std::uint16_t>(v); break;
    case Id::kEncQuad: enc.cfg.quad = static_cast<std::int16_t>(v); break;
    case Id::kEncAmpMin: enc.cfg.amp_min = static_cast<std::uint16_t>(v); break;
    case Id::kEncAmpMax: enc.cfg.amp_max = static_cast<std::uint16_t>(v); break;
    case Id::kPwmCtrl:
      if ((old & reg::pwm::ctrl::kEnable) && !pwm_enable()) pwm_turn_off_at(now);
      break;
    case Id::kPwmDuty: pwm.wd_count = 0; break;
    default: break;
  }
}

}  // namespace nf::sim
