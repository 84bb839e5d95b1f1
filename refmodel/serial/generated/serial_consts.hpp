#pragma once
// Generated from refmodel/serial/serial_consts.json by scripts/gen_consts.py: do not edit
// (change the json, then cmake --build --preset ci --target consts_files).
// The constants of the serial receive path and transmitter (nf_baud_gen, nf_uart_rx/tx,
// nf_frame_asm, nf_serial_port): the refmodel and, through it, the HLS kernel take them from here,
// and the RTL reads the same numbers from the package nf_serial_pkg
// (rtl/serial/generated/nf_serial_pkg.sv).

#include <cstdint>

namespace nf::ref::serial {

struct Consts {
  // The baud generator's phase accumulator (cfg_baud_inc_i): tick rate f_clk * inc / 2^24.
  static constexpr int kBaudAccBits = 24;
  // Ticks per bit.
  static constexpr int kOversample = 16;
  // Checksum kinds (cfg_checksum_i, ChecksumKind): sum of the bytes mod 256, one byte.
  static constexpr std::uint8_t kChecksumSum256 = 0;
  // Sum mod 255, one byte (0..254).
  static constexpr std::uint8_t kChecksumSum255 = 1;
  // XOR of the bytes, one byte.
  static constexpr std::uint8_t kChecksumXor8 = 2;
  // CRC-16/CCITT-FALSE (no reflection, no final XOR), 2 bytes big-endian.
  static constexpr std::uint8_t kChecksumCrc16Ccitt = 3;
  // CRC-32/MPEG-2 (no reflection, no final XOR), 4 bytes big-endian.
  static constexpr std::uint8_t kChecksumCrc32Mpeg2 = 4;
  // CRC-16/CCITT-FALSE polynomial.
  static constexpr std::uint32_t kCrc16Poly = 0x1021u;
  // CRC-16/CCITT-FALSE initial value.
  static constexpr std::uint32_t kCrc16Init = 0xFFFFu;
  // CRC-32/MPEG-2 polynomial.
  static constexpr std::uint32_t kCrc32Poly = 0x04C11DB7u;
  // CRC-32/MPEG-2 initial value.
  static constexpr std::uint32_t kCrc32Init = 0xFFFFFFFFu;
  // log2 of the frame assembler's ring of candidate bytes.
  static constexpr int kRingLog2 = 6;
  // The ring's bytes: the longest frame.
  static constexpr int kRingSize = 1 << kRingLog2;
  // log2 of nf_serial_port's byte FIFO depth (FifoDepth 16).
  static constexpr int kPortFifoDepthLog2 = 4;
  // nf_serial_port's FIFO word: {time 32, noise, break, parity error, framing error, data 8}.
  static constexpr int kPortWordWidth = 44;
};

}  // namespace nf::ref::serial
