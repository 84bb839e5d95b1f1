#pragma once
// Cycle-accurate model of the frame engine nf_frame_engine (rtl/serial/nf_frame_engine.sv): the
// frame assemblers of `ports` receive ports (1 to 8) in one time-shared scanner. It is defined by
// the single-port model: port j is a FrameAsm that is ticked only at the edges of its slot (slot
// 0, 1, ..., slots() - 1, 0, ... from reset; slots() = max(ports, 4), the RTL's pipeline, so with
// fewer than four ports the slots after the last are empty), so every profile, scan, checksum,
// counter and overflow rule is FrameAsm's, at 1/slots() of its rate. What the sharing adds:
//   - ready[j] (s_ready_o[j]) is port j's FrameAsm ready, and only in the clock before its edge;
//   - one output stream: after each edge it shows the port of that edge's slot (port: the slot's
//     number, also for an empty slot) and, when that port sent a frame byte there, the byte (valid,
//     data, first, last, time); otherwise valid is low and data, first, last and time hold the last
//     byte sent by any port;
//   - port j's counters show its FrameAsm's counters from the edge after its slot's edge.
// The profiles must be valid and constant while bytes come in (FrameAsm's contract; the RTL takes
// a port's profile three clocks before its slot).

#include <cstdint>
#include <vector>

#include "refmodel/serial/frame_asm.hpp"

namespace nf::ref::serial {

inline constexpr unsigned kFrameEngineMinPorts = 1;
inline constexpr unsigned kFrameEngineMinSlots = 4;  // the RTL's pipeline: R, Q, P, E
inline constexpr unsigned kFrameEngineMaxPorts = 8;

struct FrameEngineCounters {
  std::uint32_t good = 0, checksum_errors = 0, skipped = 0, overruns = 0, line_errors = 0;
};

struct FrameEngineOutput {
  std::vector<bool> ready;                    // s_ready_o, per port
  bool valid = false;                         // m_valid_o
  unsigned port = 0;                          // m_port_o
  std::uint8_t data = 0;                      // m_data_o
  bool first = false;                         // m_first_o
  bool last = false;                          // m_last_o
  std::uint32_t time = 0;                     // m_time_o
  std::vector<FrameEngineCounters> counters;  // cnt_*_o, per port
};

class FrameEngine {
 public:
  explicit FrameEngine(unsigned ports);
  void reset();
  // One clock edge: in and cfg have one entry per port; only the slot's port's entry is used.
  const FrameEngineOutput& tick(const std::vector<FrameAsmInput>& in, const std::vector<FrameAsmConfig>& cfg);
  const FrameEngineOutput& output() const { return out_; }
  // Port j's outputs as a stand-alone assembler's ports show them (nf_frame_asm is the engine on one
  // port): its ready, the stream (valid only when the byte is port j's; the held byte otherwise)
  // and its counters.
  FrameAsmOutput port_output(unsigned j) const;

  unsigned ports() const { return static_cast<unsigned>(asm_.size()); }
  unsigned slots() const { return ports() < kFrameEngineMinSlots ? kFrameEngineMinSlots : ports(); }
  unsigned slot() const { return slot_; }  // the slot of the next edge (a port below ports())
  const FrameAsm& port(unsigned j) const { return asm_.at(j); }

 private:
  std::vector<FrameAsm> asm_;
  unsigned slot_ = 0;
  bool ticked_ = false;  // a port was ticked at the last edge (its counters show at this one)
  unsigned last_ = 0;    // that port
  FrameEngineOutput out_;
};

}  // namespace nf::ref::serial
