`default_nettype none
// The output port (tx.*): a transmit FIFO (nf_fifo) in front of nf_uart_tx. The DSP writes bytes
// with tx.data (wr_i, one clock); a byte written while the FIFO is full is dropped and sets
// dropped_o (nf_fifo's overrun: sticky until clear_dropped_i), so none is lost silently. The
// transmitter takes the next byte as soon as it is idle. empty_o: no byte waiting (the line may
// still be sending one: busy_o).
// Model: nf::ref::top::TxPort (refmodel/top/tx_port.hpp).
module nf_tx_port #(
  parameter int Depth = nf_top_pkg::TxFifoBytes
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic [23:0] cfg_baud_inc_i,
  input  logic [1:0]  cfg_parity_i,
  input  logic        cfg_stop2_i,
  input  logic        wr_i,
  input  logic [7:0]  wr_data_i,
  input  logic        clear_dropped_i,
  output logic        txd_o,
  output logic [7:0]  free_o,
  output logic        busy_o,
  output logic        empty_o,
  output logic        dropped_o
);

  localparam int CountW = $clog2(Depth) + 1;
  localparam logic [CountW-1:0] DepthW = CountW'(Depth);

  logic              f_valid, f_ready, f_gap, f_full;
  logic [7:0]        f_data;
  logic [CountW-1:0] count, free;
  logic [15:0]       drop_count;

  nf_fifo #(.Width(8), .Depth(Depth), .CountWidth(16)) u_fifo (
    .clk_i,
    .rst_ni,
    .wr_valid_i      (wr_i),
    .wr_data_i       (wr_data_i),
    .rd_ready_i      (f_ready),
    .clear_overrun_i (clear_dropped_i),
    .rd_valid_o      (f_valid),
    .rd_data_o       (f_data),
    .rd_gap_o        (f_gap),
    .full_o          (f_full),
    .count_o         (count),
    .overrun_o       (dropped_o),
    .overrun_count_o (drop_count)
  );

  nf_uart_tx u_tx (
    .clk_i,
    .rst_ni,
    .cfg_baud_inc_i,
    .cfg_parity_i,
    .cfg_stop2_i,
    .s_valid_i (f_valid),
    .s_data_i  (f_data),
    .s_ready_o (f_ready),
    .txd_o,
    .busy_o
  );

  assign free    = DepthW - count;
  assign free_o  = 8'(free);
  assign empty_o = (count == '0);

  // The gap bit and the drop count are not in the register map (status.dropped is the flag).
  logic unused;
  assign unused = ^{f_gap, f_full, drop_count};

endmodule
`default_nettype wire
