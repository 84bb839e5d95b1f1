`default_nettype none
// Calibration statistics: extremes of the offset- and gain-corrected sin and cos, and of their sum
// and difference, since the last stat_clear_i (or reset). The DSP reads them after a turn of the
// dial and derives new offsets, gains and quadrature correction
// (dsp/control/encoder_calibration.hpp). One clock: the registers take the sample of the edge.
// Model: nf::ref::encoder::StatsTracker (refmodel/encoder/encoder_interp.cpp).
// With no sample since the clear, min holds the largest value and max the smallest (empty range);
// a sample in the clearing clock is the first of the new range.
module nf_encoder_stats (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               valid_i,
  input  logic signed [16:0] sin_i,
  input  logic signed [16:0] cos_i,
  input  logic               clear_i,
  output logic signed [16:0] sin_min_o,
  output logic signed [16:0] sin_max_o,
  output logic signed [16:0] cos_min_o,
  output logic signed [16:0] cos_max_o,
  output logic signed [17:0] sum_min_o,
  output logic signed [17:0] sum_max_o,
  output logic signed [17:0] diff_min_o,
  output logic signed [17:0] diff_max_o
);

  localparam logic signed [16:0] Hi17 = 17'sh0FFFF;
  localparam logic signed [16:0] Lo17 = 17'sh10000;
  localparam logic signed [17:0] Hi18 = 18'sh1FFFF;
  localparam logic signed [17:0] Lo18 = 18'sh20000;

  logic signed [16:0] sin_min_d, sin_max_d, cos_min_d, cos_max_d;
  logic signed [16:0] sin_min_q, sin_max_q, cos_min_q, cos_max_q;
  logic signed [17:0] sum_min_d, sum_max_d, diff_min_d, diff_max_d;
  logic signed [17:0] sum_min_q, sum_max_q, diff_min_q, diff_max_q;
  logic signed [17:0] sum, diff;

  // In a clearing clock the new range is the sample alone (or empty); otherwise the sample widens
  // the held range. Comparing with the held value, not with the cleared one, keeps one comparator
  // per register (a sample is always inside the empty range's bounds).
  always_comb begin
    sum  = 18'(sin_i) + 18'(cos_i);
    diff = 18'(sin_i) - 18'(cos_i);
    sin_min_d  = sin_min_q;
    sin_max_d  = sin_max_q;
    cos_min_d  = cos_min_q;
    cos_max_d  = cos_max_q;
    sum_min_d  = sum_min_q;
    sum_max_d  = sum_max_q;
    diff_min_d = diff_min_q;
    diff_max_d = diff_max_q;
    if (clear_i) begin
      sin_min_d  = valid_i ? sin_i : Hi17;
      sin_max_d  = valid_i ? sin_i : Lo17;
      cos_min_d  = valid_i ? cos_i : Hi17;
      cos_max_d  = valid_i ? cos_i : Lo17;
      sum_min_d  = valid_i ? sum : Hi18;
      sum_max_d  = valid_i ? sum : Lo18;
      diff_min_d = valid_i ? diff : Hi18;
      diff_max_d = valid_i ? diff : Lo18;
    end else if (valid_i) begin
      if (sin_i < sin_min_q) sin_min_d = sin_i;
      if (sin_i > sin_max_q) sin_max_d = sin_i;
      if (cos_i < cos_min_q) cos_min_d = cos_i;
      if (cos_i > cos_max_q) cos_max_d = cos_i;
      if (sum < sum_min_q)   sum_min_d = sum;
      if (sum > sum_max_q)   sum_max_d = sum;
      if (diff < diff_min_q) diff_min_d = diff;
      if (diff > diff_max_q) diff_max_d = diff;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      sin_min_q  <= Hi17;
      sin_max_q  <= Lo17;
      cos_min_q  <= Hi17;
      cos_max_q  <= Lo17;
      sum_min_q  <= Hi18;
      sum_max_q  <= Lo18;
      diff_min_q <= Hi18;
      diff_max_q <= Lo18;
    end else begin
      sin_min_q  <= sin_min_d;
      sin_max_q  <= sin_max_d;
      cos_min_q  <= cos_min_d;
      cos_max_q  <= cos_max_d;
      sum_min_q  <= sum_min_d;
      sum_max_q  <= sum_max_d;
      diff_min_q <= diff_min_d;
      diff_max_q <= diff_max_d;
    end
  end

  assign sin_min_o  = sin_min_q;
  assign sin_max_o  = sin_max_q;
  assign cos_min_o  = cos_min_q;
  assign cos_max_o  = cos_max_q;
  assign sum_min_o  = sum_min_q;
  assign sum_max_o  = sum_max_q;
  assign diff_min_o = diff_min_q;
  assign diff_max_o = diff_max_q;

endmodule
`default_nettype wire
