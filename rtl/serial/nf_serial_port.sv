`default_nettype none
// One receive port: nf_serial_rx (nf_uart_rx -> nf_fifo) -> nf_frame_asm.
//   - Byte mode (cfg_frame_en_i = 0: ASCII ports, the compass, the GPS, host commands): the DSP
//     reads the FIFO through m_byte_* (valid/ready), each byte with its flags, its start-bit time
//     and the gap bit (bytes lost to an overrun just before it).
//   - Frame mode (cfg_frame_en_i = 1: the FOG, the inclinometer): the frame assembler reads the
//     FIFO and sends good frames out of m_frame_* (no back-pressure; a frame buffer takes them).
// time_us_i is the FPGA's free-running microsecond counter: every byte carries its start-bit time
// (nf_uart_rx latches it at tick 1 of the start bit), a frame the time of its first byte.
// The FPGA top's ports share one nf_frame_engine instead (nf_rx_port); this block is the port
// with an assembler of its own, as its model composes it.
// Model: nf::ref::serial::SerialPort (refmodel/serial/serial_port.hpp).
module nf_serial_port #(
  parameter int FifoDepth = 2 ** nf_serial_pkg::PortFifoDepthLog2
) (
  input  logic                    clk_i,
  input  logic                    rst_ni,
  input  logic                    rxd_i,
  input  logic [31:0]             time_us_i,
  // Line format.
  input  logic [23:0]             cfg_baud_inc_i,
  input  logic [1:0]              cfg_parity_i,
  input  logic                    cfg_stop2_i,
  // Frame profile (nf_frame_asm).
  input  logic                    cfg_frame_en_i,
  input  logic [31:0]             cfg_sync_i,
  input  logic [2:0]              cfg_sync_len_i,
  input  logic [6:0]              cfg_frame_len_i,
  input  logic [2:0]              cfg_checksum_i,
  input  logic [5:0]              cfg_checksum_from_i,
  input  logic                    clear_overrun_i,
  // Byte mode.
  output logic                    m_byte_valid_o,
  input  logic                    m_byte_ready_i,
  output logic [7:0]              m_byte_data_o,
  output logic [3:0]              m_byte_flags_o,   // {noise, break, parity error, framing error}
  output logic                    m_byte_gap_o,
  output logic [31:0]             m_byte_time_o,
  // Frame mode.
  output logic                    m_frame_valid_o,
  output logic [7:0]              m_frame_data_o,
  output logic                    m_frame_first_o,
  output logic                    m_frame_last_o,
  output logic [31:0]             m_frame_time_o,
  // Status.
  output logic [$clog2(FifoDepth):0] fifo_count_o,
  output logic                    overrun_o,
  output logic [15:0]             overrun_count_o,
  output logic [31:0]             cnt_good_o,
  output logic [31:0]             cnt_checksum_o,
  output logic [31:0]             cnt_skipped_o,
  output logic [31:0]             cnt_overrun_o,
  output logic [31:0]             cnt_line_err_o
);

  logic        fifo_valid, fifo_ready, fifo_gap, word_err, asm_ready;
  logic [7:0]  word_data;
  logic [3:0]  word_flags;
  logic [31:0] word_time;

  nf_serial_rx #(.FifoDepth(FifoDepth)) u_rx (
    .clk_i,
    .rst_ni,
    .rxd_i,
    .time_us_i,
    .cfg_baud_inc_i,
    .cfg_parity_i,
    .cfg_stop2_i,
    .clear_overrun_i,
    .m_valid_o       (fifo_valid),
    .m_ready_i       (fifo_ready),
    .m_data_o        (word_data),
    .m_flags_o       (word_flags),
    .m_err_o         (word_err),
    .m_gap_o         (fifo_gap),
    .m_time_o        (word_time),
    .fifo_count_o,
    .overrun_o,
    .overrun_count_o
  );

  assign fifo_ready = cfg_frame_en_i ? asm_ready : m_byte_ready_i;

  nf_frame_asm #(.TimeWidth(32), .CountWidth(32)) u_asm (
    .clk_i,
    .rst_ni,
    .s_valid_i           (fifo_valid && cfg_frame_en_i),
    .s_ready_o           (asm_ready),
    .s_data_i            (word_data),
    .s_time_i            (word_time),
    .s_err_i             (word_err),
    .s_gap_i             (fifo_gap),
    .cfg_sync_i,
    .cfg_sync_len_i,
    .cfg_frame_len_i,
    .cfg_checksum_i,
    .cfg_checksum_from_i,
    .m_valid_o           (m_frame_valid_o),
    .m_data_o            (m_frame_data_o),
    .m_first_o           (m_frame_first_o),
    .m_last_o            (m_frame_last_o),
    .m_time_o            (m_frame_time_o),
    .cnt_good_o,
    .cnt_checksum_o,
    .cnt_skipped_o,
    .cnt_overrun_o,
    .cnt_line_err_o
  );

  assign m_byte_valid_o = fifo_valid && !cfg_frame_en_i;
  assign m_byte_data_o  = word_data;
  assign m_byte_flags_o = word_flags;
  assign m_byte_gap_o   = fifo_gap;
  assign m_byte_time_o  = word_time;

endmodule
`default_nettype wire
