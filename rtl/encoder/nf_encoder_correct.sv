`default_nettype none
// Offset, gain and first-order quadrature correction of the sin/cos samples on shift-add
// multipliers: twelve clock edges per sample, no multiplier array.
// Model: nf::ref::encoder::correct (refmodel/encoder/encoder_interp.cpp); docs/encoder.md gives the
// schedule and the derivations below.
//
// The caller's phase bits ph_i[k] are high in the clock after edge E_k of the sample taken at
// edge E0 (load_i). Per channel two accumulators take one radix-4 Booth digit each per clock:
//   gain, d = sample - offset (17 bits), g unsigned 16 bits, Booth digits k = 0..8 (digit 8 = g[15]):
//     lo: L <- 2^13 at E0, L <- (L + d * digit_k) >>> 2 at E1..E4 (k = 0..3)  floor((2^13 + ..)/2^8)
//     hi: H <- g[15] ? d : 0 at E0, H <- 4 H + d * digit_k at E1..E4 (k = 7..4)
//     E5: S = L + H, E6: sin_g = sat17(S >>> 6) = sat17(round(d * g / 2^14)): the statistics' tap
//   quadrature, on the sin channel's accumulators, q = quad * sin_g (Booth digits k = 0..7):
//     lo: L <- 2^14 - 1 at E6, L <- (L - sin_g * digit_k) >>> 2 at E7..E10 (k = 0..3)
//     hi: H <- 2 cos_g - sin_g * digit_7 at E7, H <- 4 H - sin_g * digit_k at E8..E10 (k = 6..4)
//     E11: S = L + H; cos_c = sat17(S >>> 7) = sat17(cos_g - round(q / 2^15)) after it
// (L + H is exact up to the low bits shifted out of L, which cannot change the floor.) Every
// configuration input is taken at E0, with the sample. The data registers have no reset.
module nf_encoder_correct (
  input  logic                                         clk_i,
  input  logic                                         load_i,     // E0: take sample and configuration
  input  logic        [10:0]                           ph_i,       // ph_i[k]: the clock after edge E_k
  input  logic signed [nf_encoder_pkg::InputBits-1:0]     sin_i,
  input  logic signed [nf_encoder_pkg::InputBits-1:0]     cos_i,
  input  logic signed [nf_encoder_pkg::InputBits-1:0]     cfg_sin_offset_i,
  input  logic signed [nf_encoder_pkg::InputBits-1:0]     cfg_cos_offset_i,
  input  logic        [nf_encoder_pkg::GainFracBits+1:0]  cfg_sin_gain_i,    // Q2.14
  input  logic        [nf_encoder_pkg::GainFracBits+1:0]  cfg_cos_gain_i,
  input  logic signed [nf_encoder_pkg::QuadFracBits:0]    cfg_quad_i,        // Q1.15
  // After E6 to the next load: the offset- and gain-corrected pair (the statistics take it).
  output logic signed [nf_encoder_pkg::CorrectedBits-1:0] tap_sin_o,
  output logic signed [nf_encoder_pkg::CorrectedBits-1:0] tap_cos_o,
  // sin_o = sin_g after E6 to the next load; cos_o = the quadrature-corrected cos in the clock
  // after E11 only, 0 in every other (the CORDIC takes them at E12; its pre clock reads sin_o).
  output logic signed [nf_encoder_pkg::CorrectedBits-1:0] sin_o,
  output logic signed [nf_encoder_pkg::CorrectedBits-1:0] cos_o,
  output logic                                         cos_neg_o   // cos_o < 0 (with cos_o), a register
);

  // The schedule below (radix-4 Booth, two digits a clock over a 16-bit gain) and its widths are
  // written for nf_encoder_pkg's 16-bit samples and gains and 17-bit corrected values.
  localparam int LoW = 20;  // |L + pp| < 2^18
  localparam int HiW = 26;  // |H| <= 2^25 at every step (docs/encoder.md)

  // Saturate a 20-bit value to 17 bits: it fits when bits 19..16 are equal (sign tests, no
  // comparator carry chain).
  function automatic logic signed [16:0] sat17_20(logic signed [19:0] v);
    if (!v[19] && (|v[18:16])) begin
      sat17_20 = 17'sd65535;
    end else if (v[19] && !(&v[18:16])) begin
      sat17_20 = -17'sd65536;
    end else begin
      sat17_20 = v[16:0];
    end
  endfunction

  // Booth digit (b2 b1 b0) = (b[2k+1], b[2k], b[2k-1]) decoded: {neg, two, one}; negate turns
  // the digit's sign (the quadrature pass subtracts). Registered the clock before its step, so the
  // partial product is two LUT levels from flops: ((one & m) | (two & 2m)) ^ neg, plus neg as the
  // adder's carry-in.
  function automatic logic [2:0] booth_code(logic [2:0] b, logic negate);
    logic one, two, neg;
    one = b[1] ^ b[0];
    two = (b[2] & ~b[1] & ~b[0]) | (~b[2] & b[1] & b[0]);
    neg = (b[2] & ~(b[1] & b[0])) ^ negate;
    booth_code = {neg, two, one};
  endfunction
  function automatic logic [LoW-2:0] booth_pp(logic [2:0] code, logic signed [16:0] m);
    logic signed [18:0] m1, m2;
    m1 = 19'(m);
    m2 = 19'(m) <<< 1;
    booth_pp = ((m1 & {19{code[0]}}) | (m2 & {19{code[1]}})) ^ {19{code[2]}};
  endfunction

  logic signed [16:0] ds_q, ds_d, dc_q, dc_d;    // d, then sin_g / cos_g, then (cos) cos_c
  logic        [15:0] gs_q, gs_d, gc_q, gc_d;    // sin gain, then quad; cos gain
  logic signed [15:0] quad_q, quad_d;
  logic signed [LoW-1:0] ls_q, ls_d, lc_q, lc_d;
  logic signed [HiW-1:0] hs_q, hs_d, hc_q, hc_d;

  logic signed [16:0] sin_d0, cos_d0;  // sample - offset
  assign sin_d0 = 17'(sin_i) - 17'(cfg_sin_offset_i);
  assign cos_d0 = 17'(cos_i) - 17'(cfg_cos_offset_i);

  // Step j = 0..3 of a four-digit pass (gain: ph 0..3, quadrature: ph 6..9); the digit codes of
  // the next clock's step (j_next) are registered in this one: from the configuration inputs in
  // the load clock, from quad_q at E6 (ph 5), from gs_q/gc_q otherwise.
  logic [1:0] j_next;
  logic gain_done, gain_sat, quad_done;
  logic gain_step, quad_step, quad_first, quad_next;
  assign j_next = {ph_i[1] | ph_i[2] | ph_i[7] | ph_i[8], ph_i[0] | ph_i[2] | ph_i[6] | ph_i[8]};
  assign gain_step = |ph_i[3:0];
  assign quad_step = |ph_i[9:6];
  assign quad_first = ph_i[6];
  assign quad_next = |ph_i[8:5];

  // The digits of step j: low pass k = j, high pass k = 7 - j.
  function automatic logic [2:0] digit_lo(logic [15:0] g, logic [1:0] jj);
    logic [16:0] gx;
    gx = {g, 1'b0};  // b[-1] = 0
    digit_lo = gx[2*jj +: 3];
  endfunction
  function automatic logic [2:0] digit_hi(logic [15:0] g, logic [1:0] jj);
    logic [16:0] gx;
    gx = {g, 1'b0};
    digit_hi = gx[(14 - 2*jj) +: 3];  // bits 15-2j, 14-2j, 13-2j of g (gx[i] = g[i-1])
  endfunction

  logic [15:0] src_s, src_c;
  logic [1:0]  j_src;
  logic [2:0]  cls_q, cls_d, chs_q, chs_d, clc_q, clc_d, chc_q, chc_d;  // {neg, two, one}
  assign src_s = load_i ? cfg_sin_gain_i : (gain_sat ? quad_q : gs_q);
  assign src_c = load_i ? cfg_cos_gain_i : gc_q;
  assign j_src = (load_i || gain_sat) ? 2'd0 : j_next;
  assign cls_d = booth_code(digit_lo(src_s, j_src), quad_next);
  assign chs_d = booth_code(digit_hi(src_s, j_src), quad_next);
  assign clc_d = booth_code(digit_lo(src_c, j_src), 1'b0);
  assign chc_d = booth_code(digit_hi(src_c, j_src), 1'b0);
  always_ff @(posedge clk_i) begin
    cls_q <= cls_d;
    chs_q <= chs_d;
    clc_q <= clc_d;
    chc_q <= chc_d;
  end

  // Adders: lo = L + pp (then >>> 2), hi = A + pp with A = 4 H (or 2 cos_g at the first
  // quadrature step), combine = L + H.
  logic signed [LoW-1:0] ls_sum, lc_sum;
  logic signed [HiW-1:0] hs_sum, hc_sum, hs_a, cs_sum, cc_sum;
  logic [LoW-2:0] pls, plc;
  logic [LoW-2:0] phs, phc;
  assign pls = booth_pp(cls_q, ds_q);
  assign phs = booth_pp(chs_q, ds_q);
  assign plc = booth_pp(clc_q, dc_q);
  assign phc = booth_pp(chc_q, dc_q);
  assign hs_a = quad_first ? (HiW'(dc_q) <<< 1) : (hs_q <<< 2);
  assign ls_sum = ls_q + LoW'($signed(pls)) + LoW'(cls_q[2]);
  assign lc_sum = lc_q + LoW'($signed(plc)) + LoW'(clc_q[2]);
  assign hs_sum = hs_a + HiW'($signed(phs)) + HiW'(chs_q[2]);
  assign hc_sum = (hc_q <<< 2) + HiW'($signed(phc)) + HiW'(chc_q[2]);
  assign cs_sum = HiW'(ls_q) + hs_q;
  assign cc_sum = HiW'(lc_q) + hc_q;

  // The gain pass's combined sums are registered as they are (E5) and saturated from the register
  // at E6; the quadrature-corrected cos is saturated in its own clock and registered (E11), so
  // that the CORDIC's load operands come from flops. (Continuous assignments: Icarus takes no
  // constant part-selects inside always_comb.)
  logic signed [19:0] sg_raw_q, sg_raw_d, cg_raw_q, cg_raw_d, cq_raw;
  logic signed [16:0] sin_g, cos_g, cos_c_q, cos_c_d;
  logic signed [HiW-1:0] hs_load, hc_load;
  assign hs_load = cfg_sin_gain_i[15] ? HiW'(sin_d0) : '0;  // Booth digit 8 of the gain
  assign hc_load = cfg_cos_gain_i[15] ? HiW'(cos_d0) : '0;
  assign gain_done = ph_i[4];
  assign gain_sat = ph_i[5];
  assign quad_done = ph_i[10];
  assign sg_raw_d = gain_done ? cs_sum[25:6] : sg_raw_q;
  assign cg_raw_d = gain_done ? cc_sum[25:6] : cg_raw_q;
  assign cq_raw = {cs_sum[25], cs_sum[25:7]};
  // cos_c is saturated before its register, which holds it for the CORDIC's load clock only and is
  // 0 in every other (the CORDIC ORs it into an operand without a load strobe).
  assign cos_c_d = quad_done ? sat17_20(cq_raw) : '0;
  assign sin_g = sat17_20(sg_raw_q);
  assign cos_g = sat17_20(cg_raw_q);

  always_comb begin
    ds_d = ds_q;
    dc_d = dc_q;
    gs_d = gs_q;
    gc_d = gc_q;
    quad_d = quad_q;
    ls_d = ls_q;
    lc_d = lc_q;
    hs_d = hs_q;
    hc_d = hc_q;
    if (load_i) begin
      ds_d = sin_d0;
      dc_d = cos_d0;
      gs_d = cfg_sin_gain_i;
      gc_d = cfg_cos_gain_i;
      quad_d = cfg_quad_i;
      ls_d = LoW'(8192);
      lc_d = LoW'(8192);
      hs_d = hs_load;
      hc_d = hc_load;
    end
    if (gain_step || quad_step) begin
      ls_d = ls_sum >>> 2;
      hs_d = hs_sum;
    end
    if (gain_step) begin
      lc_d = lc_sum >>> 2;
      hc_d = hc_sum;
    end
    if (gain_sat) begin  // E6: the gain results; the quadrature pass is set up
      ds_d = sin_g;
      dc_d = cos_g;
      gs_d = quad_q;
      ls_d = LoW'(16383);
    end
  end

  always_ff @(posedge clk_i) begin
    ds_q   <= ds_d;
    dc_q   <= dc_d;
    gs_q   <= gs_d;
    gc_q   <= gc_d;
    quad_q <= quad_d;
    ls_q   <= ls_d;
    lc_q   <= lc_d;
    hs_q   <= hs_d;
    hc_q   <= hc_d;
    sg_raw_q <= sg_raw_d;
    cg_raw_q <= cg_raw_d;
    cos_c_q  <= cos_c_d;
  end

  assign tap_sin_o = ds_q;
  assign tap_cos_o = dc_q;
  assign sin_o = ds_q;
  assign cos_o = cos_c_q;
  assign cos_neg_o = cos_c_q[16];

  // The low six bits of the combined sums (seven for cos_c) are below the result's LSB.
  logic unused_bits;
  assign unused_bits = ^{cs_sum[5:0], cc_sum[5:0]};

endmodule
`default_nettype wire
