// The FPGA model's serial ports: the receivers (byte mode, and ref::serial::scan_frames into the
// frame FIFO) and the output UART.
#include "sim/fpga_model_impl.hpp"

#include <cmath>

#include "refmodel/serial/frame_scan.hpp"

namespace nf::sim {

void FpgaModel::Impl::take_transmission(int port) {
  const SensorPort sp = static_cast<SensorPort>(port);
  sync_plant(now);
  Transmission t = plant.take(sp);
  if (!t.sent || get(Id::kUartBaud, port) == 0) return;
  queue_bytes(port, t.bytes.data(), t.bytes.size(), clocks(t.start_s), cfg.clock_hz / t.baud);
}

void FpgaModel::Impl::queue_bytes(int port, const std::uint8_t* data, std::size_t n, std::uint64_t start,
                                  double bit_clocks) {
  std::uint8_t flags = 0;
  const double rx_bit = clocks_per_bit(get(Id::kUartBaud, port));
  if (std::abs(bit_clocks / rx_bit - 1.0) > 0.03) flags |= kFramingError;
  if ((get(Id::kUartCtrl, port) & reg::uart::ctrl::kParityMask) != 0) flags |= kParityError;  // the sender has none
  Burst b;
  b.bytes.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(start) + static_cast<double>(i) * 10.0 * bit_clocks;
    b.bytes.push_back({data[i], flags, static_cast<std::uint64_t>(s + 9.5 * bit_clocks + 0.5),
                       us(static_cast<std::uint64_t>(s + 0.5))});
  }
  ports[static_cast<std::size_t>(port)].line.push_back(std::move(b));
}

// The clock of the port's next line event: its next byte (byte mode) or its burst's last byte and
// the assembler's latency (frame mode): nf_frame_engine serves the kPorts ports in turn, so its
// last byte is scanned about three slots after it is readable and the frame leaves at one byte a
// slot (rtl/serial/nf_frame_engine.sv).
std::uint64_t FpgaModel::Impl::line_event(int port) const {
  const Port& pt = ports[static_cast<std::size_t>(port)];
  if (pt.line.empty()) return kNever;
  const Burst& b = pt.line.front();
  if (!frame_en(port)) return b.bytes[b.next].ready;
  return b.bytes.back().ready + static_cast<std::uint64_t>(kPorts) * (frame_len(port) + 3);
}

void FpgaModel::Impl::line_deliver(int port) {
  Port& pt = ports[static_cast<std::size_t>(port)];
  Burst& b = pt.line.front();
  if (!frame_en(port)) {
    receive_byte(port, b.bytes[b.next]);
    ++b.next;
  } else {
    for (; b.next < b.bytes.size(); ++b.next) {
      const LineByte& lb = b.bytes[b.next];
      const bool err = (lb.flags & kLineErrors) != 0;
      if (err) ++pt.cnt_line_err;
      pt.scan.push_back({lb.data, err, false, lb.time_us});
    }
    scan(port);
  }
  if (b.next >= b.bytes.size()) pt.line.pop_front();
}

void FpgaModel::Impl::receive_byte(int port, const LineByte& lb) {
  Port& pt = ports[static_cast<std::size_t>(port)];
  if (pt.rx.size() >= cfg.rx_fifo_bytes) {
    pt.overrun = true;
    pt.gap_next = true;
    ++pt.overrun_count;
    return;
  }
  // rx_data's valid rising is the event (rtl/top/nf_rx_port): a byte into an empty FIFO.
  if (pt.rx.empty()) raise(kPortIrq[static_cast<std::size_t>(port)]);
  pt.rx.push_back({lb.data, lb.flags, pt.gap_next, lb.time_us});
  pt.gap_next = false;
}

// The frame assembler on whole bytes: ref::serial::scan_frames (nf_frame_asm's rules), the good
// frames into the frame FIFO whole or dropped whole.
void FpgaModel::Impl::scan(int port) {
  Port& pt = ports[static_cast<std::size_t>(port)];
  namespace f = reg::uart::frame_cfg;
  const std::uint32_t fc = get(Id::kUartFrameCfg, port), sync = get(Id::kUartSync, port);
  const unsigned kind = field(fc, f::kChecksumMask, f::kChecksumShift);
  const ref::FrameProfile p{"",
                            {static_cast<std::uint8_t>(sync), static_cast<std::uint8_t>(sync >> 8),
                             static_cast<std::uint8_t>(sync >> 16), static_cast<std::uint8_t>(sync >> 24)},
                            static_cast<std::uint8_t>(field(fc, f::kSyncLenMask, f::kSyncLenShift)),
                            static_cast<std::uint8_t>(frame_len(port)),
                            static_cast<ref::ChecksumKind>(std::min(kind, 4u)),
                            static_cast<std::uint8_t>(get(Id::kUartChecksumFrom, port)),
                            0};
  if (kind > 4 || !ref::profile_is_valid(p)) {
    pt.cnt_skipped += static_cast<std::uint32_t>(pt.scan.size());
    pt.scan.clear();
    return;
  }
  const ref::serial::ScanResult r = ref::serial::scan_frames(pt.scan, p);
  const std::size_t len = p.frame_len;
  for (const std::size_t i : r.frames) {
    ++pt.cnt_good;
    ++stats.frames;
    if (pt.frames.size() + len > cfg.frame_fifo_words || pt.frames_waiting >= cfg.frame_fifo_frames) {
      pt.frame_overflow = true;
      ++pt.frame_drop_count;
      continue;
    }
    namespace d = reg::uart::frame_data;
    for (std::size_t k = 0; k < len; ++k)
      pt.frames.push_back({static_cast<std::uint16_t>(place(pt.scan[i + k].data, d::kDataMask, d::kDataShift) |
                                                      bit(k == 0, d::kFirst) | bit(k + 1 == len, d::kLast)),
                           pt.scan[i].time_us});
    ++pt.frames_waiting;
    raise(kPortIrq[static_cast<std::size_t>(port)]);
  }
  pt.cnt_checksum += r.checksum_errors;
  pt.cnt_skipped += r.skipped;
  pt.scan.erase(pt.scan.begin(), pt.scan.end() - static_cast<std::ptrdiff_t>(r.held));
}

void FpgaModel::Impl::tx_start_next() {
  const std::uint32_t baud = get(Id::kTxBaud);
  if (tx.busy || tx.fifo.empty() || baud == 0) return;
  tx.current = tx.fifo.front();
  tx.fifo.pop_front();
  tx.busy = true;
  const std::uint32_t ctrl = get(Id::kTxCtrl);
  const int bits =
      1 + 8 + ((ctrl & reg::tx::ctrl::kParityMask) != 0 ? 1 : 0) + ((ctrl & reg::tx::ctrl::kStop2) != 0 ? 2 : 1);
  tx.end = now + static_cast<std::uint64_t>(std::llround(bits * clocks_per_bit(baud)));
  if (tx.fifo.empty()) raise(reg::sys::irq_status::kTxEmpty);
}

void FpgaModel::Impl::tx_done() {
  host_rx.push_back(static_cast<char>(tx.current));
  tx.busy = false;
  tx.end = kNever;
  tx_start_next();
}

}  // namespace nf::sim
