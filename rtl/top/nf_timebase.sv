`default_nettype none
// The FPGA's timestamp counter: a free-running 32-bit count of microseconds since reset (wraps
// after 71.6 minutes), the time every received byte and frame carries and sys.time reads.
// A prescaler divides the clock by ClkPerUs (100 at the core board's 100 MHz); us_tick_o is high
// in the clock after each increment of time_o (the watchdog's time base).
// Model: nf::ref::top::Timebase (refmodel/top/timebase.hpp).
module nf_timebase #(
  parameter int ClkPerUs = nf_top_pkg::ClkPerUs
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

`ifdef FORMAL
  // Properties (docs/formal.md): proven for all time by formal.timebase (Yosys, k-induction), the
  // 32-bit wrap included, which no simulation reaches (4.3x10^11 clocks); checked every clock by
  // tb_timebase (Verilator --assert). f_time_q: time_o in the last clock; f_since_q: clocks since
  // time_o last moved (or since reset), up to ClkPerUs.
  // NF_SELFCHECK_TIMEBASE claims one clock more between increments, which must fail.
  logic [31:0] f_time_q;
  logic [7:0]  f_since_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      f_time_q <= 32'd0;
      f_since_q <= 8'd0;
    end else begin
      f_time_q <= time_o;
      f_since_q <= (time_o != f_time_q) ? 8'd1 : f_since_q + 8'd1;
    end
  end

  always @(posedge clk_i) begin
    if (rst_ni) begin
      // time_o only ever moves by one (modulo 2^32: 0xFFFFFFFF is followed by 0), ClkPerUs clocks
      // after its last move (after reset: ClkPerUs clocks after it); us_tick_o is high exactly in
      // the clock of each move.
      assert (time_o == f_time_q || time_o == f_time_q + 32'd1);
      assert (us_tick_o == (time_o != f_time_q));
`ifdef NF_SELFCHECK_TIMEBASE
      if (us_tick_o) assert ({24'd0, f_since_q} == ClkPerUs + 1);
`else
      if (us_tick_o) assert ({24'd0, f_since_q} == ClkPerUs);
`endif
      // Induction strengthening: the prescaler stays below ClkPerUs and counts the clocks since the
      // last move.
      assert ({1'b0, pre_q} < (PreWidth + 1)'(ClkPerUs));
      assert ({24'd0, f_since_q} == {{(32 - PreWidth){1'b0}}, pre_q} + (us_tick_o ? ClkPerUs : 0));
    end
  end
`endif

endmodule
`default_nettype wire
