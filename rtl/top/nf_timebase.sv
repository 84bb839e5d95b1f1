`default_nettype none
// The FPGA's timestamp counter: a free-running 32-bit count of microseconds since reset (wraps
// after 71.6 minutes), the time every received byte and frame carries and sys.time reads.
// A prescaler divides the clock by ClkPerUs (100 at the core board's 100 MHz); us_tick_o is high
// in the clock after each increment of time_o (the watchdog's time base).
// Model: nf::ref::top::Timebase (refmodel/top/timebase.hpp).
module nf_timebase #(
  parameter int ClkPerUs = 100
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  output logic [31:0] time_o,
  output logic        us_tick_o
);

  localparam int PreWidth = $clog2(ClkPerUs);
  localparam logic [PreWidth-1:0] PreLast = PreWidth'(ClkPerUs - 1);

  logic [PreWidth-1:0] pre_q, pre_d;
  logic [31:0]         time_q, time_d;
  logic                tick_q, tick_d;

  always_comb begin
    tick_d = (pre_q == PreLast);
    pre_d  = tick_d ? '0 : pre_q + 1'b1;
    time_d = tick_d ? time_q + 32'd1 : time_q;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      pre_q  <= '0;
      time_q <= '0;
      tick_q <= 1'b0;
    end else begin
      pre_q  <= pre_d;
      time_q <= time_d;
      tick_q <= tick_d;
    end
  end

  assign time_o    = time_q;
  assign us_tick_o = tick_q;

endmodule
`default_nettype wire
