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
// z is not accumulated in the first ZStages iterations: they carry their rotation directions (one
// bit each, plus the fold), and in the clock of iteration ZStages-1 a table of the 2^(ZStages+1)
// exact sums (one 6-input function per z bit, no carry chain) gives the z that enters iteration
// ZStages. Same z, bit for bit, fewer registers and adders.
module nf_cordic_vector #(
  parameter int InWidth    = nf_encoder_pkg::CorrectedBits,
  parameter int GuardBits  = nf_encoder_pkg::GuardBits,
  parameter int XyWidth    = nf_encoder_pkg::CordicBits,
  parameter int ZWidth     = nf_encoder_pkg::AngleBits,
  parameter int Iterations = nf_encoder_pkg::Iterations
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

  // atan(2^-i) / (2 pi) * 2^20, rounded: nf_encoder_pkg::Atan (refmodel/encoder/encoder_consts.json),
  // entry i in bits [20i+19 : 20i]. (A table, not a function: Icarus evaluates no constant function
  // that calls another function, and the z table below needs it.)
  localparam logic [nf_encoder_pkg::Iterations*20-1:0] AtanTable = nf_encoder_pkg::Atan;

  // Width of y after iteration i: |y| < x * tan(atan(2^-i)) < 2^(23-i) (the residual angle after
  // iteration i is below atan(2^-i), x < 2^23), plus one bit of margin: YBitsFirst - i = 25 - i
  // bits, at most XyWidth (nf::ref::encoder::Traits::y_bits).
  localparam int YBitsFirst = nf_encoder_pkg::YBitsFirst;
  function automatic int y_width(int i);
    y_width = (YBitsFirst - i > XyWidth) ? XyWidth : YBitsFirst - i;
  endfunction

  // The vector into iteration 0: scaled by 2^GuardBits, folded into the right half-plane.
  logic signed [XyWidth-1:0] x0, y0;
  logic        [ZWidth-1:0]  z0;
  logic                      fold;
  logic signed [XyWidth-1:0] cos_ext, sin_ext;
  assign cos_ext = {{(XyWidth-InWidth){cos_i[InWidth-1]}}, cos_i};
  assign sin_ext = {{(XyWidth-InWidth){sin_i[InWidth-1]}}, sin_i};
  assign fold = cos_i[InWidth-1];  // the sign bit (cos_i < 0 would build a comparator)
  always_comb begin
    x0 = cos_ext <<< GuardBits;
    y0 = sin_ext <<< GuardBits;
    z0 = '0;
    if (fold) begin
      x0 = ~x0;
      y0 = ~y0;
      z0 = {1'b1, {(ZWidth-1){1'b0}}};
    end
  end

  localparam int ZStages = 5;

  // z after iterations 0 .. ZStages-1 from their directions: entry b of the table, with bit 0 of
  // b the fold and bit 1+i set when iteration i rotated by +atan(2^-i) (y >= 0). Stored bit-sliced:
  // bit j of entry b is bit j * 2^(ZStages+1) + b, so that each z bit is one constant indexed by b
  // (a 6-input function: one LUT6), not a shifter across the whole table.
  function automatic logic [(2**(ZStages+1))*ZWidth-1:0] z_table_of(int entries);
    logic [(2**(ZStages+1))*ZWidth-1:0] t;
    logic [ZWidth-1:0] z;
    t = '0;
    for (int b = 0; b < entries; b++) begin
      z = (b % 2 == 1) ? {1'b1, {(ZWidth-1){1'b0}}} : '0;
      for (int i = 0; i < ZStages; i++) begin
        if (((b >> (i + 1)) % 2) == 1) begin
          z = z + AtanTable[i*20 +: ZWidth];
        end else begin
          z = z - AtanTable[i*20 +: ZWidth];
        end
      end
      for (int j = 0; j < ZWidth; j++) begin
        t[j*entries + b] = z[j];
      end
    end
    z_table_of = t;
  endfunction
  localparam logic [(2**(ZStages+1))*ZWidth-1:0] ZTable = z_table_of(2**(ZStages+1));

  // Stage i takes slice i of x_w, y_w, z_w and drives slice i+1 (flat vectors: Yosys 0.23 reads no
  // packed multidimensional arrays).
  logic [(Iterations+1)*XyWidth-1:0] x_w, y_w;
  logic [(Iterations+1)*ZWidth-1:0]  z_w;
  assign x_w[XyWidth-1:0] = x0;
  assign y_w[XyWidth-1:0] = y0;
  assign z_w[ZWidth-1:0]  = z0;

  // The direction bits after stage k (slice k), registered beside x and y, for k < ZStages - 1;
  // in the clock of stage ZStages - 1 they and its own direction address the table.
  logic [ZStages*(ZStages+1)-1:0] zb_d, zb_q;
  for (genvar k = 0; k < ZStages; k++) begin : g_zbits
    logic [ZStages:0] prev_bits, dir_bit;
    if (k == 0) begin : g_first
      assign prev_bits = {{ZStages{1'b0}}, fold};
    end else begin : g_later
      assign prev_bits = zb_q[(k-1)*(ZStages+1) +: (ZStages+1)];
    end
    assign dir_bit = {{ZStages{1'b0}}, ~y_w[k*XyWidth + XyWidth - 1]} << (k + 1);
    assign zb_d[k*(ZStages+1) +: (ZStages+1)] = prev_bits | dir_bit;
  end
  logic [ZStages:0]  z_index;
  logic [ZWidth-1:0] z_table_d, z_table_q;
  assign z_index = zb_d[(ZStages-1)*(ZStages+1) +: (ZStages+1)];
  for (genvar j = 0; j < ZWidth; j++) begin : g_ztable
    // A 64-bit constant indexed by the 6-bit z_index (indexing the whole table with j * 64 +
    // z_index instead makes Yosys spend minutes in proc_mux on a 32-bit index).
    localparam logic [2**(ZStages+1)-1:0] Bit = ZTable[j*(2**(ZStages+1)) +: 2**(ZStages+1)];
    assign z_table_d[j] = Bit[z_index];
  end
  always_ff @(posedge clk_i) begin
    zb_q <= zb_d;
    z_table_q <= z_table_d;
  end

  for (genvar i = 0; i < Iterations; i++) begin : g_stage
    // The z input: none before ZStages (their z adders and registers are left unused and removed
    // by synthesis), the table at ZStages, the previous stage's z after it.
    logic [ZWidth-1:0] z_in;
    if (i < ZStages) begin : g_no_z
      assign z_in = '0;
    end else if (i == ZStages) begin : g_table_z
      assign z_in = z_table_q;
    end else begin : g_chain_z
      assign z_in = z_w[i*ZWidth +: ZWidth];
    end
    nf_cordic_stage #(
      .XWidth   (XyWidth),
      .YOutWidth(y_width(i)),
      .ZWidth   (ZWidth),
      .Shift    (i),
      .Atan     (AtanTable[i*20 +: ZWidth])
    ) u_stage (
      .clk_i,
      .x_i(x_w[i*XyWidth +: XyWidth]),
      .y_i(y_w[i*XyWidth +: XyWidth]),
      .z_i(z_in),
      .x_o(x_w[(i+1)*XyWidth +: XyWidth]),
      .y_o(y_w[(i+1)*XyWidth +: XyWidth]),
      .z_o(z_w[(i+1)*ZWidth +: ZWidth])
    );
  end

  // Valid (reset) and index (data, no reset) travel beside the vector.
  logic [Iterations-1:0] valid_q, index_q;
  nf_valid_pipe #(
    .Depth(Iterations)
  ) u_valid_pipe (
    .clk_i,
    .rst_ni,
    .valid_i,
    .side_i (index_i),
    .valid_o(valid_q),
    .side_o (index_q)
  );

  assign valid_o = valid_q[Iterations-1];
  assign index_o = index_q[Iterations-1];
  assign x_o = x_w[Iterations*XyWidth +: XyWidth];
  assign z_o = z_w[Iterations*ZWidth +: ZWidth];

  // y after the last iteration is the residual, not an output; z of the stages before ZStages and
  // the z0 of the fold are replaced by the table, whose registered index is not needed.
  logic unused_yz;
  assign unused_yz = ^{y_w[Iterations*XyWidth +: XyWidth], z_w[(ZStages+1)*ZWidth-1:0],
                       zb_q[(ZStages-1)*(ZStages+1) +: (ZStages+1)]};

endmodule
`default_nettype wire
