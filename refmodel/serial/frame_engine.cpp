#include "refmodel/serial/frame_engine.hpp"

#include <stdexcept>
#include <string>

namespace nf::ref::serial {

namespace {
FrameEngineCounters counters_of(const FrameAsmOutput& o) {
  return {o.good, o.checksum_errors, o.skipped, o.overruns, o.line_errors};
}
}  // namespace

FrameEngine::FrameEngine(unsigned ports) {
  if (ports < kFrameEngineMinPorts || ports > kFrameEngineMaxPorts)
    throw std::invalid_argument("FrameEngine: " + std::to_string(ports) + " ports, expected " +
                                std::to_string(kFrameEngineMinPorts) + " to " + std::to_string(kFrameEngineMaxPorts));
  asm_.resize(ports);
  reset();
}

void FrameEngine::reset() {
  for (auto& a : asm_) a.reset();
  slot_ = 0;
  ticked_ = false;
  last_ = 0;
  out_ = FrameEngineOutput{};
  out_.ready.assign(asm_.size(), false);
  out_.counters.assign(asm_.size(), FrameEngineCounters{});
  out_.ready[0] = asm_[0].output().ready;
}

const FrameEngineOutput& FrameEngine::tick(const std::vector<FrameAsmInput>& in,
                                           const std::vector<FrameAsmConfig>& cfg) {
  if (in.size() != asm_.size() || cfg.size() != asm_.size())
    throw std::invalid_argument("FrameEngine::tick: one input and one profile per port expected");
  // The counters of the port ticked at the last edge show from this one.
  if (ticked_) out_.counters[last_] = counters_of(asm_[last_].output());
  const unsigned j = slot_;
  ticked_ = j < ports();
  out_.valid = false;
  out_.port = j;
  if (ticked_) {  // an empty slot (fewer than four ports) ticks no port
    const FrameAsmOutput& o = asm_[j].tick(in[j], cfg[j]);
    out_.valid = o.valid;
    if (o.valid) {
      out_.data = o.data;
      out_.first = o.first;
      out_.last = o.last;
      out_.time = o.time;
    }
    last_ = j;
  }
  slot_ = (j + 1) % slots();
  out_.ready.assign(asm_.size(), false);
  if (slot_ < ports()) out_.ready[slot_] = asm_[slot_].output().ready;
  return out_;
}

FrameAsmOutput FrameEngine::port_output(unsigned j) const {
  FrameAsmOutput o;
  o.ready = out_.ready.at(j);
  o.valid = out_.valid && out_.port == j;
  o.data = out_.data;
  o.first = out_.first;
  o.last = out_.last;
  o.time = out_.time;
  const FrameEngineCounters& c = out_.counters.at(j);
  o.good = c.good;
  o.checksum_errors = c.checksum_errors;
  o.skipped = c.skipped;
  o.overruns = c.overruns;
  o.line_errors = c.line_errors;
  return o;
}

}  // namespace nf::ref::serial
