`default_nettype none
// Motor PWM generator for the turntable's H-bridge (DESIGN.md "Block contracts", nf_pwm).
//
// Centre-aligned up/down counter: cnt counts 0 .. top-1 up, holds top-1 one more clock as it
// turns, counts down to 0 and holds 0 one more clock: a period of exactly 2 top clocks,
// f_pwm = f_clk / (2 top) (20 kHz at 100 MHz with top = 2500). A period begins at the edge where
// the counter turns up at 0; period_start_o is high in its first clock (the firmware's control
// interrupt and the ADC trigger: the middle of both legs' low-side conduction).
//
// duty_i (signed, -top..+top, clamped beyond) is stored on duty_valid_i; the value stored before
// a period's first edge and cfg_top_i become the period's duty and top at that edge (a duty
// written in the first edge itself takes the period after: the write strobe is not in front of
// the threshold's subtraction, for 100 MHz on iCE40).
// Sign and magnitude: duty > 0, leg A switches (high side while cnt + |duty| >= top, i.e. 2|duty|
// clocks centred on the middle of the period) and leg B's low side is on; duty < 0 the same with
// A and B exchanged; duty = 0 both low sides on. Each leg (nf_pwm_leg) enforces the dead time.
//
// Turn-off: every gate goes to "both off" at any edge where the synchronized fault line is low,
// the fault is latched, enable_i is low or the watchdog trips or has tripped. fault_ni (asynchronous,
// active low) passes nf_sync2: low at edge k, gates off after edge k + 2 (within 3 clocks of the
// first edge that samples it low, 4 of its fall; a pulse must last a clock to be sure to be seen).
// fault_latched_o holds until fault_clear_i with the synchronized line high.
// Watchdog (cfg_watchdog_i = N, 0 off): a period start with N period starts counted since the last
// duty_valid_i (or fault_clear_i) and no write in that edge trips it: gates off after that edge,
// watchdog_o high until fault_clear_i (a trip wins over a clear in the same edge).
//
// Bit-accurate model: nf::ref::pwm::PwmCycle (refmodel/motor/pwm.hpp).
module nf_pwm (
  input  logic                                       clk_i,
  input  logic                                       rst_ni,
  input  logic        [nf_pwm_pkg::TopBits-1:0]      cfg_top_i,
  input  logic        [nf_pwm_pkg::DeadtimeBits-1:0] cfg_deadtime_i,
  input  logic signed [nf_pwm_pkg::DutyBits-1:0]     duty_i,
  input  logic                                       duty_valid_i,
  input  logic                                       enable_i,
  input  logic                                       fault_ni,
  input  logic                                       fault_clear_i,
  input  logic        [nf_pwm_pkg::WatchdogBits-1:0] cfg_watchdog_i,
  output logic                                       ah_o,
  output logic                                       al_o,
  output logic                                       bh_o,
  output logic                                       bl_o,
  output logic                                       fault_latched_o,
  output logic                                       period_start_o,
  output logic                                       watchdog_o
);

  // Widths, leg states and the minimum top: nf_pwm_pkg (refmodel/motor/pwm_consts.json).
  localparam int TW = nf_pwm_pkg::TopBits;
  localparam int DW = nf_pwm_pkg::DutyBits;
  localparam int WW = nf_pwm_pkg::WatchdogBits;
  localparam logic [TW-1:0] TopOne = 1;
  localparam logic [WW-1:0] WdOne = 1;
  localparam logic [1:0] LegOff  = nf_pwm_pkg::LegOff;
  localparam logic [1:0] LegHigh = nf_pwm_pkg::LegHigh;
  localparam logic [1:0] LegLow  = nf_pwm_pkg::LegLow;

  // ---- fault line ----
  logic fault_sync;
  nf_sync2 #(
    .Width     (1),
    .ResetValue(1'b1)
  ) u_fault_sync (
    .clk_i,
    .rst_ni,
    .d_i(fault_ni),
    .q_o(fault_sync)
  );

  // ---- registers ----
  logic        [TW-1:0] cnt_d, cnt_q;
  logic                 up_d, up_q;
  logic        [TW-1:0] top_d, top_q;     // the period's top
  logic        [TW-1:0] last_d, last_q;   // top - 1: the count's turning point going up
  logic        [TW-1:0] thr_d, thr_q;     // top - the period's |duty| clamped to top: the
                                          // switching leg is high while cnt >= thr
  logic                 neg_d, neg_q;     // the period's duty < 0: leg B switches
  logic signed [DW-1:0] pend_d, pend_q;   // shadow of duty_i
  logic                 pstart_d, pstart_q;
  logic                 sw_high_d, sw_high_q; // cnt >= thr as a register: the compare's carry
                                              // chain ends at a flop, not in the legs' next state
  logic        [WW-1:0] wd_cnt_d, wd_cnt_q;
  logic               wd_d, wd_q;
  logic               fault_d, fault_q;

  logic               wrap, kill, sw_high, wd_trip, pend_neg;
  logic signed [DW-1:0] duty_in;
  logic        [TW-1:0] top_new, thr_new;
  logic        [TW+1:0] top_less_mag, cfg_less_mag, min_less_mag;
  logic        [TW-1:0] last_new, cfg_last;  // cfg_last: cfg_top_i - 1
  logic        [TW+1:0] pend_ext;            // pend_q sign-extended to the chains' width
  logic                 top_small;
  logic                 mag_over;
  logic        [TW+1:0] cfg_zero_chk, min_zero_chk;  // top - |duty| - 1: negative iff thr_new == 0
  logic                 thr_new_zero, ge_now, ge_up, ge_down;
  logic        [1:0]    sw_want, want_a, want_b;

  // The duty the period would take. Bit selects stay outside always_comb: Icarus 11 does not take
  // constant selects there.
  assign duty_in = duty_valid_i ? duty_i : pend_q;
  assign pend_neg = pend_q[DW-1];
  assign pend_ext = {{2{pend_q[DW-1]}}, pend_q};
  assign cfg_last = cfg_top_i - TopOne;
  // The period's top, and top - min(|duty|, top) for the comparison with the count: one
  // subtraction gives both the difference and the clamp (its sign is |duty| > top). Written for
  // TopBits == DutyBits. Every chain side by side, none after another: top - |duty| as top + duty
  // or top - duty by the sign, for cfg_top_i and for MinTop, chosen by cfg_top_i < MinTop.
  assign top_small = cfg_top_i < nf_pwm_pkg::MinTop;
  assign top_new = top_small ? nf_pwm_pkg::MinTop : cfg_top_i;
  assign cfg_less_mag = pend_neg ? {2'b00, cfg_top_i} + pend_ext
                                 : {2'b00, cfg_top_i} - {2'b00, pend_q};
  assign min_less_mag = pend_neg ? {2'b00, nf_pwm_pkg::MinTop} + pend_ext
                                 : {2'b00, nf_pwm_pkg::MinTop} - {2'b00, pend_q};
  assign top_less_mag = top_small ? min_less_mag : cfg_less_mag;
  assign last_new = top_small ? nf_pwm_pkg::MinTop - TopOne : cfg_last;
  assign mag_over = top_less_mag[TW+1];
  assign thr_new = mag_over ? '0 : top_less_mag[TW-1:0];
  // thr_new == 0 (|duty| >= top) as the sign of top - |duty| - 1, a chain beside the others (no
  // zero test after one): top + ~duty for duty >= 0, (top - 1) + duty for duty < 0.
  assign cfg_zero_chk = pend_neg ? {2'b00, cfg_last} + pend_ext : {2'b00, cfg_top_i} + ~pend_ext;
  assign min_zero_chk = pend_neg ? {2'b00, nf_pwm_pkg::MinTop - TopOne} + pend_ext
                                 : {2'b00, nf_pwm_pkg::MinTop} + ~pend_ext;
  assign thr_new_zero = top_small ? min_zero_chk[TW+1] : cfg_zero_chk[TW+1];
  // The next clock's cnt >= thr, for each way the count moves (at a period's first edge the count
  // stays at 0 and the threshold is the new one).
  assign ge_now  = cnt_q >= thr_q;
  assign ge_up   = ({1'b0, cnt_q} + {1'b0, TopOne}) >= {1'b0, thr_q};
  assign ge_down = cnt_q > thr_q;

  always_comb begin
    wrap = !up_q && (cnt_q == '0);  // this edge begins a period
    pend_d = duty_in;

    // The period's modulation, taken at its first edge.
    top_d = top_q;
    last_d = last_q;
    thr_d = thr_q;
    neg_d = neg_q;
    if (wrap) begin
      top_d = top_new;
      last_d = last_new;
      thr_d = thr_new;
      neg_d = pend_neg;
    end
    pstart_d = wrap;

    // Counter: turns after top - 1 (held one more clock) and after 0 (likewise).
    cnt_d = cnt_q;
    up_d = up_q;
    if (up_q) begin
      if (cnt_q == last_q) begin  // cnt + 1 >= top, as cnt < top
        up_d = 1'b0;
      end else begin
        cnt_d = cnt_q + TopOne;
      end
    end else begin
      if (cnt_q == '0) begin
        up_d = 1'b1;
      end else begin
        cnt_d = cnt_q - TopOne;
      end
    end

    // Watchdog (a trip turns the gates off in its own edge).
    wd_trip = (cfg_watchdog_i != '0) && wrap && !duty_valid_i && (wd_cnt_q >= cfg_watchdog_i);

    // Modulation and turn-off.
    sw_high = sw_high_q;  // cnt + |duty| >= top
    if (wrap)
      sw_high_d = thr_new_zero;
    else if (up_q)
      sw_high_d = (cnt_q == last_q) ? ge_now : ge_up;
    else
      sw_high_d = ge_down;
    sw_want = sw_high ? LegHigh : LegLow;
    kill = !fault_sync || fault_q || !enable_i || wd_q || wd_trip;
    want_a = kill ? LegOff : (neg_q ? LegLow : sw_want);
    want_b = kill ? LegOff : (neg_q ? sw_want : LegLow);

    wd_cnt_d = wd_cnt_q;
    if (duty_valid_i || fault_clear_i) begin
      wd_cnt_d = '0;
    end else if (wrap && wd_cnt_q != '1) begin
      wd_cnt_d = wd_cnt_q + WdOne;
    end
    wd_d = wd_trip || (wd_q && !fault_clear_i);

    // Fault latch.
    fault_d = !fault_sync || (fault_q && !(fault_clear_i && fault_sync));
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      cnt_q <= '0;
      up_q <= 1'b0;  // counting down at 0: the first edge begins a period
      top_q <= TopOne;
      last_q <= '0;
      thr_q <= TopOne;  // top 1, duty 0
      neg_q <= 1'b0;
      pend_q <= '0;
      pstart_q <= 1'b0;
      sw_high_q <= 1'b0;  // cnt 0 < thr 1
      wd_cnt_q <= '0;
      wd_q <= 1'b0;
      fault_q <= 1'b0;
    end else begin
      cnt_q <= cnt_d;
      up_q <= up_d;
      top_q <= top_d;
      last_q <= last_d;
      thr_q <= thr_d;
      neg_q <= neg_d;
      pend_q <= pend_d;
      pstart_q <= pstart_d;
      sw_high_q <= sw_high_d;
      wd_cnt_q <= wd_cnt_d;
      wd_q <= wd_d;
      fault_q <= fault_d;
    end
  end

  nf_pwm_leg u_leg_a (
    .clk_i,
    .rst_ni,
    .want_i        (want_a),
    .cfg_deadtime_i,
    .high_o        (ah_o),
    .low_o         (al_o)
  );

  nf_pwm_leg u_leg_b (
    .clk_i,
    .rst_ni,
    .want_i        (want_b),
    .cfg_deadtime_i,
    .high_o        (bh_o),
    .low_o         (bl_o)
  );

  assign fault_latched_o = fault_q;
  assign period_start_o = pstart_q;
  assign watchdog_o = wd_q;

`ifdef FORMAL
  // Properties (docs/formal.md): proven for all time by formal.pwm (Yosys, k-induction, with the
  // legs' own: never both switches of a leg on, the dead time), and checked every clock by tb_pwm
  // (Verilator --assert). The monitors look at the ports: f_fault_q holds fault_ni of the
  // last three clocks (bit 0 the last), f_en_q enable_i and f_clear_q fault_clear_i of the last
  // clock, f_seen the period starts seen on period_start_o since the last duty write or clear,
  // this clock's included (saturating at 255; a start in the clock after a write is not counted:
  // the write's edge clears the count). NF_SELFCHECK_PWM asks the fault turn-off one clock sooner,
  // which must fail.
  logic [2:0]  f_fault_q;
  logic        f_en_q, f_clear_q, f_write_q, f_gates, f_write, f_latched_q, f_wd_q, f_kill_q;
  logic [WW-1:0] f_starts_q, f_seen;
  logic [DW:0]   f_mag;

  assign f_gates = ah_o || al_o || bh_o || bl_o;
  assign f_write = duty_valid_i || fault_clear_i;
  assign f_mag = pend_q[DW-1] ? '0 - {1'b1, pend_q} : {1'b0, pend_q};
  assign f_seen = (period_start_o && !f_write_q && f_starts_q != '1) ? f_starts_q + WdOne : f_starts_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      f_fault_q <= 3'b111;
      f_en_q <= 1'b0;
      f_clear_q <= 1'b0;
      f_write_q <= 1'b0;
      f_starts_q <= '0;
      f_latched_q <= 1'b0;
      f_wd_q <= 1'b0;
      f_kill_q <= 1'b1;
    end else begin
      f_fault_q <= {f_fault_q[1:0], fault_ni};
      f_en_q <= enable_i;
      f_clear_q <= fault_clear_i;
      f_write_q <= f_write;
      f_starts_q <= f_write ? '0 : f_seen;
      f_latched_q <= fault_latched_o;
      f_wd_q <= watchdog_o;
      f_kill_q <= kill;
    end
  end

  always @(posedge clk_i) begin
    if (rst_ni) begin
      // fault_ni low: every gate off within 3 clocks (from the third clock after the one it was
      // low in) and fault_latched_o high; latched, the gates stay off; the latch falls only after
      // fault_clear_i with the line high (synchronized: three clocks before the clear took effect).
`ifdef NF_SELFCHECK_PWM
      if (!f_fault_q[1]) assert (!f_gates);
`else
      if (!f_fault_q[2]) assert (!f_gates && fault_latched_o);
`endif
      if (fault_latched_o) assert (!f_gates);
      if (f_latched_q && !fault_latched_o) assert (f_clear_q && f_fault_q[2]);
      // enable_i low: every gate off from the next clock.
      if (!f_en_q) assert (!f_gates);
      // Watchdog: tripped, the gates are off; it trips only at a period start with cfg_watchdog_i
      // (of that edge) starts already counted since the last write and no write in it, and it does
      // trip then; it falls only after fault_clear_i.
      if (watchdog_o) assert (!f_gates);
      if (!watchdog_o && wrap && !duty_valid_i && cfg_watchdog_i != '0
          && f_seen >= cfg_watchdog_i) assert (wd_trip);
      if (wd_trip) assert (cfg_watchdog_i != '0 && !duty_valid_i && wrap && f_seen >= cfg_watchdog_i);
      if (f_wd_q && !watchdog_o) assert (f_clear_q);
      // A turn-off at one edge shows on every gate after it.
      if (f_kill_q) assert (!f_gates);
      // Duty clamp: the period's |duty| never exceeds its top (top at least 1), taken at the
      // period's first edge as min(|duty|, top): thr = top - min(|duty|, top) in 0..top.
      assert (top_q != '0 && thr_q <= top_q);
      if (wrap) assert (top_d == top_new && thr_d == top_new - ((f_mag > {1'b0, top_new}) ? top_new : f_mag[TW-1:0])
                        && neg_d == pend_q[DW-1]);
      // Induction strengthening: the counter stays below the period's top, and the watchdog's
      // count is the monitor's.
      assert (cnt_q < top_q && last_q == top_q - TopOne);
      assert (wd_cnt_q == f_seen);
      if (wrap) assert (!period_start_o);
      assert (sw_high_q == (cnt_q >= thr_q));
    end
  end
`endif

endmodule
`default_nettype wire
