`default_nettype none
// FPGA watchdog (sys.wdog_*): expires when the firmware has not kicked it for cfg_timeout_i
// milliseconds (0 = off). A kick is a write of nf_top_pkg::WdogKick to sys.wdog_kick (kick_i is the
// register's one-clock write strobe, kick_data_i its data; any other value is ignored). A kick
// restarts the count from zero (the millisecond prescaler too, so the timeout is exact to one
// microsecond).
// expired_o is sticky: it stays high from the expiry until the next valid kick; it feeds the
// w1c bit sys.wdog_status.expired, which the firmware can therefore clear only after kicking.
// With cfg_timeout_i = 0 the count is held at zero (expired_o keeps its value).
// Model: nf::ref::top::Watchdog (refmodel/top/watchdog.hpp).
module nf_watchdog #(
  parameter int UsPerMs = nf_top_pkg::UsPerMs
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        us_tick_i,
  input  logic [15:0] cfg_timeout_i,
  input  logic        kick_i,
  input  logic [15:0] kick_data_i,
  output logic        expired_o
);

  localparam logic [15:0] KickValue = nf_top_pkg::WdogKick;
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

`ifdef FORMAL
  // Properties (docs/formal.md): proven for all time by formal.watchdog (Yosys, k-induction) with
  // the real UsPerMs, and checked every clock under Verilator --assert by tb_watchdog. The monitor
  // counts us_tick_i since the last valid kick (a write of WdogKick), reset or clock with the watchdog
  // off: f_us_q up to the last clock, f_us this clock's included (saturating at 2^27 - 1).
  // NF_SELFCHECK_WATCHDOG asks for one tick more before the expiry, which must fail.
  localparam logic [26:0] FSat = 27'h7FF_FFFF;
  logic [26:0] f_us_q, f_us, f_need;
  logic        f_restart, f_expired_q, f_kick_q;

  assign f_restart = (kick_i && kick_data_i == KickValue) || (cfg_timeout_i == 16'd0);
  assign f_us = (f_us_q == FSat) ? FSat : f_us_q + {26'd0, us_tick_i};
  assign f_need = 27'(UsPerMs) * {11'd0, cfg_timeout_i};

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      f_us_q <= 27'd0;
      f_expired_q <= 1'b0;
      f_kick_q <= 1'b0;
    end else begin
      f_us_q <= f_restart ? 27'd0 : f_us;
      f_expired_q <= expired_o;
      f_kick_q <= kick_i && kick_data_i == KickValue;
    end
  end

  always @(posedge clk_i) begin
    if (rst_ni) begin
      // Expiry only after the programmed time without a kick: cfg_timeout_i ms of us_tick_i (the
      // timeout of the expiring clock) since the last kick; and always then, at the tick that
      // completes it. A kick wins over the expiry in the same clock.
      if (!expired_q && expired_d) begin
`ifdef NF_SELFCHECK_WATCHDOG
        assert (!f_restart && f_us > f_need);
`else
        assert (!f_restart && f_us >= f_need);
`endif
      end
      if (!expired_q && !f_restart && f_us >= f_need) assert (expired_d);
      // The expiry is sticky until a kick.
      if (f_expired_q && !expired_o) assert (f_kick_q);
      // Induction strengthening: running, the counters are the monitor's count of ticks.
      assert ({1'b0, us_q} < (UsWidth + 1)'(UsPerMs));
      if (!expired_q) assert (f_us_q == 27'(UsPerMs) * {11'd0, ms_q} + {{(27 - UsWidth){1'b0}}, us_q});
    end
  end
`endif

endmodule
`default_nettype wire
