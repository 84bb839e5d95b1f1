`default_nettype none
// The magnitude from the CORDIC's x on one shift-add accumulator:
//   magnitude = sat16(round(x * InvGain / 2^22)) = sat16(floor((x * 39797 + 2^20) / 2^21))
// Model: nf::ref::encoder::magnitude (refmodel/encoder/encoder_interp.cpp).
//
// It starts before the CORDIC ends, on x_11 (x after iteration 10): every later iteration adds
// e_i = |y_i >>> i| to x, and the model's y widths (y_i within 26 - i bits) bound the five of them
// to 8 + 2 + 1 + 1 + 1 = 13, so x = x_11 + n with 0 <= n <= 13 and n = (x - x_11) mod 16 is in the
// low four bits alone. Then x * 39797 = x_11 * 39797 + n * 39797. The strobes are the places of
// the schedule (nf_encoder_interp), one clock each:
//   load_i (x_i is x_11):          acc <- x_11, and x_11 kept         (39797 in CSD:
//   then 1 clock:                  acc <- 4 acc + x_11                 2^15 + 2^13 - 2^10 - 2^7
//   then 3 clocks:                 acc <- 8 acc - x_11                 - 2^4 + 2^2 + 1, Horner)
//   then 2 clocks:                 acc <- 4 acc + x_11
//   final_i (x_i is the last x):   c <- 2^20 + n * 39797               (during the Horner steps)
//   sat_i:                         mag_o <- sat16((acc + c) >> 21) (the sum registered)
// The accumulator's operands are one LUT4 level from flops (one-hot step strobes registered from
// the strobe before), the final sum has an adder of its own. acc < 2^39 throughout (x < 2^23).
// 39797 = InvGain / 2 = 79594 / 2: the steps above are for that constant
// (refmodel/encoder/encoder_consts.json); a new InvGain needs new steps.
// mag_o holds its value until the next sat_i. Data registers only, no reset.
module nf_encoder_mag #(
  parameter int XyWidth = nf_encoder_pkg::CordicBits
) (
  input  logic                                    clk_i,
  input  logic                                    load_i,
  input  logic                                    final_i,
  input  logic                                    sat_i,
  input  logic signed [XyWidth-1:0]               x_i,
  output logic [nf_encoder_pkg::MagnitudeBits-1:0] mag_o
);

  localparam int MagW = nf_encoder_pkg::MagnitudeBits;
  // The accumulator and the remainder table are sized for the package's 24-bit CORDIC x and
  // 16-bit magnitude (docs/encoder.md).
  localparam int AccW = 39;
  localparam int HalfGain = 32'(nf_encoder_pkg::InvGain) / 2;  // 39797
  localparam int MagShift = nf_encoder_pkg::InvGainFracBits + nf_encoder_pkg::GuardBits - 1;  // 21

  // 2^20 + n * 39797 for n = 0..15, bit-sliced: bit b of entry n is bit b * 16 + n, so that each
  // bit is a 16-bit constant indexed by n (one LUT4).
  localparam int CW = 21;
  function automatic logic [16*CW-1:0] c_table_of(int entries);
    logic [16*CW-1:0] t;
    logic [CW-1:0] c;
    t = '0;
    for (int n = 0; n < entries; n++) begin
      c = CW'((1 << (MagShift - 1)) + n * HalfGain);
      for (int b = 0; b < CW; b++) begin
        t[b*entries + n] = c[b];
      end
    end
    c_table_of = t;
  endfunction
  localparam logic [16*CW-1:0] CTable = c_table_of(16);

  logic [AccW-1:0] acc_q, acc_d, a_op, b_op, sum;
  logic            cin;
  logic [XyWidth-2:0] x11_q, x11_d;  // x >= 0: the sign bit is 0
  logic [CW-1:0]   c_q, c_d;         // 2^20 + n * 39797, from the clock of final_i
  logic [CW-1:0]   c_new;
  logic [3:0]      n_new;

  logic [XyWidth-2:0] x_u;
  assign x_u = x_i[XyWidth-2:0];
  assign n_new = x_u[3:0] - x11_q[3:0];

  for (genvar b = 0; b < CW; b++) begin : g_c
    localparam logic [15:0] Bit = CTable[b*16 +: 16];
    assign c_new[b] = Bit[n_new];
  end

  // The step strobes, one-hot, from a shift register started by load_i: step k in the clock
  // after load_i + k - 1 (k = 1..6): 4a + x, then 8a - x three times, then 4a + x twice.
  logic [5:0] step_q, step_d;
  logic       sel4_q, sel4_d, sel8_q, sel8_d;
  assign step_d = {step_q[4:0], load_i};
  assign sel4_d = step_d[0] | step_d[4] | step_d[5];
  assign sel8_d = step_d[1] | step_d[2] | step_d[3];
  logic [AccW-1:0] x11_ext, x_ext;
  assign x11_ext = AccW'(x11_q);
  assign x_ext = AccW'(x_u);
  assign a_op = ({AccW{sel8_q}} & (acc_q << 3)) | ({AccW{sel4_q}} & (acc_q << 2));
  assign b_op = load_i ? x_ext : (x11_ext ^ {AccW{sel8_q}});
  assign cin = sel8_q;
  assign sum = a_op + b_op + AccW'(cin);

  logic [AccW:0] total;
  assign total = {1'b0, acc_q} + (AccW+1)'(c_q);

  // The sum's bits 36:21 and whether it reaches 2^37 are registered; the saturation is applied
  // after the register (a data path: as a synchronous set it would be routed as a global net).
  logic [AccW-MagShift:0] mag_full;
  logic over_q, over_d;
  logic [MagW-1:0] raw_q, raw_d;
  assign mag_full = total[AccW:MagShift];
  logic [MagW-1:0] mag_low;
  logic mag_high;
  assign mag_low = mag_full[MagW-1:0];
  assign mag_high = |mag_full[AccW-MagShift:MagW];

  always_comb begin
    acc_d = acc_q;
    x11_d = x11_q;
    c_d = c_q;
    raw_d = raw_q;
    over_d = over_q;
    if (load_i || sel4_q || sel8_q) acc_d = sum;
    if (load_i) x11_d = x_u;
    if (final_i) c_d = c_new;
    if (sat_i) begin
      raw_d = mag_low;
      over_d = mag_high;
    end
  end

  always_ff @(posedge clk_i) begin
    acc_q  <= acc_d;
    x11_q  <= x11_d;
    c_q    <= c_d;
    raw_q  <= raw_d;
    over_q <= over_d;
    step_q <= step_d;
    sel4_q <= sel4_d;
    sel8_q <= sel8_d;
  end

  assign mag_o = over_q ? '1 : raw_q;

  // total's low MagShift bits are below the magnitude's LSB; x's sign bit is 0; the last step's
  // place only ends the shift register.
  logic unused_bits;
  assign unused_bits = ^{total[MagShift-1:0], x_i[XyWidth-1], step_q[5]};

endmodule
`default_nettype wire
