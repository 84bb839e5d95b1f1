`default_nettype none
// Offset, gain and first-order quadrature correction of the sin/cos samples, four clocks.
// Model: nf::ref::encoder::correct (refmodel/encoder/encoder_interp.cpp).
//   edge 1: d = sample - offset (17 bits), p = d * gain (33 bits)       [offset and gain of edge 1]
//   edge 2: sin_g, cos_g = sat17(round(p / 2^14))                       -> tap_* (the statistics)
//   edge 3: q = quad * sin_g (33 bits)                                   [quad of edge 1, carried]
//   edge 4: sin_o = sin_g, cos_o = sat17(cos_g - round(q / 2^15))
// Every configuration input acts on the sample that enters with it (the refmodel's rule), so
// cfg_quad_i is carried for the two clocks until it is used.
module nf_encoder_correct (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               valid_i,
  input  logic               index_i,
  input  logic signed [15:0] sin_i,
  input  logic signed [15:0] cos_i,
  input  logic signed [15:0] cfg_sin_offset_i,
  input  logic signed [15:0] cfg_cos_offset_i,
  input  logic        [15:0] cfg_sin_gain_i,    // Q2.14
  input  logic        [15:0] cfg_cos_gain_i,
  input  logic signed [15:0] cfg_quad_i,        // Q1.15
  // After offset and gain (edge 2), for the statistics.
  output logic               tap_valid_o,
  output logic signed [16:0] tap_sin_o,
  output logic signed [16:0] tap_cos_o,
  // After the quadrature correction (edge 4): the CORDIC input.
  output logic               valid_o,
  output logic               index_o,
  output logic signed [16:0] sin_o,
  output logic signed [16:0] cos_o
);

  // Saturate a signed value to 17 bits.
  function automatic logic signed [16:0] sat17_19(logic signed [18:0] v);
    if (v > 19'sd65535) begin
      sat17_19 = 17'sd65535;
    end else if (v < -19'sd65536) begin
      sat17_19 = -17'sd65536;
    end else begin
      sat17_19 = v[16:0];
    end
  endfunction

  // ---- edge 1: offset and gain ----
  logic signed [16:0] sin_d1, cos_d1;
  logic signed [32:0] sin_p_d, cos_p_d, sin_p_q, cos_p_q;
  always_comb begin
    sin_d1 = 17'(sin_i) - 17'(cfg_sin_offset_i);
    cos_d1 = 17'(cos_i) - 17'(cfg_cos_offset_i);
    sin_p_d = 33'(sin_d1) * $signed({17'b0, cfg_sin_gain_i});
    cos_p_d = 33'(cos_d1) * $signed({17'b0, cfg_cos_gain_i});
  end

  // ---- edge 2: round to input units and saturate ----
  logic signed [16:0] sin_g_d, cos_g_d, sin_g_q, cos_g_q;
  logic signed [32:0] sin_r, cos_r;
  // (continuous assignments: Icarus does not take constant part-selects inside always_comb)
  assign sin_r = (sin_p_q + 33'sd8192) >>> 14;
  assign cos_r = (cos_p_q + 33'sd8192) >>> 14;
  assign sin_g_d = sat17_19(sin_r[18:0]);
  assign cos_g_d = sat17_19(cos_r[18:0]);

  // ---- edge 3: quadrature product ----
  logic signed [32:0] quad_p_d, quad_p_q;
  logic signed [16:0] sin_g3_q, cos_g3_q;
  logic signed [15:0] quad1_q, quad2_q;
  always_comb begin
    quad_p_d = 33'(quad2_q) * 33'(sin_g_q);
  end

  // ---- edge 4: subtract and saturate ----
  logic signed [32:0] quad_r;
  logic signed [18:0] cos_c;
  logic signed [16:0] sin_o_d, cos_o_d, sin_o_q, cos_o_q;
  assign quad_r = (quad_p_q + 33'sd16384) >>> 15;
  assign cos_c = 19'(cos_g3_q) - quad_r[18:0];
  assign sin_o_d = sin_g3_q;
  assign cos_o_d = sat17_19(cos_c);

  // Data registers: no reset (the valid bits below have one).
  always_ff @(posedge clk_i) begin
    sin_p_q  <= sin_p_d;
    cos_p_q  <= cos_p_d;
    quad1_q  <= cfg_quad_i;
    sin_g_q  <= sin_g_d;
    cos_g_q  <= cos_g_d;
    quad2_q  <= quad1_q;
    quad_p_q <= quad_p_d;
    sin_g3_q <= sin_g_q;
    cos_g3_q <= cos_g_q;
    sin_o_q  <= sin_o_d;
    cos_o_q  <= cos_o_d;
  end

  // Valid (reset) and index (data) beside the four stages.
  logic [3:0] valid_q, index_q;
  nf_valid_pipe #(
    .Depth(4)
  ) u_valid_pipe (
    .clk_i,
    .rst_ni,
    .valid_i,
    .side_i (index_i),
    .valid_o(valid_q),
    .side_o (index_q)
  );

  assign tap_valid_o = valid_q[1];
  assign tap_sin_o   = sin_g_q;
  assign tap_cos_o   = cos_g_q;
  assign valid_o     = valid_q[3];
  assign index_o     = index_q[3];
  assign sin_o       = sin_o_q;
  assign cos_o       = cos_o_q;

  // Bits above the 19 a rounded product can occupy (|p| < 2^32 before the shift of 14; |q| <= 2^31
  // before the shift of 15) are sign copies; the pipe's inner stages are only passed along.
  logic unused_bits;
  assign unused_bits = ^{sin_r[32:19], cos_r[32:19], quad_r[32:19], valid_q[2], valid_q[0], index_q[2:0]};

endmodule
`default_nettype wire
