`default_nettype none
// Calibration statistics: extremes of the offset- and gain-corrected sin and cos, and of their sum
// and difference, since the last stat_clear_i (or reset). The DSP reads them after a turn of the
// dial and derives new offsets, gains and quadrature correction
// (dsp/control/encoder_calibration.hpp). One clock: the registers take the sample of the edge.
// Model: nf::ref::encoder::StatsTracker (refmodel/encoder/encoder_interp.cpp).
// With no sample since the clear, min holds the largest value and max the smallest (empty range);
// a sample in the clearing clock is the first of the new range.
// Three clocks per sample, each with one carry chain: the sum and difference are registered in the
// pre_i clock, the comparisons against the held extremes in the cmp_i clock (a clear in that clock
// sets them: the range it empties takes the sample), the extremes taken in the valid_i clock; sin_i
// and cos_i hold the sample from the pre_i clock through the valid_i clock (nf_encoder_interp's
// schedule, one sample per 17 clocks at most).
module nf_encoder_stats (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               pre_i,     // two clocks before valid_i
  input  logic               cmp_i,     // the clock before valid_i
  input  logic               valid_i,
  input  logic signed [nf_encoder_pkg::CorrectedBits-1:0] sin_i,
  input  logic signed [nf_encoder_pkg::CorrectedBits-1:0] cos_i,
  input  logic               clear_i,
  output logic signed [nf_encoder_pkg::CorrectedBits-1:0] sin_min_o,
  output logic signed [nf_encoder_pkg::CorrectedBits-1:0] sin_max_o,
  output logic signed [nf_encoder_pkg::CorrectedBits-1:0] cos_min_o,
  output logic signed [nf_encoder_pkg::CorrectedBits-1:0] cos_max_o,
  output logic signed [nf_encoder_pkg::SumBits-1:0] sum_min_o,
  output logic signed [nf_encoder_pkg::SumBits-1:0] sum_max_o,
  output logic signed [nf_encoder_pkg::SumBits-1:0] diff_min_o,
  output logic signed [nf_encoder_pkg::SumBits-1:0] diff_max_o
);

  // Widths (nf_encoder_pkg) and the empty range's bounds: the largest and the smallest value.
  localparam int CW = nf_encoder_pkg::CorrectedBits;
  localparam int SW = nf_encoder_pkg::SumBits;
  localparam logic signed [CW-1:0] HiC = {1'b0, {(CW - 1){1'b1}}};
  localparam logic signed [CW-1:0] LoC = {1'b1, {(CW - 1){1'b0}}};
  localparam logic signed [SW-1:0] HiS = {1'b0, {(SW - 1){1'b1}}};
  localparam logic signed [SW-1:0] LoS = {1'b1, {(SW - 1){1'b0}}};

  logic signed [CW-1:0] sin_min_d, sin_max_d, cos_min_d, cos_max_d;
  logic signed [CW-1:0] sin_min_q, sin_max_q, cos_min_q, cos_max_q;
  logic signed [SW-1:0] sum_min_d, sum_max_d, diff_min_d, diff_max_d;
  logic signed [SW-1:0] sum_min_q, sum_max_q, diff_min_q, diff_max_q;
  logic signed [SW-1:0] sum, diff, sum_d, diff_d;
  assign sum_d  = pre_i ? SW'(sin_i) + SW'(cos_i) : sum;
  assign diff_d = pre_i ? SW'(sin_i) - SW'(cos_i) : diff;
  always_ff @(posedge clk_i) begin  // data: valid_i qualifies them
    sum  <= sum_d;
    diff <= diff_d;
  end

  // In a clearing clock the new range is the sample alone (or empty); otherwise the sample widens
  // the held range. Comparing with the held value, not with the cleared one, keeps one comparator
  // per register (a sample is always inside the empty range's bounds). Written as "take" (a
  // register's enable: clear, or a valid sample beyond the extreme) and the value taken (the
  // sample, or the empty range's bound in a clear without one), so that one LUT follows each
  // comparator.
  logic [7:0] gt_q, gt_d;  // sample beyond: sin min, max, cos min, max, sum min, max, diff min, max
  always_comb begin
    gt_d = gt_q;
    if (cmp_i) begin
      gt_d = {diff > diff_max_q, diff < diff_min_q, sum > sum_max_q, sum < sum_min_q,
              cos_i > cos_max_q, cos_i < cos_min_q, sin_i > sin_max_q, sin_i < sin_min_q} |
             {8{clear_i}};
    end
  end
  always_ff @(posedge clk_i) begin
    gt_q <= gt_d;
  end
  logic t_sin_min, t_sin_max, t_cos_min, t_cos_max, t_sum_min, t_sum_max, t_diff_min, t_diff_max;
  assign t_sin_min  = clear_i || (valid_i && gt_q[0]);
  assign t_sin_max  = clear_i || (valid_i && gt_q[1]);
  assign t_cos_min  = clear_i || (valid_i && gt_q[2]);
  assign t_cos_max  = clear_i || (valid_i && gt_q[3]);
  assign t_sum_min  = clear_i || (valid_i && gt_q[4]);
  assign t_sum_max  = clear_i || (valid_i && gt_q[5]);
  assign t_diff_min = clear_i || (valid_i && gt_q[6]);
  assign t_diff_max = clear_i || (valid_i && gt_q[7]);
  always_comb begin
    sin_min_d  = t_sin_min ? (valid_i ? sin_i : HiC) : sin_min_q;
    sin_max_d  = t_sin_max ? (valid_i ? sin_i : LoC) : sin_max_q;
    cos_min_d  = t_cos_min ? (valid_i ? cos_i : HiC) : cos_min_q;
    cos_max_d  = t_cos_max ? (valid_i ? cos_i : LoC) : cos_max_q;
    sum_min_d  = t_sum_min ? (valid_i ? sum : HiS) : sum_min_q;
    sum_max_d  = t_sum_max ? (valid_i ? sum : LoS) : sum_max_q;
    diff_min_d = t_diff_min ? (valid_i ? diff : HiS) : diff_min_q;
    diff_max_d = t_diff_max ? (valid_i ? diff : LoS) : diff_max_q;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      sin_min_q  <= HiC;
      sin_max_q  <= LoC;
      cos_min_q  <= HiC;
      cos_max_q  <= LoC;
      sum_min_q  <= HiS;
      sum_max_q  <= LoS;
      diff_min_q <= HiS;
      diff_max_q <= LoS;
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
