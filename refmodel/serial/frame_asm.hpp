#pragma once
// Cycle-accurate model of one frame assembler's step (an edge of its port: nf_frame_asm and every
// port of nf_frame_engine are this model ticked at their port's edges, refmodel/serial/
// frame_engine.hpp; a "clock" below is such an edge): it finds
// a port's binary frames in the received bytes, checks their checksums and passes the good ones on
// as a byte stream. It is configured by a frame profile held in registers (data, not code:
// refmodel/serial/frame_profile.hpp; FrameAsmConfig::from()).
//
// Input: a valid/ready byte stream from the receive FIFO, each byte with its start-bit time, a line
// error bit (framing, parity or break: such a byte cannot belong to a good frame) and the FIFO's gap
// bit (bytes were dropped before this one by an overrun).
// Inside: the bytes go into a 64-entry ring buffer. A scanner walks the ring, one byte a clock, with
// a candidate frame start s and an offset k (it reads the byte at s + k):
//   - k < sync_len: the byte must equal sync byte k, otherwise the candidate fails;
//   - the checksum register starts at k = 0 (checksum_initial) and takes the bytes from
//     checksum_from up to the checksum field (checksum_update); over the checksum field (the last
//     checksum_size bytes, big-endian) it compares each byte with the register's top byte and shifts
//     the register left by 8;
//   - at k = frame_len - 1 the frame is good if every checksum byte matched; it is then sent on,
//     and the scanner continues after it;
//   - a failed candidate (a header byte that does not match, a bad checksum) counts its first byte
//     as skipped and the scanner re-scans from s + 1: the bytes are still in the ring, so a good
//     frame that begins inside a false one is found;
//   - a byte with a line error cannot be in any frame: the candidate and every byte up to it are
//     skipped, the scan goes on after it;
//   - a byte with the gap bit cannot be in a frame with the bytes before it: at k > 0 the bytes
//     s .. s + k - 1 are skipped and the scan restarts at that byte (k = 0).
// Output: a good frame leaves as frame_len consecutive clocks of m_valid_o with m_data_o, m_first_o
// on the first byte, m_last_o on the last and m_time_o = the start-bit time of the frame's first
// byte (the timestamp, from the free-running microsecond counter at the receiver). There is no
// back-pressure: the consumer (the DSP interface's frame buffer) takes a byte every clock.
// The input is stalled (s_ready_o low) only while the ring is full (64 bytes from s on); the ring
// holds the longest frame (64 bytes) so the scanner can always proceed.
// Counters (32 bits, wrapping; the DSP takes differences): good frames (counted at the last byte
// sent), checksum errors, bytes skipped while hunting, overruns (bytes taken with the gap bit),
// line errors (bytes taken with a line error). At every clock
//     bytes taken = good * frame_len + skipped + (bytes in the ring from s on).
// The ring is read one clock ahead (block RAM friendly): the scanner cannot use a byte at the
// clock right after it was taken.
// Latency: a frame's last byte taken at edge t is checked at the earliest at edge t + 2 and its
// first byte leaves at edge t + 3 (m_valid_o high after it); more when a re-scan is under way.
// The profile must satisfy profile_is_valid() and stay constant while bytes come in.

#include <array>
#include <cstdint>

#include "refmodel/serial/checksum.hpp"
#include "refmodel/serial/frame_profile.hpp"
#include "refmodel/serial/generated/serial_consts.hpp"

namespace nf::ref::serial {

inline constexpr int kRingLog2 = Consts::kRingLog2;       // refmodel/serial/serial_consts.json
inline constexpr unsigned kRingSize = Consts::kRingSize;  // 64 bytes: kMaxFrameLen
static_assert(kRingSize == kMaxFrameLen);

struct FrameAsmConfig {
  std::uint32_t sync = 0;          // cfg_sync_i[31:0]: sync byte i in bits 8i+7..8i
  std::uint8_t sync_len = 1;       // cfg_sync_len_i[2:0]
  std::uint8_t frame_len = 2;      // cfg_frame_len_i[6:0]
  std::uint8_t checksum = 0;       // cfg_checksum_i[2:0]: ChecksumKind
  std::uint8_t checksum_from = 0;  // cfg_checksum_from_i[5:0]

  static FrameAsmConfig from(const FrameProfile& p);
};

struct FrameAsmInput {
  bool valid = false;      // s_valid_i
  std::uint8_t data = 0;   // s_data_i
  std::uint32_t time = 0;  // s_time_i
  bool err = false;        // s_err_i: framing, parity or break
  bool gap = false;        // s_gap_i: bytes dropped before this one
};

struct FrameAsmOutput {
  bool ready = false;                 // s_ready_o
  bool valid = false;                 // m_valid_o
  std::uint8_t data = 0;              // m_data_o
  bool first = false;                 // m_first_o
  bool last = false;                  // m_last_o
  std::uint32_t time = 0;             // m_time_o
  std::uint32_t good = 0;             // cnt_good_o
  std::uint32_t checksum_errors = 0;  // cnt_checksum_o
  std::uint32_t skipped = 0;          // cnt_skipped_o
  std::uint32_t overruns = 0;         // cnt_overrun_o
  std::uint32_t line_errors = 0;      // cnt_line_err_o
};

class FrameAsm {
 public:
  FrameAsm() { reset(); }
  void reset();
  const FrameAsmOutput& tick(const FrameAsmInput& in, const FrameAsmConfig& cfg);
  const FrameAsmOutput& output() const { return out_; }

  // Bytes in the ring from the candidate start on (for the conservation check of the tests).
  unsigned held() const { return (wr_ - s_) & (2 * kRingSize - 1); }

 private:
  struct Entry {
    std::uint8_t data = 0;
    std::uint32_t time = 0;
    bool err = false;
    bool gap = false;
  };
  std::array<Entry, kRingSize> ring_{};
  bool emit_ = false;     // sending a good frame (else scanning)
  bool took_ = false;     // a byte was taken at the last edge
  std::uint32_t wr_ = 0;  // 7-bit pointers: write, candidate start
  std::uint32_t s_ = 0;
  std::uint32_t k_ = 0;           // 6-bit offset in the candidate (or in the frame being sent)
  std::uint32_t cs_ = 0;          // checksum register
  bool cs_ok_ = false;            // the checksum bytes so far matched
  std::uint32_t frame_time_ = 0;  // time of the byte at s (taken at k = 0)
  FrameAsmOutput out_;
};

}  // namespace nf::ref::serial
