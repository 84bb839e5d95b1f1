`default_nettype none
// Frame assembler of one port: finds a port's binary frames in the received bytes by a profile
// held in registers (sync bytes, sync_len 1..4, frame_len up to 64, checksum kind, checksum_from),
// checks the checksum and sends the good frames on as a byte stream (m_valid_o for one clock per
// byte, m_first_o / m_last_o, m_time_o = the start-bit time of the frame's first byte; no
// back-pressure). A 64-byte ring buffer holds the candidate frame, so on a bad checksum the scan
// restarts at the byte after the false header and a good frame inside the false one is found.
// Counters: good frames, checksum errors, bytes skipped while hunting, overruns (bytes with the
// FIFO's gap bit), line errors (bytes with a framing, parity or break flag).
// It is nf_frame_engine on one port: the top's scanner, one source for both. Its pipeline works a
// port's step over four clocks, so the port has one edge in four (slots 0..3, three empty): it takes
// a byte (s_ready_o high in the clock before that edge) and sends a frame byte at most every fourth
// clock, and its counters show the step one edge after it. That is 25 MB/s at 100 MHz against the
// 0.2 MB/s of a 2 Mbaud line.
// The specification is the model nf::ref::serial::FrameAsm (refmodel/serial/frame_asm.hpp) ticked
// at those edges (nf::ref::serial::FrameEngine with one port); the checksums are those of
// refmodel/serial/checksum.hpp (cfg_checksum_i is its ChecksumKind).
module nf_frame_asm #(
  parameter int TimeWidth  = 32,
  parameter int CountWidth = 32
) (
  input  logic                  clk_i,
  input  logic                  rst_ni,
  // Bytes in (from the receive FIFO).
  input  logic                  s_valid_i,
  output logic                  s_ready_o,
  input  logic [7:0]            s_data_i,
  input  logic [TimeWidth-1:0]  s_time_i,
  input  logic                  s_err_i,
  input  logic                  s_gap_i,
  // The profile.
  input  logic [31:0]           cfg_sync_i,        // sync byte i in bits 8i+7..8i
  input  logic [2:0]            cfg_sync_len_i,
  input  logic [6:0]            cfg_frame_len_i,
  input  logic [2:0]            cfg_checksum_i,
  input  logic [5:0]            cfg_checksum_from_i,
  // Good frames out.
  output logic                  m_valid_o,
  output logic [7:0]            m_data_o,
  output logic                  m_first_o,
  output logic                  m_last_o,
  output logic [TimeWidth-1:0]  m_time_o,
  // Counters (wrapping).
  output logic [CountWidth-1:0] cnt_good_o,
  output logic [CountWidth-1:0] cnt_checksum_o,
  output logic [CountWidth-1:0] cnt_skipped_o,
  output logic [CountWidth-1:0] cnt_overrun_o,
  output logic [CountWidth-1:0] cnt_line_err_o
);

  logic unused_port;  // always port 0 with m_valid_o

  nf_frame_engine #(.NPorts(1), .TimeWidth(TimeWidth), .CountWidth(CountWidth)) u_engine (
    .clk_i,
    .rst_ni,
    .s_valid_i,
    .s_ready_o,
    .s_data_i,
    .s_time_i,
    .s_err_i,
    .s_gap_i,
    .cfg_sync_i,
    .cfg_sync_len_i,
    .cfg_frame_len_i,
    .cfg_checksum_i,
    .cfg_checksum_from_i,
    .m_valid_o,
    .m_port_o       (unused_port),
    .m_data_o,
    .m_first_o,
    .m_last_o,
    .m_time_o,
    .cnt_good_o,
    .cnt_checksum_o,
    .cnt_skipped_o,
    .cnt_overrun_o,
    .cnt_line_err_o
  );

endmodule
`default_nettype wire
