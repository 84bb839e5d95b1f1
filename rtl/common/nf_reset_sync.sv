`default_nettype none
// Reset synchronizer: the board's asynchronous active-low reset asserts every register at once
// (asynchronously) and is released synchronously, two clocks after rst_ni rises, so every
// flip-flop of the clock domain leaves reset in the same clock (DESIGN.md "FPGA conventions":
// done once, at the top). rst_no feeds every rst_ni of the design.
module nf_reset_sync (
  input  logic clk_i,
  input  logic rst_ni,
  output logic rst_no
);

  (* ASYNC_REG = "TRUE" *) logic [1:0] sync_q;
  logic [1:0] sync_d;

  assign sync_d = {sync_q[0], 1'b1};

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      sync_q <= 2'b00;
    end else begin
      sync_q <= sync_d;
    end
  end

  assign rst_no = sync_q[1];

endmodule
`default_nettype wire
