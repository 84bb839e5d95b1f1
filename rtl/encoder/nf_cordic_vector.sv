`default_nettype none
// Iterative vectoring CORDIC: the angle atan2(sin, cos) (z, 2^20 per period, plus 8 so that
// z[19:4] is the rounded 16-bit phase) and the length of (cos, sin) times the CORDIC gain
// K = 1.64676 (x, GuardBits fraction bits) of a 17-bit signed vector. One shared stage, one
// iteration per clock: iteration 0 in the load clock (pre_i high in the clock before it), iteration
// i in the i-th clock after it, done_o in the clock after the last; the next load at the earliest
// in that clock (Iterations + 1 clocks after the last one).
// Model: nf::ref::encoder::cordic_vector (refmodel/encoder/encoder_interp.cpp).
//
// Inputs: sin_i from the pre_i clock to the load clock; cos_i and cos_neg_i in the load clock, and
// cos_i 0 in every other clock (nf_encoder_correct: a register cleared after it), so that it can be
// ORed into an operand without a load strobe.
// Iteration 0 takes the vector from the inputs: scaled by 2^GuardBits and, in the left half-plane
// (cos < 0: fold), turned by half a period (z = 2^19): x and y negated by their one's complement
// (-v - 1, an inverter; the model does the same). Iteration i rotates by -+atan(2^-i):
//   y >= 0: x + (y >>> i), y - (x >>> i), z + Atan[i]
//   y <  0: x - (y >>> i), y + (x >>> i), z - Atan[i]
// The shifts are arithmetic (floor); each add/subtract is one adder, b ^ {W{sub}} + sub.
//
// The datapath is arranged so that no adder operand is more than two LUT4 levels from a flop and
// nothing but the carry chain lies between (the iteration's loop was three levels and a chain):
//   - y is kept scaled: w_q = y_{i+1} << i after iteration i. Then (y_{i+1} << (i+1)) is w_q << 1
//     (wiring) and y's step becomes w' = (w << 1) -+ (x & ~(2^i - 1)): the shifted x is x with its
//     low i bits cleared (x >= 0, so that is the floor), one AND with a thermometer mask m_q. y's
//     adder has no shifter: both operands are one LUT level from flops.
//   - x's operand y_i >>> i = w_q >>> (2i - 1) still needs a shifter by 16 amounts. Its first level
//     (pair terms: shifts of two iterations ANDed with the next iteration's one-hot bit and ORed) is
//     computed from y's adder output and registered (p_q), so x's operand is the two OR levels left,
//     the mask XOR in the second. Both loops (x -> y -> p -> x and y -> y) are then at most two LUT
//     levels and a carry chain per clock (and p's level after y's chain).
//   - The load: iteration 0's operands are registers too. lb_q (x's operand y0 with its direction
//     applied, S ^ sign(S) with S = sin << GuardBits: the fold cancels) and sub_q (y's subtract flag)
//     are set in the pre_i clock from sin_i; m_q is 0 in the load clock, so that y's operand
//     (x & m) | C ^ sub is C ^ !sign(sin) = x0 ^ sub0 then, and C = cos << GuardBits is 0 after.
// Widths: x <= K * sqrt(2) * 2^16 * 2^5 < 2^23 for every 17-bit input, so 24-bit x and y never
// overflow; x >= 0 (iteration 0 folds the vector into the right half-plane, each iteration adds
// |y| >>> i), so x's register and adder are 23 bits and x_o's sign bit a constant 0. w: in vectoring
// |y_{i+1}| <= x_i * 2^-i plus at most i + 1 from the floors, so |w| < 4.88e6 + 16 * 2^14 < 2^23
// (x < K sqrt(2) 2^21 = 4.88e6): 25 bits signed hold w << 1 (the largest |w| over 5e6 inputs,
// extremes and back-to-back samples included, is 4.95e6). The model wraps y after
// iteration i to Traits::y_bits(i) bits; that wrap never changes y in the 17-bit input range
// (tests/refmodel/encoder_accuracy_test.cpp, NarrowYRegistersNeverWrap), so w keeps every bit.
// x_o and z_o are the working registers: they hold the final x and z from done_o until the next
// load's edge; x_o shows every iteration's x before (nf_encoder_mag reads x after iteration 10).
// Data registers have no reset.
module nf_cordic_vector #(
  parameter int InWidth    = nf_encoder_pkg::CorrectedBits,
  parameter int GuardBits  = nf_encoder_pkg::GuardBits,
  parameter int XyWidth    = nf_encoder_pkg::CordicBits,
  parameter int ZWidth     = nf_encoder_pkg::AngleBits,
  parameter int Iterations = nf_encoder_pkg::Iterations
) (
  input  logic                      clk_i,
  input  logic                      rst_ni,
  input  logic                      pre_i,     // iteration 0 in the next clock
  input  logic signed [InWidth-1:0] sin_i,     // in the pre_i clock and the load clock
  input  logic signed [InWidth-1:0] cos_i,     // in the load clock, 0 in every other
  input  logic                      cos_neg_i, // cos_i < 0, from a register, in the load clock
  output logic                      done_o,    // the clock after the last iteration
  output logic signed [XyWidth-1:0] x_o,       // K * |v| * 2^GuardBits, >= 0, once done
  output logic        [ZWidth-1:0]  z_o        // angle + 8, 2^ZWidth per period, once done
);

  localparam int IterBits = $clog2(Iterations);
  localparam int XmW = XyWidth - 1;  // x's magnitude bits (x >= 0)
  localparam int WW  = XyWidth + 1;  // w = y << i (widths above)
  localparam int Pairs = Iterations / 2;

  // atan(2^-i) / (2 pi) * 2^20, rounded: nf_encoder_pkg::Atan (refmodel/encoder/encoder_consts.json),
  // entry i in bits [20i+19 : 20i].
  localparam logic [Iterations*ZWidth-1:0] AtanTable = nf_encoder_pkg::Atan;  // ZWidth bits an entry
  localparam logic [ZWidth-1:0] ZRound = ZWidth'(1 << (nf_encoder_pkg::AngleFracBits - 1));  // half a phase LSB

  logic        [XmW-1:0]      xm_q, xm_d, m_q, m_d;  // x's magnitude; y's mask of x (bits >= i)
  logic signed [WW-1:0]       w_q, w_d;              // y_{i+1} << i after iteration i
  logic        [ZWidth-1:0]   z_q, z_d;
  logic        [XmW-1:0]      lb_q, lb_d;            // iteration 0's x operand, in the load clock only
  logic        [Pairs*XmW-1:0] p_q, p_d;             // x's shifter, first level, for this clock
  logic        [XmW-1:0]      e_q, e_d;              // bits of x's operand that are y's sign (below)
  logic                       sub_q, sub_d;          // y's adder subtracts (y >= 0)
  logic        [IterBits-1:0] it_q, it_d;            // iteration of this clock (0: the load clock)
  logic        [Iterations-1:1] sh_q, sh_d;          // bit i: iteration i (none in the load clock)
  logic                       run_q, run_d;          // iterations 1 .. Iterations-1 in progress
  logic                       done_q, done_d;

  // The load strobe in copies, one per group of loads (Yosys merges equal flops unless kept).
  logic ld_a_q, ld_x_q, ld_y_q, ld_z_q;
  (* keep *) always_ff @(posedge clk_i or negedge rst_ni) if (!rst_ni) ld_a_q <= 1'b0; else ld_a_q <= pre_i;
  (* keep *) always_ff @(posedge clk_i or negedge rst_ni) if (!rst_ni) ld_x_q <= 1'b0; else ld_x_q <= pre_i;
  (* keep *) always_ff @(posedge clk_i or negedge rst_ni) if (!rst_ni) ld_y_q <= 1'b0; else ld_y_q <= pre_i;
  (* keep *) always_ff @(posedge clk_i or negedge rst_ni) if (!rst_ni) ld_z_q <= 1'b0; else ld_z_q <= pre_i;

  // The inputs scaled: S, C = sin, cos << GuardBits, sign-extended.
  logic signed [WW-1:0] s_ext, c_ext;
  logic                 fold, s_neg;
  assign s_ext = WW'(sin_i) <<< GuardBits;
  assign c_ext = WW'(cos_i) <<< GuardBits;
  assign fold  = cos_neg_i;
  assign s_neg = sin_i[InWidth-1];

  // The direction of this clock's iteration (y < 0): y0 = S ^ fold in the load clock, w's sign
  // after. One LUT from flops, in a copy per adder (fanout; y's adder has its own below).
  (* keep *) logic neg_x, neg_z;
  assign neg_x = ld_x_q ? (s_neg ^ fold) : w_q[WW-1];
  assign neg_z = ld_z_q ? (s_neg ^ fold) : w_q[WW-1];

  // ---- x: x + (y >>> i) or x - (y >>> i); iteration 0: x0 + (y0 ^ neg0) with x0 = C ^ fold ----
  // x's adder is XmW bits (x's result is below 2^23), so are its operands: (y >>> i) ^ {neg} and
  // the rest modulo 2^23. The operand: the pair terms of the last clock and the load's lb_q, ORed
  // in two levels, the direction's XOR in the second (not in the load clock: lb_q has it). The
  // bits of y >>> i at and above y's sign (b + 2i - 1 >= WW - 1 in w) are all the sign, and sign ^
  // neg = 0: the pair terms leave them 0 and the XOR skips them (e_q), so that w's sign bit does
  // not fan out into the shifter. Written a word at a time: the same gates as bit by bit, and a
  // simulator evaluates a term in a few word operations.
  localparam int W = XmW;
  (* keep *) logic [W-1:0] xb_a, xb_b, xb_c, x_mask;
  (* keep *) logic         w_sign_q;  // w's sign, a copy for x_mask's fanout
  logic [W-1:0] xb, xa;
  assign xb_a = lb_q | p_q[0*W +: W] | p_q[1*W +: W];
  assign xb_b = p_q[2*W +: W] | p_q[3*W +: W] | p_q[4*W +: W];
  assign xb_c = p_q[5*W +: W] | p_q[6*W +: W] | p_q[7*W +: W];
  assign x_mask = {W{!ld_x_q && w_sign_q}} & ~e_q;
  assign xb = (xb_a | xb_b | xb_c) ^ x_mask;
  assign xa = ld_a_q ? W'(c_ext ^ {WW{fold}}) : xm_q;
  logic [XmW-1:0] x_sum;
  assign x_sum = xa + xb + W'(neg_x);

  // ---- y, scaled: w' = (w << 1) -+ (x & m); iteration 0: y0 + (x0 ^ sub0) ----
  // sub0 = !(sign(S) ^ fold); x0 ^ sub0 = C ^ !sign(S) (the fold cancels), which is the operand
  // ((x & m) | C) ^ sub_q with m_q = 0 and sub_q = !sign(S) in the load clock; C is 0 after it.
  logic [WW-1:0] wa, wb, xm_ext, m_ext;
  logic signed [WW-1:0] w_sum;
  assign xm_ext = WW'(xm_q);
  assign m_ext  = WW'(m_q);
  assign wa = ld_y_q ? (s_ext ^ {WW{fold}}) : {w_q[WW-2:0], 1'b0};
  assign wb = ((xm_ext & m_ext) | c_ext) ^ {WW{sub_q}};
  // The carry-in !neg: outside the load clock !sign(w) = sub_q, so the one LUT in front of the
  // chain reads the load strobe, the load's sign and sub_q's copy (not w's widely read sign bit).
  (* keep *) logic cin_w_q;
  logic cin_w;
  assign cin_w = ld_y_q ? !(s_neg ^ fold) : cin_w_q;
  assign w_sum = wa + wb + WW'(cin_w);

  // ---- z ----
  logic [ZWidth-1:0] atan, za, z_sum;
  // The angle step of iteration it_q, bit-sliced: bit j of entry i is bit j of Atan[i].
  for (genvar j = 0; j < ZWidth; j++) begin : g_atan
    logic [Iterations-1:0] col;
    for (genvar i = 0; i < Iterations; i++) begin : g_entry
      assign col[i] = AtanTable[i*ZWidth + j];
    end
    assign atan[j] = col[it_q];
  end
  assign za = ld_z_q ? {fold, ZRound[ZWidth-2:0]} : z_q;
  assign z_sum = za + (atan ^ {ZWidth{neg_z}}) + ZWidth'(neg_z);

  // ---- The next clock's x operand, first level: y_{j} >>> j = w >>> (2j - 1) for the next
  // iteration j, from w_sum (the w of that clock). Pair k: iterations 2k+1 and 2k+2. ----
  logic [Iterations-1:1] sh_next;
  assign sh_next = {sh_q[Iterations-2:1], ld_a_q};
  // (w >>> n) below w's sign bit: bits b with b + n < WW - 1, the rest 0 (see e_q).
  function automatic logic [W-1:0] wsr(logic [WW-2:0] below_sign, int n);
    wsr = W'(below_sign >> n);
  endfunction
  logic [WW-2:0] w_low;
  assign w_low = w_sum[WW-2:0];
  for (genvar k = 0; k < Pairs; k++) begin : g_pair
    if (2 * k + 2 < Iterations) begin : g_two
      assign p_d[k*W +: W] = ({W{sh_next[2*k+1]}} & wsr(w_low, 4*k+1)) |
                             ({W{sh_next[2*k+2]}} & wsr(w_low, 4*k+3));
    end else begin : g_one
      assign p_d[k*W +: W] = {W{sh_next[2*k+1]}} & wsr(w_low, 4*k+1);
    end
  end
  // iteration 0's x operand and y's subtract flag are set in the pre_i clock (sin_i is there).
  assign lb_d = pre_i ? W'(s_ext ^ {WW{s_neg}}) : '0;
  // e for iteration j (shift n = 2j - 1): bits b >= WW - 1 - n; iteration 1 has none below W.
  localparam int EStep = 2;
  logic [XmW-1:0] e_next;
  assign e_next = {{EStep{1'b1}}, e_q[XmW-1:EStep]};

  // (Continuous assignments: Icarus takes no constant part-selects inside always_comb.)
  localparam logic [XmW-1:0] MaskIter1 = {{(XmW-1){1'b1}}, 1'b0};  // bits >= 1
  logic [XmW-1:0] m_shl;
  logic           w_sum_pos;
  assign m_shl = {m_q[XmW-2:0], 1'b0};
  assign w_sum_pos = !w_sum[WW-1];

  always_comb begin
    xm_d = xm_q;
    w_d = w_q;
    z_d = z_q;
    m_d = m_q;
    e_d = e_q;
    // y's subtract flag: !sign(w) of the next clock. Not held when idle (it is set again in the
    // pre_i clock before it is used): three inputs, one LUT after w's carry chain.
    sub_d = w_sum_pos;
    it_d = it_q;
    sh_d = sh_q;
    run_d = run_q;
    done_d = 1'b0;
    if (run_q || ld_a_q) begin
      xm_d = x_sum;
      w_d = w_sum;
      z_d = z_sum;
      m_d = ld_a_q ? MaskIter1 : m_shl;
      e_d = ld_a_q ? '0 : e_next;
      it_d = it_q + 1'b1;
      sh_d = sh_next;
      run_d = (it_q != IterBits'(Iterations - 1));
      done_d = (it_q == IterBits'(Iterations - 1));
    end
    if (pre_i) begin  // the load clock's masks and y's subtract flag
      m_d = '0;
      e_d = '0;
      sub_d = !s_neg;
    end
  end

  always_ff @(posedge clk_i) begin
    xm_q <= xm_d;
    w_q <= w_d;
    z_q <= z_d;
    m_q <= m_d;
    e_q <= e_d;
    sub_q <= sub_d;
    w_sign_q <= w_sum[WW-1];  // = w_q's sign in every clock that reads it (after an iteration)
    cin_w_q <= w_sum_pos;     // = sub_q outside the load clock
    lb_q <= lb_d;
    p_q <= p_d;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      it_q   <= '0;
      sh_q   <= '0;
      run_q  <= 1'b0;
      done_q <= 1'b0;
    end else begin
      it_q   <= it_d;
      sh_q   <= sh_d;
      run_q  <= run_d;
      done_q <= done_d;
    end
  end

  assign done_o = done_q;
  assign x_o = {1'b0, xm_q};
  assign z_o = z_q;

endmodule
`default_nettype wire
