`default_nettype none
// FPGA watchdog (sys.wdog_*): expires when the firmware has not kicked it for cfg_timeout_i
// milliseconds (0 = off). A kick is a write of 0xA5C3 to sys.wdog_kick (kick_i is the register's
// one-clock write strobe, kick_data_i its data; any other value is ignored). A kick restarts the
// count from zero (the millisecond prescaler too, so the timeout is exact to one microsecond).
// expired_o is sticky: it stays high from the expiry until the next valid kick; it feeds the
// w1c bit sys.wdog_status.expired, which the firmware can therefore clear only after kicking.
// With cfg_timeout_i = 0 the count is held at zero (expired_o keeps its value).
// Model: nf::ref::top::Watchdog (refmodel/top/watchdog.hpp).
module nf_watchdog #(
  parameter int UsPerMs = 1000
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        us_tick_i,
  input  logic [15:0] cfg_timeout_i,
  input  logic        kick_i,
  input  logic [15:0] kick_data_i,
  output logic        expired_o
);

  localparam logic [15:0] KickValue = 16'hA5C3;
  localparam int UsWidth = $clog2(UsPerMs);
  localparam logic [UsWidth-1:0] UsLast = UsWidth'(UsPerMs - 1);

  logic [UsWidth-1:0] us_q, us_d;
  logic [15:0]        ms_q, ms_d;
  logic               expired_q, expired_d;
  logic               kick, off, ms_tick;

  assign kick    = kick_i && (kick_data_i == KickValue);
  assign off     = (cfg_timeout_i == 16'd0);
  assign ms_tick = us_tick_i && (us_q == UsLast);

  always_comb begin
    us_d      = us_q;
    ms_d      = ms_q;
    expired_d = expired_q;
    if (kick || off) begin
      us_d = '0;
      ms_d = '0;
      if (kick) expired_d = 1'b0;
    end else if (!expired_q) begin
      if (us_tick_i) us_d = (us_q == UsLast) ? '0 : us_q + 1'b1;
      if (ms_tick) ms_d = ms_q + 16'd1;
      // The count reaching the timeout (or a timeout lowered below it) is the expiry; it stops there.
      if (ms_d >= cfg_timeout_i) expired_d = 1'b1;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      us_q      <= '0;
      ms_q      <= '0;
      expired_q <= 1'b0;
    end else begin
      us_q      <= us_d;
      ms_q      <= ms_d;
      expired_q <= expired_d;
    end
  end

  assign expired_o = expired_q;

endmodule
`default_nettype wire
