#include "refmodel/serial/frame_asm.hpp"

namespace nf::ref::serial {

namespace {
constexpr std::uint32_t kPtrMask = 2 * kRingSize - 1;  // 7-bit pointers
constexpr std::uint32_t kAddrMask = kRingSize - 1;
constexpr std::uint32_t kOffsetMask = kRingSize - 1;  // 6-bit offset
}  // namespace

FrameAsmConfig FrameAsmConfig::from(const FrameProfile& p) {
  FrameAsmConfig c;
  c.sync = 0;
  for (int i = 0; i < 4; ++i) c.sync |= static_cast<std::uint32_t>(p.sync[static_cast<std::size_t>(i)]) << (8 * i);
  c.sync_len = p.sync_len;
  c.frame_len = p.frame_len;
  c.checksum = static_cast<std::uint8_t>(p.checksum);
  c.checksum_from = p.checksum_from;
  return c;
}

void FrameAsm::reset() {
  // The ring has no reset (the RTL's memory neither); the scanner never reads an entry that has
  // not been written since reset.
  emit_ = false;
  took_ = false;
  wr_ = s_ = k_ = 0;
  cs_ = 0;
  cs_ok_ = false;
  frame_time_ = 0;
  out_ = FrameAsmOutput{};
  out_.ready = true;
}

const FrameAsmOutput& FrameAsm::tick(const FrameAsmInput& in, const FrameAsmConfig& cfg) {
  const auto kind = static_cast<ChecksumKind>(cfg.checksum & 7u);
  const std::uint32_t frame_len = cfg.frame_len & 0x7Fu;
  const std::uint32_t sync_len = cfg.sync_len & 7u;
  const std::uint32_t cs_size = static_cast<std::uint32_t>(checksum_size(kind));
  const std::uint32_t last_k = (frame_len - 1) & 0x7Fu;
  const std::uint32_t cs_start = (frame_len - cs_size) & 0x7Fu;  // k of the first checksum byte

  const std::uint32_t p = (s_ + k_) & kPtrMask;
  const Entry& b = ring_[p & kAddrMask];  // the byte the scanner (or the sender) looks at

  bool emit = emit_;
  std::uint32_t s = s_, k = k_, cs = cs_;
  bool cs_ok = cs_ok_;
  std::uint32_t frame_time = frame_time_;
  FrameAsmOutput out = out_;
  out.valid = false;

  if (emit_) {
    // Sending the good frame at s, byte k.
    out.valid = true;
    out.data = b.data;
    out.first = k_ == 0;
    out.last = k_ == last_k;
    out.time = frame_time_;
    if (k_ == last_k) {
      emit = false;
      s = (s_ + frame_len) & kPtrMask;
      k = 0;
      out.good = out_.good + 1;
    } else {
      k = (k_ + 1) & kOffsetMask;
    }
  } else if (p != wr_ && !(took_ && p == ((wr_ - 1) & kPtrMask))) {
    // Scanning: the byte at s + k is in the ring (and was not taken at the last edge).
    auto fail = [&](std::uint32_t skip, std::uint32_t next_s) {
      out.skipped = out_.skipped + skip;
      s = next_s & kPtrMask;
      k = 0;
    };
    if (b.gap && k_ != 0) {
      fail(k_, p);  // bytes dropped before this one: restart the scan here
    } else if (b.err) {
      fail(k_ + 1, p + 1);  // no frame can hold this byte
    } else if (k_ < sync_len && b.data != (k_ < 4 ? (cfg.sync >> (8 * k_)) & 0xFFu : 0u)) {
      fail(1, s_ + 1);  // not a header here
    } else {
      const std::uint32_t cs_in = k_ == 0 ? checksum_initial(kind) : cs_;
      if (k_ == 0) frame_time = b.time;
      if (k_ >= cs_start) {
        const std::uint32_t top = (cs_in >> (8 * (cs_size - 1))) & 0xFFu;
        cs_ok = (k_ == cs_start || cs_ok_) && b.data == top;
        cs = (cs_in << 8) & 0xFFFFFFFFu;
      } else if (k_ >= (cfg.checksum_from & 0x3Fu)) {
        cs = checksum_update(kind, cs_in, b.data);
      } else {
        cs = cs_in;
      }
      if (k_ == last_k) {
        if (cs_ok) {
          emit = true;
          k = 0;
        } else {
          out.checksum_errors = out_.checksum_errors + 1;
          fail(1, s_ + 1);
        }
      } else {
        k = (k_ + 1) & kOffsetMask;
      }
    }
  }

  // The input side: a byte is taken unless the ring is full.
  took_ = in.valid && out_.ready;
  if (took_) {
    ring_[wr_ & kAddrMask] = Entry{in.data, in.time, in.err, in.gap};
    wr_ = (wr_ + 1) & kPtrMask;
    if (in.gap) out.overruns = out_.overruns + 1;
    if (in.err) out.line_errors = out_.line_errors + 1;
  }

  emit_ = emit;
  s_ = s;
  k_ = k;
  cs_ = cs;
  cs_ok_ = cs_ok;
  frame_time_ = frame_time;
  out.ready = ((wr_ - s_) & kPtrMask) != kRingSize;
  out_ = out;
  return out_;
}

}  // namespace nf::ref::serial
