`default_nettype none
// One receive port: nf_uart_rx -> nf_fifo -> nf_frame_asm.
//   - Byte mode (cfg_frame_en_i = 0: ASCII ports, the compass, the GPS, host commands): the DSP
//     reads the FIFO through m_byte_* (valid/ready), each byte with its flags, its start-bit time
//     and the gap bit (bytes lost to an overrun just before it).
//   - Frame mode (cfg_frame_en_i = 1: the FOG, the inclinometer): the frame assembler reads the
//     FIFO and sends good frames out of m_frame_* (no back-pressure; a frame buffer takes them).
// time_us_i is the FPGA's free-running microsecond counter: every byte carries its start-bit time
// (nf_uart_rx latches it at tick 1 of the start bit), a frame the time of its first byte.
// FIFO word: {time, noise, break, parity error, framing error, data}. A byte with a framing or
// parity error or a break is a line error for the frame assembler.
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

  localparam int WordWidth = nf_serial_pkg::PortWordWidth;  // refmodel/serial/serial_consts.json

  logic        rx_valid, rx_ferr, rx_perr, rx_brk, rx_noise;
  logic [7:0]  rx_data;
  logic [31:0] rx_time;

  nf_uart_rx #(.TimeWidth(32)) u_rx (
    .clk_i,
    .rst_ni,
    .rxd_i,
    .cfg_baud_inc_i,
    .cfg_parity_i,
    .cfg_stop2_i,
    .time_i         (time_us_i),
    .m_valid_o      (rx_valid),
    .m_data_o       (rx_data),
    .m_frame_err_o  (rx_ferr),
    .m_parity_err_o (rx_perr),
    .m_break_o      (rx_brk),
    .m_noise_o      (rx_noise),
    .m_time_o       (rx_time)
  );

  logic                 fifo_valid, fifo_ready, fifo_gap, fifo_full, asm_ready;
  logic [WordWidth-1:0] fifo_word;

  nf_fifo #(.Width(WordWidth), .Depth(FifoDepth), .CountWidth(16)) u_fifo (
    .clk_i,
    .rst_ni,
    .wr_valid_i      (rx_valid),
    .wr_data_i       ({rx_time, rx_noise, rx_brk, rx_perr, rx_ferr, rx_data}),
    .rd_ready_i      (fifo_ready),
    .clear_overrun_i,
    .rd_valid_o      (fifo_valid),
    .rd_data_o       (fifo_word),
    .rd_gap_o        (fifo_gap),
    .full_o          (fifo_full),
    .count_o         (fifo_count_o),
    .overrun_o,
    .overrun_count_o
  );

  logic        word_err;
  logic [7:0]  word_data;
  logic [3:0]  word_flags;
  logic [31:0] word_time;

  assign word_data  = fifo_word[7:0];
  assign word_flags = fifo_word[11:8];
  assign word_time  = fifo_word[43:12];
  assign word_err   = fifo_word[8] | fifo_word[9] | fifo_word[10];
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

  // full_o is read through fifo_count_o; unused here.
  logic unused_full;
  assign unused_full = fifo_full;

endmodule
`default_nettype wire
