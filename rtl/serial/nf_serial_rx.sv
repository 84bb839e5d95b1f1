`default_nettype none
// The receive half of a serial port: nf_uart_rx -> nf_fifo. Each byte leaves with its flags, its
// start-bit time (nf_uart_rx latches time_us_i at tick 1 of the start bit) and the gap bit (bytes
// lost to an overrun just before it), on a valid/ready port: for the DSP (byte mode) or a frame
// assembler (frame mode), which nf_serial_port (its own nf_frame_asm) and nf_rx_port (a slot of
// the shared nf_frame_engine) choose between.
// FIFO word: {time, noise, break, parity error, framing error, data} (nf_serial_pkg::PortWordWidth).
// A byte with a framing or parity error or a break is a line error (m_err_o) for the assembler.
// Model: the UartRx and Fifo of nf::ref::serial::SerialPort (refmodel/serial/serial_port.hpp).
module nf_serial_rx #(
  parameter int FifoDepth = 2 ** nf_serial_pkg::PortFifoDepthLog2
) (
  input  logic                       clk_i,
  input  logic                       rst_ni,
  input  logic                       rxd_i,
  input  logic [31:0]                time_us_i,
  // Line format.
  input  logic [23:0]                cfg_baud_inc_i,
  input  logic [1:0]                 cfg_parity_i,
  input  logic                       cfg_stop2_i,
  input  logic                       clear_overrun_i,
  // Bytes out.
  output logic                       m_valid_o,
  input  logic                       m_ready_i,
  output logic [7:0]                 m_data_o,
  output logic [3:0]                 m_flags_o,  // {noise, break, parity error, framing error}
  output logic                       m_err_o,    // framing or parity error or break
  output logic                       m_gap_o,
  output logic [31:0]                m_time_o,
  // Status.
  output logic [$clog2(FifoDepth):0] fifo_count_o,
  output logic                       overrun_o,
  output logic [15:0]                overrun_count_o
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

  logic                 fifo_full;
  logic [WordWidth-1:0] fifo_word;

  nf_fifo #(.Width(WordWidth), .Depth(FifoDepth), .CountWidth(16)) u_fifo (
    .clk_i,
    .rst_ni,
    .wr_valid_i      (rx_valid),
    .wr_data_i       ({rx_time, rx_noise, rx_brk, rx_perr, rx_ferr, rx_data}),
    .rd_ready_i      (m_ready_i),
    .clear_overrun_i,
    .rd_valid_o      (m_valid_o),
    .rd_data_o       (fifo_word),
    .rd_gap_o        (m_gap_o),
    .full_o          (fifo_full),
    .count_o         (fifo_count_o),
    .overrun_o,
    .overrun_count_o
  );

  assign m_data_o  = fifo_word[7:0];
  assign m_flags_o = fifo_word[11:8];
  assign m_time_o  = fifo_word[43:12];
  assign m_err_o   = fifo_word[8] | fifo_word[9] | fifo_word[10];

  // full_o is read through fifo_count_o; unused here.
  logic unused_full;
  assign unused_full = fifo_full;

endmodule
`default_nettype wire
