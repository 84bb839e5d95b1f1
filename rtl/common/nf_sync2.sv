`default_nettype none
// Two-flop synchronizer: every asynchronous input (serial lines, index mark, fault lines) passes one
// before any logic sees it (DESIGN.md "FPGA conventions"). q_o follows d_i two clocks later; after a
// reset both stages hold ResetValue (1 for an idle-high UART line or an active-low fault input).
// Model: nf::ref::DelayLine<2> (refmodel/common/delay_line.hpp).
module nf_sync2 #(
  parameter int Width = 1,
  parameter logic [Width-1:0] ResetValue = '0
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic [Width-1:0] d_i,
  output logic [Width-1:0] q_o
);

  (* ASYNC_REG = "TRUE" *) logic [Width-1:0] meta_q;
  (* ASYNC_REG = "TRUE" *) logic [Width-1:0] sync_q;
  logic [Width-1:0] meta_d, sync_d;

  always_comb begin
    meta_d = d_i;
    sync_d = meta_q;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      meta_q <= ResetValue;
      sync_q <= ResetValue;
    end else begin
      meta_q <= meta_d;
      sync_q <= sync_d;
    end
  end

  assign q_o = sync_q;

endmodule
`default_nettype wire
