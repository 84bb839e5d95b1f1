`default_nettype none
// One H-bridge leg's gates with dead time: a three-state machine (high side on, low side on, both
// off) that only ever goes through "both off", and leaves it only after max(cfg_deadtime_i, 1)
// clocks in it (the value of cfg_deadtime_i at the leaving edge). So the two switches are never on
// together, and every switch turn-on follows at least that many clocks with both off.
// want_i is what the modulator asks for (LegOff when the gates are forced off); the gates are the
// state register itself (decoded from two flops that never change together: glitch free).
// Model: nf::ref::pwm::leg_next (refmodel/motor/pwm.cpp).
module nf_pwm_leg (
  input  logic                                       clk_i,
  input  logic                                       rst_ni,
  input  logic        [1:0]                          want_i,           // LegOff, LegHigh or LegLow
  input  logic        [nf_pwm_pkg::DeadtimeBits-1:0] cfg_deadtime_i,
  output logic                                       high_o,
  output logic                                       low_o
);

  // The leg states and the minimum dead time: nf_pwm_pkg (refmodel/motor/pwm_consts.json).
  localparam logic [1:0] LegOff  = nf_pwm_pkg::LegOff;
  localparam logic [1:0] LegHigh = nf_pwm_pkg::LegHigh;
  localparam logic [1:0] LegLow  = nf_pwm_pkg::LegLow;

  logic [1:0] state_d, state_q;
  localparam int DtW = nf_pwm_pkg::DeadtimeBits;
  localparam logic [DtW-1:0] DtOne = 1;

  // Clocks shown "both off" so far (saturating), valid in LegOff: its next value is taken from
  // the present state alone (1 after a clock with a switch on, whether or not the leg turns off),
  // so that it does not wait on want_i and the dead-time decision.
  logic [DtW-1:0] off_d, off_q;
  logic           dead_done;      // off_q >= max(cfg_deadtime_i, MinDeadtime)

  // Two compares side by side rather than the max and then a compare: one carry chain deep.
  assign dead_done = (off_q >= cfg_deadtime_i) && (off_q >= nf_pwm_pkg::MinDeadtime);

  always_comb begin
    state_d = state_q;
    // A plain case: Icarus 11 does not take `unique case` ("sorry"); the default covers 2'b11.
    case (state_q)
      LegOff: begin
        if (want_i != LegOff && dead_done) state_d = want_i;
      end
      LegHigh, LegLow: begin
        if (want_i != state_q) state_d = LegOff;  // a switch always turns off first
      end
      default: state_d = LegOff;  // 2'b11 is unreachable; should it appear, both gates go off
    endcase
    if (state_q != LegOff) begin
      off_d = DtOne;
    end else begin
      off_d = (off_q == '1) ? off_q : off_q + DtOne;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q <= LegOff;
      off_q <= '0;
    end else begin
      state_q <= state_d;
      off_q <= off_d;
    end
  end

  assign high_o = (state_q == LegHigh);
  assign low_o = (state_q == LegLow);

`ifdef FORMAL
  // Properties (docs/formal.md): proven for all time by formal.pwm (Yosys, k-induction), and
  // checked every clock under Verilator --assert by tb_pwm. Written from the gates alone:
  // f_off_q counts the clocks this leg has shown both gates off, up to the last one (saturating),
  // f_dead_q is the last clock's max(cfg_deadtime_i, 1).
  logic [DtW-1:0] f_off_q, f_off_d, f_dead_q, f_dead;
  logic       f_on;

  assign f_on = high_o || low_o;
  assign f_dead = (cfg_deadtime_i < nf_pwm_pkg::MinDeadtime) ? nf_pwm_pkg::MinDeadtime : cfg_deadtime_i;
  assign f_off_d = f_on ? '0 : ((f_off_q == '1) ? f_off_q : f_off_q + DtOne);

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      f_off_q <= '0;
      f_dead_q <= DtOne;
    end else begin
      f_off_q <= f_off_d;
      f_dead_q <= f_dead;
    end
  end

  always @(posedge clk_i) begin
    if (rst_ni) begin
      // Never both switches of the leg on.
      assert (!(high_o && low_o));
      // A switch turns on only after at least max(cfg_deadtime_i, 1) clocks with both off (the
      // value of the turn-on edge). NF_SELFCHECK_PWM_LEG asks one clock more, which must fail.
`ifdef NF_SELFCHECK_PWM_LEG
      if (f_on && f_off_q != '0) assert (f_off_q > f_dead_q);
`else
      if (f_on && f_off_q != '0) assert (f_off_q >= f_dead_q);
`endif
      // Induction strengthening: the state is one of the three, and the leg's own count of
      // clocks off never runs ahead of the one seen on the gates.
      assert (state_q != 2'b11);
      if (state_q == LegOff) assert (off_q <= f_off_q + 8'd1 || f_off_q == 8'hFF);
    end
  end
`endif

endmodule
`default_nettype wire
