`default_nettype none
// Generated from refmodel/serial/serial_consts.json by scripts/gen_consts.py: do not edit
// (change the json, then cmake --build --preset ci --target consts_files).
// The constants of the serial receive path and transmitter (nf_baud_gen, nf_uart_rx/tx,
// nf_frame_asm, nf_serial_port): the same numbers as the refmodel's
// refmodel/serial/generated/serial_consts.hpp. Read it before the block's files (every tool); use
// the names qualified (nf_serial_pkg::Name).
package nf_serial_pkg;
  // Every constant of the block is here and each module uses some: Verilator would call the others
  // unused in that module's lint.
  /* verilator lint_off UNUSEDPARAM */

  // The baud generator's phase accumulator (cfg_baud_inc_i): tick rate f_clk * inc / 2^24.
  localparam int BaudAccBits = 24;

  // Ticks per bit.
  localparam int Oversample = 16;

  // Checksum kinds (cfg_checksum_i, ChecksumKind): sum of the bytes mod 256, one byte.
  localparam logic [2:0] ChecksumSum256 = 3'd0;

  // Sum mod 255, one byte (0..254).
  localparam logic [2:0] ChecksumSum255 = 3'd1;

  // XOR of the bytes, one byte.
  localparam logic [2:0] ChecksumXor8 = 3'd2;

  // CRC-16/CCITT-FALSE (no reflection, no final XOR), 2 bytes big-endian.
  localparam logic [2:0] ChecksumCrc16Ccitt = 3'd3;

  // CRC-32/MPEG-2 (no reflection, no final XOR), 4 bytes big-endian.
  localparam logic [2:0] ChecksumCrc32Mpeg2 = 3'd4;

  // CRC-16/CCITT-FALSE polynomial.
  localparam logic [15:0] Crc16Poly = 16'h1021;

  // CRC-16/CCITT-FALSE initial value.
  localparam logic [15:0] Crc16Init = 16'hFFFF;

  // CRC-32/MPEG-2 polynomial.
  localparam logic [31:0] Crc32Poly = 32'h04C11DB7;

  // CRC-32/MPEG-2 initial value.
  localparam logic [31:0] Crc32Init = 32'hFFFFFFFF;

  // log2 of the frame assembler's ring of candidate bytes.
  localparam int RingLog2 = 6;

  // The ring's bytes: the longest frame.
  localparam int RingSize = 1 << RingLog2;

  // log2 of nf_serial_port's byte FIFO depth (FifoDepth 16).
  localparam int PortFifoDepthLog2 = 4;

  // nf_serial_port's FIFO word: {time 32, noise, break, parity error, framing error, data 8}.
  localparam int PortWordWidth = 44;

  /* verilator lint_on UNUSEDPARAM */
endpackage
`default_nettype wire
