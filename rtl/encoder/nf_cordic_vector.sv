`default_nettype none
// Pipelined vectoring CORDIC: the angle atan2(sin, cos) (z, 2^20 per period) and the length of
// (cos, sin) times the CORDIC gain K = 1.64676 (x, GuardBits fraction bits) of a 17-bit signed
// vector, one vector per clock, Iterations clocks of latency.
// Model: nf::ref::encoder::cordic_vector (refmodel/encoder/encoder_interp.cpp), before its final
// rounding of z to the 16-bit phase (done by the consumer, nf_encoder_track).
//
// Before the first iteration, a vector in the left half-plane (cos < 0) is turned by half a period,
// z = 2^19: x and y are negated by their one's complement (-v - 1 in units of 2^-GuardBits, an
// inverter instead of a carry chain; the model does the same). Iterations i = 0 .. Iterations-1
// then cover +-99.9 deg, more than the +-90 deg left.
// Widths: x <= K * sqrt(2) * 2^16 * 2^5 < 2^23 for every 17-bit input, so 24-bit x and y never
// overflow (tests/refmodel/encoder_accuracy_test.cpp, WholeSeventeenBitRangeDoesNotOverflow).
module nf_cordic_vector #(
  parameter int InWidth    = 17,
  parameter int GuardBits  = 5,
  parameter int XyWidth    = 24,
  parameter int ZWidth     = 20,
  parameter int Iterations = 16
) (
  input  logic                      clk_i,
  input  logic                      rst_ni,
  input  logic                      valid_i,
  input  logic                      index_i,   // carried along with the vector
  input  logic signed [InWidth-1:0] sin_i,
  input  logic signed [InWidth-1:0] cos_i,
  output logic                      valid_o,
  output logic                      index_o,
  output logic signed [XyWidth-1:0] x_o,      // K * |v| * 2^GuardBits, >= 0
  output logic        [ZWidth-1:0]  z_o       // angle, 2^ZWidth per period
);

  // atan(2^-i) / (2 pi) * 2^20, rounded (nf::ref::encoder::Traits::kAtan).
  function automatic logic [ZWidth-1:0] atan_step(int i);
    logic [19:0] a;
    case (i)
      0:  a = 20'd131072;
      1:  a = 20'd77376;
      2:  a = 20'd40884;
      3:  a = 20'd20753;
      4:  a = 20'd10417;
      5:  a = 20'd5213;
      6:  a = 20'd2607;
      7:  a = 20'd1304;
      8:  a = 20'd652;
      9:  a = 20'd326;
      10: a = 20'd163;
      11: a = 20'd81;
      12: a = 20'd41;
      13: a = 20'd20;
      14: a = 20'd10;
      15: a = 20'd5;
      default: a = 20'd0;
    endcase
    atan_step = a[ZWidth-1:0];
  endfunction

  // Width of y after iteration i: |y| < x * tan(atan(2^-i)) < 2^(23-i) (the residual angle after
  // iteration i is below atan(2^-i), x < 2^23), plus one bit of margin: 25 - i bits, at most XyWidth
  // (nf::ref::encoder::Traits::y_bits).
  function automatic int y_width(int i);
    y_width = (25 - i > XyWidth) ? XyWidth : 25 - i;
  endfunction

  // The vector into iteration 0: scaled by 2^GuardBits, folded into the right half-plane.
  logic signed [XyWidth-1:0] x0, y0;
  logic        [ZWidth-1:0]  z0;
  logic                      fold;
  logic signed [XyWidth-1:0] cos_ext, sin_ext;
  assign cos_ext = {{(XyWidth-InWidth){cos_i[InWidth-1]}}, cos_i};
  assign sin_ext = {{(XyWidth-InWidth){sin_i[InWidth-1]}}, sin_i};
  always_comb begin
    fold = cos_i < 0;
    x0 = cos_ext <<< GuardBits;
    y0 = sin_ext <<< GuardBits;
    z0 = '0;
    if (fold) begin
      x0 = ~x0;
      y0 = ~y0;
      z0 = {1'b1, {(ZWidth-1){1'b0}}};
    end
  end

  // Stage i takes slice i of x_w, y_w, z_w and drives slice i+1 (flat vectors: Yosys 0.23 reads no
  // packed multidimensional arrays).
  logic [(Iterations+1)*XyWidth-1:0] x_w, y_w;
  logic [(Iterations+1)*ZWidth-1:0]  z_w;
  assign x_w[XyWidth-1:0] = x0;
  assign y_w[XyWidth-1:0] = y0;
  assign z_w[ZWidth-1:0]  = z0;

  for (genvar i = 0; i < Iterations; i++) begin : g_stage
    nf_cordic_stage #(
      .XWidth   (XyWidth),
      .YOutWidth(y_width(i)),
      .ZWidth   (ZWidth),
      .Shift    (i),
      .Atan     (atan_step(i))
    ) u_stage (
      .clk_i,
      .x_i(x_w[i*XyWidth +: XyWidth]),
      .y_i(y_w[i*XyWidth +: XyWidth]),
      .z_i(z_w[i*ZWidth +: ZWidth]),
      .x_o(x_w[(i+1)*XyWidth +: XyWidth]),
      .y_o(y_w[(i+1)*XyWidth +: XyWidth]),
      .z_o(z_w[(i+1)*ZWidth +: ZWidth])
    );
  end

  // Valid (reset) and index (data, no reset) travel beside the vector.
  logic [Iterations-1:0] valid_d, valid_q, index_d, index_q;
  always_comb begin
    valid_d = valid_q << 1;
    index_d = index_q << 1;
    valid_d[0] = valid_i;
    index_d[0] = index_i;
  end
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= '0;
    end else begin
      valid_q <= valid_d;
    end
  end
  always_ff @(posedge clk_i) begin
    index_q <= index_d;
  end

  assign valid_o = valid_q[Iterations-1];
  assign index_o = index_q[Iterations-1];
  assign x_o = x_w[Iterations*XyWidth +: XyWidth];
  assign z_o = z_w[Iterations*ZWidth +: ZWidth];

  // y after the last iteration is the residual, not an output.
  logic unused_y;
  assign unused_y = ^y_w[Iterations*XyWidth +: XyWidth];

endmodule
`default_nettype wire
