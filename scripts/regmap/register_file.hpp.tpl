#pragma once
// Generated from ${source} by ${script}: do not edit.
// The register file of the map as a C++ model: what nf_regs does, word for word, for the models of
// the FPGA (sim/fpga_model, the HAL tests' fake FPGA), which plug their blocks' behaviour in through
// Hardware. It keeps the rw / rws registers (only their fields' bits; reset values), the w1c
// registers (set by the hardware, cleared by a 1 written), the shadows of the 32-bit registers
// (reading the low word captures the high word), answers the constant registers itself and
// unmapped words with 0, and hands the rest to the hardware: the value of an ro register (and the
// read of a read_strobe one), the pop of an rc register, the push of a wo word, the pulse bits of a
// wp write, and each write of an rw / rws / w1c register after it is stored.

#include <array>
#include <cstdint>

#include "dsp/hal/registers.hpp"

namespace nf::sim::regfile {

enum class Access : std::uint8_t { kRw, kRws, kRo, kRc, kWo, kWp, kW1c };
enum class Block : std::uint8_t { ${block_ids} };
// One id per register of the map; a block's instances share it (the instance is an argument).
enum class Id : std::uint8_t {
${reg_ids}
};

struct RegInfo {
  Id id;
  Block block;
  Access access;
  std::uint16_t offset;
  std::uint8_t width;  // 16 or 32
  bool constant;
  std::uint32_t mask;   // the bits stored and read back (the fields; the whole word without fields)
  std::uint32_t reset;
};
struct BlockInfo {
  Block block;
  std::uint16_t base, stride;
  std::uint8_t count;
};

inline constexpr std::array<BlockInfo, ${block_count}> kBlocks{{
${block_rows}
}};
inline constexpr std::array<RegInfo, ${reg_count}> kRegs{{
${reg_rows}
}};
inline constexpr int kMaxInstances = ${max_instances};

// A field's value in a word, and a value placed into its field (the header's kXMask / kXShift).
constexpr unsigned field(std::uint32_t word, std::uint32_t mask, unsigned shift) { return (word & mask) >> shift; }
constexpr std::uint16_t place(unsigned value, std::uint16_t mask, unsigned shift) {
  return static_cast<std::uint16_t>((value << shift) & mask);
}
constexpr std::uint16_t bit(bool on, std::uint16_t mask) { return on ? mask : std::uint16_t{0}; }

class Hardware {
 public:
  virtual ~Hardware() = default;
  // Before any access to a register of the block (a lazy model catches up here).
  virtual void before(Block) {}
  // ro: the register's value now, 32 bits for a wide one (read at its low word).
  virtual std::uint32_t value(Id, int /*instance*/) { return 0; }
  // rc: the FIFO's head, popped (0 when empty).
  virtual std::uint16_t pop(Id, int /*instance*/) { return 0; }
  // wo: the word written; wp: the bits written 1 (within the fields).
  virtual void push(Id, int /*instance*/, std::uint16_t) {}
  virtual void pulse(Id, int /*instance*/, std::uint16_t) {}
  // rw / rws / w1c: the word was written; the register held `old` before.
  virtual void written(Id, int /*instance*/, std::uint32_t /*old*/) {}
};

class RegisterFile {
 public:
  explicit RegisterFile(Hardware& hw) : hw_(hw) {
    for (std::size_t b = 0; b < kBlocks.size(); ++b)
      for (int k = 0; k < kBlocks[b].count; ++k)
        for (std::size_t r = 0; r < kRegs.size(); ++r) {
          if (kRegs[r].block != kBlocks[b].block) continue;
          const std::uint16_t a = static_cast<std::uint16_t>(kBlocks[b].base + k * kBlocks[b].stride + kRegs[r].offset);
          decode_[a] = Word{static_cast<std::uint8_t>(r + 1), static_cast<std::uint8_t>(k), 0};
          if (kRegs[r].width == 32) decode_[a + 1u] = Word{static_cast<std::uint8_t>(r + 1), static_cast<std::uint8_t>(k), 1};
        }
    reset();
  }

  void reset() {
    for (std::size_t r = 0; r < kRegs.size(); ++r)
      for (int k = 0; k < kMaxInstances; ++k) store_[r][static_cast<std::size_t>(k)] = kRegs[r].reset;
    shadow_.fill(0);
  }

  std::uint16_t read(std::uint16_t addr) {
    addr &= kAddrMask;
    const Word w = decode_[addr];
    if (w.reg == 0) return 0;
    const RegInfo& r = kRegs[w.reg - 1u];
    hw_.before(r.block);
    switch (r.access) {
      case Access::kRw:
      case Access::kRws:
      case Access::kW1c: return half(store_[w.reg - 1u][w.inst], w.hi);
      case Access::kRo: {
        if (r.constant) return static_cast<std::uint16_t>(r.reset);
        if (w.hi) return shadow_[addr];
        const std::uint32_t v = hw_.value(r.id, w.inst) & r.mask;
        if (r.width == 32) shadow_[addr + 1u] = static_cast<std::uint16_t>(v >> 16);
        return static_cast<std::uint16_t>(v);
      }
      case Access::kRc: return static_cast<std::uint16_t>(hw_.pop(r.id, w.inst) & r.mask);
      case Access::kWo:
      case Access::kWp: return 0;
    }
    return 0;
  }

  void write(std::uint16_t addr, std::uint16_t value) {
    addr &= kAddrMask;
    const Word w = decode_[addr];
    if (w.reg == 0) return;
    const RegInfo& r = kRegs[w.reg - 1u];
    hw_.before(r.block);
    std::uint32_t& q = store_[w.reg - 1u][w.inst];
    const std::uint32_t old = q;
    switch (r.access) {
      case Access::kRw:
      case Access::kRws:
        q = w.hi ? (q & 0xFFFFu) | ((static_cast<std::uint32_t>(value) << 16) & r.mask)
                 : (q & ~0xFFFFu) | (value & r.mask & 0xFFFFu);
        hw_.written(r.id, w.inst, old);
        break;
      case Access::kW1c:
        q &= ~static_cast<std::uint32_t>(value);
        hw_.written(r.id, w.inst, old);
        break;
      case Access::kWo: hw_.push(r.id, w.inst, static_cast<std::uint16_t>(value & r.mask)); break;
      case Access::kWp: hw_.pulse(r.id, w.inst, static_cast<std::uint16_t>(value & r.mask)); break;
      case Access::kRo:
      case Access::kRc: break;
    }
  }

  // The stored value of an rw / rws / w1c register, by id or by the word's address (0 for a word
  // that stores nothing).
  std::uint32_t get(Id id, int instance = 0) const { return store_[index(id)][static_cast<std::size_t>(instance)]; }
  std::uint16_t stored(std::uint16_t addr) const {
    const Word w = decode_[addr & kAddrMask];
    if (w.reg == 0) return 0;
    const Access a = kRegs[w.reg - 1u].access;
    if (a != Access::kRw && a != Access::kRws && a != Access::kW1c) return 0;
    return half(store_[w.reg - 1u][w.inst], w.hi);
  }
  // The hardware's side: a w1c register's bits set (within its mask); any stored register loaded.
  void raise(Id id, std::uint32_t bits, int instance = 0) {
    store_[index(id)][static_cast<std::size_t>(instance)] |= bits & kRegs[index(id)].mask;
  }
  void load(Id id, std::uint32_t value, int instance = 0) {
    store_[index(id)][static_cast<std::size_t>(instance)] = value & kRegs[index(id)].mask;
  }

 private:
  static constexpr std::uint16_t kAddrMask = ${addr_mask};
  struct Word {
    std::uint8_t reg = 0;  // index into kRegs + 1; 0: unmapped
    std::uint8_t inst = 0;
    std::uint8_t hi = 0;   // the high word of a 32-bit register
  };
  static constexpr std::size_t index(Id id) { return static_cast<std::size_t>(id); }
  static std::uint16_t half(std::uint32_t v, std::uint8_t hi) { return static_cast<std::uint16_t>(hi ? v >> 16 : v); }

  Hardware& hw_;
  std::array<Word, kAddrMask + 1u> decode_{};
  std::array<std::array<std::uint32_t, kMaxInstances>, kRegs.size()> store_{};
  std::array<std::uint16_t, kAddrMask + 1u> shadow_{};
};

}  // namespace nf::sim::regfile
