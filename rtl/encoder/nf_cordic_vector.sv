`default_nettype none
// Iterative vectoring CORDIC: the angle atan2(sin, cos) (z, 2^20 per period, plus 8 so that
// z[19:4] is the rounded 16-bit phase) and the length of (cos, sin) times the CORDIC gain
// K = 1.64676 (x, GuardBits fraction bits) of a 17-bit signed vector. One shared stage, one
// iteration per clock: iteration 0 in the load clock (pre_i high in the clock before it), iteration
// i in the i-th clock after it, done_o in the clock after the last; the next load at the earliest
// in that clock (Iterations + 1 clocks after the last one).
// Model: nf::ref::encoder::cordic_vector (refmodel/encoder/encoder_interp.cpp).
//
// Iteration 0 takes the vector from the inputs: scaled by 2^GuardBits and, in the left half-plane
// (cos < 0), turned by half a period (z = 2^19): x and y negated by their one's complement
// (-v - 1, an inverter; the model does the same). Iteration i rotates by -+atan(2^-i):
//   y >= 0: x + (y >>> i), y - (x >>> i), z + Atan[i]
//   y <  0: x - (y >>> i), y + (x >>> i), z - Atan[i]
// The shifts are arithmetic (floor); each add/subtract is one adder, b ^ {W{sub}} + sub. The
// shifters select by a one-hot shift register, AND-OR in three LUT4 levels on iCE40 (a
// logarithmic shifter by the count has four), iteration 0's unshifted operand from the inputs one
// more term; the angle steps are bit-sliced by the count (one LUT4 per bit). The load's
// multiplexers are on the adders' direct operands, beside the shifters; its strobe is registered
// in copies (fanout).
// Widths: x <= K * sqrt(2) * 2^16 * 2^5 < 2^23 for every 17-bit input, so 24-bit x and y never
// overflow; x >= 0 (iteration 0 folds the vector into the right half-plane, each iteration adds
// |y| >>> i), so x's register and adder are 23 bits and x_o's sign bit a constant 0. The model
// wraps y after iteration i to Traits::y_bits(i) bits; that wrap never changes y in the 17-bit
// input range (tests/refmodel/encoder_accuracy_test.cpp, NarrowYRegistersNeverWrap),
// so the one y register here keeps all 24 bits.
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
  input  logic signed [InWidth-1:0] sin_i,     // read in the clock after pre_i
  input  logic signed [InWidth-1:0] cos_i,
  input  logic                      cos_neg_i, // cos_i < 0, from a register
  output logic                      done_o,    // the clock after the last iteration
  output logic signed [XyWidth-1:0] x_o,       // K * |v| * 2^GuardBits, >= 0, once done
  output logic        [ZWidth-1:0]  z_o        // angle + 8, 2^ZWidth per period, once done
);

  localparam int IterBits = $clog2(Iterations);

  // atan(2^-i) / (2 pi) * 2^20, rounded: nf_encoder_pkg::Atan (refmodel/encoder/encoder_consts.json),
  // entry i in bits [20i+19 : 20i].
  localparam logic [Iterations*ZWidth-1:0] AtanTable = nf_encoder_pkg::Atan;  // ZWidth bits an entry
  localparam logic [ZWidth-1:0] ZRound = ZWidth'(1 << (nf_encoder_pkg::AngleFracBits - 1));  // half a phase LSB

  // x >= 0 below 2^23 (widths above): its register leaves out the sign bit, always 0, so that x's
  // adder is a bit shorter and the shifted x's top bits are constant zeros for synthesis.
  logic        [XyWidth-2:0] xm_q, xm_d;  // x's magnitude bits
  logic signed [XyWidth-1:0] x_q, y_q, y_d;
  logic        [ZWidth-1:0]  z_q, z_d;
  logic        [IterBits-1:0] it_q, it_d;    // iteration of this clock (0: the load clock)
  logic        [Iterations-1:1] sh_q, sh_d;  // bit i: iteration i (none in the load clock)
  logic                      run_q, run_d;   // iterations 1 .. Iterations-1 in progress
  logic                      done_q, done_d;

  // The load strobe in copies, one per group of loads (Yosys merges equal flops unless kept).
  logic ld_a_q, ld_x_q, ld_y_q, ld_z_q;
  (* keep *) always_ff @(posedge clk_i or negedge rst_ni) if (!rst_ni) ld_a_q <= 1'b0; else ld_a_q <= pre_i;
  (* keep *) always_ff @(posedge clk_i or negedge rst_ni) if (!rst_ni) ld_x_q <= 1'b0; else ld_x_q <= pre_i;
  (* keep *) always_ff @(posedge clk_i or negedge rst_ni) if (!rst_ni) ld_y_q <= 1'b0; else ld_y_q <= pre_i;
  (* keep *) always_ff @(posedge clk_i or negedge rst_ni) if (!rst_ni) ld_z_q <= 1'b0; else ld_z_q <= pre_i;

  // The vector into iteration 0.
  logic signed [XyWidth-1:0] x0, y0, cos_ext, sin_ext;
  logic        [ZWidth-1:0]  z0;
  logic                      fold;
  assign cos_ext = {{(XyWidth-InWidth){cos_i[InWidth-1]}}, cos_i};
  assign sin_ext = {{(XyWidth-InWidth){sin_i[InWidth-1]}}, sin_i};
  assign fold = cos_neg_i;  // cos_i's sign bit, without the logic in front of it
  assign x0 = (cos_ext <<< GuardBits) ^ {XyWidth{fold}};
  assign y0 = (sin_ext <<< GuardBits) ^ {XyWidth{fold}};
  assign z0 = {fold, ZRound[ZWidth-2:0]};

  logic signed [XyWidth-1:0] xs, ys, xa, ya;
  logic        [ZWidth-1:0]  atan, za;
  logic        [XyWidth-1:0] x_mask, x_cin, y_mask, y_cin;
  logic        [ZWidth-1:0]  z_mask, z_cin;
  // The angle step of iteration it_q, bit-sliced: bit j of entry i is bit j of Atan[i].
  for (genvar j = 0; j < ZWidth; j++) begin : g_atan
    logic [Iterations-1:0] col;
    for (genvar i = 0; i < Iterations; i++) begin : g_entry
      assign col[i] = AtanTable[i*ZWidth + j];
    end
    assign atan[j] = col[it_q];
  end
  // The shifters: iteration 0's operand (y0 in the load clock), the pair terms of shifts 2k-1 and
  // 2k (bit b: two AND terms, one LUT4; shift 15 alone), ORs of three, and the last OR in the LUT
  // that also applies the add/subtract mask (the terms kept apart so that synthesis keeps the three
  // levels). Written a word at a time: the same gates as bit by bit, and a simulator evaluates a
  // term in a few word operations instead of one per bit (the Verilated top evaluates every assign
  // every clock).
  localparam int Pairs = Iterations / 2;
  // v >>> n as an unsigned word (an arithmetic shift inside an unsigned expression would be
  // logical: the expression's signedness reaches its operands).
  function automatic logic [XyWidth-1:0] asr(logic signed [XyWidth-1:0] v, int n);
    asr = v >>> n;
  endfunction
  (* keep *) logic [XyWidth-1:0] xs_a, xs_b, xs_c, ys_a, ys_b, ys_c;
  // Term k in bits [k*W +: W] (term 0: the load; term k: shifts 2k-1 and 2k).
  localparam int W = XyWidth;
  (* keep *) logic [(Pairs+1)*W-1:0] xp, yp;
  assign xp[0 +: W] = {W{ld_x_q}} & y0;  // y's adder in the load clock: x0 on the other operand
  assign yp[0 +: W] = {W{ld_y_q}} & y0;
  for (genvar k = 1; k <= Pairs; k++) begin : g_pair
    if (2 * k < Iterations) begin : g_two
      assign xp[k*W +: W] = ({W{sh_q[2*k-1]}} & asr(x_q, 2*k-1)) | ({W{sh_q[2*k]}} & asr(x_q, 2*k));
      assign yp[k*W +: W] = ({W{sh_q[2*k-1]}} & asr(y_q, 2*k-1)) | ({W{sh_q[2*k]}} & asr(y_q, 2*k));
    end else begin : g_one
      assign xp[k*W +: W] = {W{sh_q[2*k-1]}} & asr(x_q, 2*k-1);
      assign yp[k*W +: W] = {W{sh_q[2*k-1]}} & asr(y_q, 2*k-1);
    end
  end
  assign xs_a = xp[0*W +: W] | xp[1*W +: W] | xp[2*W +: W];
  assign xs_b = xp[3*W +: W] | xp[4*W +: W] | xp[5*W +: W];
  assign xs_c = xp[6*W +: W] | xp[7*W +: W] | xp[8*W +: W];
  assign ys_a = yp[0*W +: W] | yp[1*W +: W] | yp[2*W +: W];
  assign ys_b = yp[3*W +: W] | yp[4*W +: W] | yp[5*W +: W];
  assign ys_c = yp[6*W +: W] | yp[7*W +: W] | yp[8*W +: W];
  assign xs = xs_a | xs_b | xs_c;
  assign ys = ys_a | ys_b | ys_c;
  // In the load clock y's adder takes y0 through the shifter's load term and x0, with the
  // subtraction's inversion, on its direct operand: y0 - x0 = y0 + ~x0 + 1. Both operands of both
  // adders are then three LUT levels from flops (x0 is the saturation of a register, inverted).
  // The direction (y < 0), one LUT from flops, in a copy per adder (fanout).
  (* keep *) logic y_neg_x, y_neg_y, y_neg_z;
  assign y_neg_x = ld_x_q ? (sin_i[InWidth-1] ^ fold) : y_q[XyWidth-1];
  assign y_neg_y = ld_y_q ? (sin_i[InWidth-1] ^ fold) : y_q[XyWidth-1];
  assign y_neg_z = ld_z_q ? (sin_i[InWidth-1] ^ fold) : y_q[XyWidth-1];
  assign xa = ld_a_q ? x0 : x_q;
  assign ya = ld_a_q ? (x0 ^ {XyWidth{!y_neg_y}}) : y_q;
  assign za = ld_z_q ? z0 : z_q;
  // x: subtract when y < 0; y: subtract when y >= 0; z: subtract when y < 0.
  assign x_mask = {XyWidth{y_neg_x}};
  assign x_cin  = {{(XyWidth-1){1'b0}}, y_neg_x};
  (* keep *) logic y_sub;  // one signal: with the three OR terms, one LUT4 per operand bit
  assign y_sub = !ld_y_q && !y_q[XyWidth-1];  // = !y_neg_y outside the load clock
  assign y_mask = {XyWidth{y_sub}};
  assign y_cin  = {{(XyWidth-1){1'b0}}, !y_neg_y};
  assign z_mask = {ZWidth{y_neg_z}};
  assign z_cin  = {{(ZWidth-1){1'b0}}, y_neg_z};

  logic [Iterations-1:1] sh_next;
  logic        [XyWidth-2:0] x_sum;
  logic signed [XyWidth-1:0] y_sum;
  logic        [ZWidth-1:0]  z_sum;
  assign sh_next = {sh_q[Iterations-2:1], ld_a_q};
  assign x_sum = (XyWidth - 1)'(xa + (ys ^ x_mask) + x_cin);
  assign y_sum = ya + (xs ^ y_mask) + y_cin;
  assign z_sum = za + (atan ^ z_mask) + z_cin;

  always_comb begin
    xm_d = xm_q;
    y_d = y_q;
    z_d = z_q;
    it_d = it_q;
    sh_d = sh_q;
    run_d = run_q;
    done_d = 1'b0;
    if (run_q || ld_a_q) begin
      xm_d = x_sum;
      y_d = y_sum;
      z_d = z_sum;
      it_d = it_q + 1'b1;
      sh_d = sh_next;
      run_d = (it_q != IterBits'(Iterations - 1));
      done_d = (it_q == IterBits'(Iterations - 1));
    end
  end

  always_ff @(posedge clk_i) begin
    xm_q <= xm_d;
    y_q <= y_d;
    z_q <= z_d;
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

  assign x_q    = {1'b0, xm_q};
  assign done_o = done_q;
  assign x_o = x_q;
  assign z_o = z_q;

endmodule
`default_nettype wire
