`default_nettype none
// One registered iteration of a vectoring CORDIC: rotates (x, y) by -+atan(2^-Shift) towards
// y = 0 and adds the rotation to the angle z. Model: the loop body of
// nf::ref::encoder::cordic_vector (refmodel/encoder/encoder_interp.cpp).
//   y >= 0: x + (y >>> Shift), y - (x >>> Shift), z + Atan
//   y <  0: x - (y >>> Shift), y + (x >>> Shift), z - Atan
// The shifts are arithmetic (floor). Each add/subtract is one adder, b ^ {W{sub}} + sub (one LUT
// and one carry bit per bit on xc7, not an adder, a subtractor and a multiplexer).
// y shrinks as the iterations converge: the register keeps YOutWidth bits (the refmodel wraps to the
// same width; docs/encoder.md gives the bound), y_o is it sign-extended to XWidth. z wraps modulo 2^ZWidth (one signal period).
// Data registers have no reset: the valid bit beside them (in nf_cordic_vector) has one.
module nf_cordic_stage #(
  parameter int XWidth    = 24,
  parameter int YOutWidth = 24,
  parameter int ZWidth    = 20,
  parameter int Shift     = 0,
  parameter logic [ZWidth-1:0] Atan = '0
) (
  input  logic                        clk_i,
  input  logic signed [XWidth-1:0]    x_i,
  input  logic signed [XWidth-1:0]    y_i,
  input  logic        [ZWidth-1:0]    z_i,
  output logic signed [XWidth-1:0]    x_o,
  output logic signed [XWidth-1:0]    y_o,
  output logic        [ZWidth-1:0]    z_o
);

  logic                        y_neg;       // y < 0: rotate counter-clockwise
  logic signed [XWidth-1:0]    x_shift, y_shift;
  logic        [XWidth-1:0]    x_mask, x_cin;
  logic        [YOutWidth-1:0] y_mask, y_cin, y_low, x_shift_low;
  logic        [ZWidth-1:0]    z_mask, z_cin;
  logic signed [XWidth-1:0]    x_d, x_q;
  logic signed [YOutWidth-1:0] y_d, y_q;
  logic        [ZWidth-1:0]    z_d, z_q;

  assign y_neg = y_i[XWidth-1];
  assign x_shift = x_i >>> Shift;
  assign y_shift = y_i >>> Shift;
  // x: subtract when y < 0; y: subtract when y >= 0; z: subtract when y < 0.
  assign x_mask = {XWidth{y_neg}};
  assign x_cin  = {{(XWidth-1){1'b0}}, y_neg};
  assign y_mask = {YOutWidth{!y_neg}};
  assign y_cin  = {{(YOutWidth-1){1'b0}}, !y_neg};
  assign z_mask = {ZWidth{y_neg}};
  assign z_cin  = {{(ZWidth-1){1'b0}}, y_neg};
  // The new y fits YOutWidth bits, so the sum is computed on the low YOutWidth bits only.
  assign y_low = y_i[YOutWidth-1:0];
  assign x_shift_low = x_shift[YOutWidth-1:0];

  assign x_d = x_i + (y_shift ^ x_mask) + x_cin;
  assign y_d = y_low + (x_shift_low ^ y_mask) + y_cin;
  assign z_d = z_i + (Atan ^ z_mask) + z_cin;

  always_ff @(posedge clk_i) begin
    x_q <= x_d;
    y_q <= y_d;
    z_q <= z_d;
  end

  assign x_o = x_q;
  assign z_o = z_q;
  if (YOutWidth < XWidth) begin : g_extend
    assign y_o = {{(XWidth-YOutWidth){y_q[YOutWidth-1]}}, y_q};
    // The bits of x >>> Shift above YOutWidth do not reach the narrower y.
    logic unused_x_shift;
    assign unused_x_shift = ^x_shift[XWidth-1:YOutWidth];
  end else begin : g_full
    assign y_o = y_q;
  end

endmodule
`default_nettype wire
