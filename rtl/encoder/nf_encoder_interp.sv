`default_nettype none
// Sin/cos encoder interpolator (DESIGN.md "Block contracts", nf_encoder_interp).
//
// From each pair of signed 16-bit ADC samples: offset and gain correction per channel, first-order
// quadrature correction (cos'' = cos' - quad * sin'), a 16-iteration pipelined CORDIC giving the
// phase (2^16 per signal period, 0 at sin 0 / cos > 0, rising as sin rises first) and the magnitude
// (input LSB units, CORDIC gain divided out), period counting by signed phase steps into a 32-bit
// absolute position, index latching, and two sticky faults (amplitude outside
// [cfg_amp_min_i, cfg_amp_max_i]; a step above a quarter period) cleared by clear_i.
// One sample per clock; every output after a fixed latency of 23 clocks (s_valid_i before edge t,
// m_valid_o after edge t + 22), in input order.
//
// Configuration: offsets, gains and quadrature act on the sample that enters with them; the
// amplitude window and clear_i act in the output clock. The statistics outputs (extremes of the
// corrected signals, for the DSP's calibration: docs/encoder.md) take a sample 3 clocks after it
// enters; stat_clear_i empties them (tied to 0 they cover everything since reset).
// s_index_i is sampled with s_valid_i: the FPGA top synchronizes the index mark (nf_sync2) and
// aligns it with the ADC conversion.
//
// Bit-accurate model: nf::ref::encoder::EncoderInterpCycle (refmodel/encoder/encoder_interp.hpp).
// Pipeline: nf_encoder_correct (4) -> nf_cordic_vector (16) -> nf_encoder_track (3).
module nf_encoder_interp (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               s_valid_i,
  input  logic signed [15:0] s_sin_i,
  input  logic signed [15:0] s_cos_i,
  input  logic               s_index_i,
  input  logic signed [15:0] cfg_sin_offset_i,
  input  logic signed [15:0] cfg_cos_offset_i,
  input  logic        [15:0] cfg_sin_gain_i,
  input  logic        [15:0] cfg_cos_gain_i,
  input  logic signed [15:0] cfg_quad_i,
  input  logic        [15:0] cfg_amp_min_i,
  input  logic        [15:0] cfg_amp_max_i,
  input  logic               clear_i,
  input  logic               stat_clear_i,
  output logic               m_valid_o,
  output logic        [15:0] m_phase_o,
  output logic signed [31:0] m_position_o,
  output logic        [15:0] m_magnitude_o,
  output logic signed [31:0] m_index_position_o,
  output logic               m_index_seen_o,
  output logic               fault_amplitude_o,
  output logic               fault_overspeed_o,
  output logic signed [16:0] stat_sin_min_o,
  output logic signed [16:0] stat_sin_max_o,
  output logic signed [16:0] stat_cos_min_o,
  output logic signed [16:0] stat_cos_max_o,
  output logic signed [17:0] stat_sum_min_o,
  output logic signed [17:0] stat_sum_max_o,
  output logic signed [17:0] stat_diff_min_o,
  output logic signed [17:0] stat_diff_max_o
);

  localparam int XyWidth = nf_encoder_pkg::CordicBits;  // refmodel/encoder/encoder_consts.json
  localparam int ZWidth  = nf_encoder_pkg::AngleBits;

  logic               tap_valid;
  logic signed [16:0] tap_sin, tap_cos;
  logic               cor_valid, cor_index;
  logic signed [16:0] cor_sin, cor_cos;

  nf_encoder_correct u_correct (
    .clk_i,
    .rst_ni,
    .valid_i         (s_valid_i),
    .index_i         (s_index_i),
    .sin_i           (s_sin_i),
    .cos_i           (s_cos_i),
    .cfg_sin_offset_i,
    .cfg_cos_offset_i,
    .cfg_sin_gain_i,
    .cfg_cos_gain_i,
    .cfg_quad_i,
    .tap_valid_o     (tap_valid),
    .tap_sin_o       (tap_sin),
    .tap_cos_o       (tap_cos),
    .valid_o         (cor_valid),
    .index_o         (cor_index),
    .sin_o           (cor_sin),
    .cos_o           (cor_cos)
  );

  nf_encoder_stats u_stats (
    .clk_i,
    .rst_ni,
    .valid_i   (tap_valid),
    .sin_i     (tap_sin),
    .cos_i     (tap_cos),
    .clear_i   (stat_clear_i),
    .sin_min_o (stat_sin_min_o),
    .sin_max_o (stat_sin_max_o),
    .cos_min_o (stat_cos_min_o),
    .cos_max_o (stat_cos_max_o),
    .sum_min_o (stat_sum_min_o),
    .sum_max_o (stat_sum_max_o),
    .diff_min_o(stat_diff_min_o),
    .diff_max_o(stat_diff_max_o)
  );

  logic                      cordic_valid, cordic_index;
  logic signed [XyWidth-1:0] cordic_x;
  logic        [ZWidth-1:0]  cordic_z;

  nf_cordic_vector #(
    .InWidth   (17),
    .GuardBits (5),
    .XyWidth   (XyWidth),
    .ZWidth    (ZWidth),
    .Iterations(16)
  ) u_cordic (
    .clk_i,
    .rst_ni,
    .valid_i(cor_valid),
    .index_i(cor_index),
    .sin_i  (cor_sin),
    .cos_i  (cor_cos),
    .valid_o(cordic_valid),
    .index_o(cordic_index),
    .x_o    (cordic_x),
    .z_o    (cordic_z)
  );

  nf_encoder_track #(
    .XyWidth(XyWidth),
    .ZWidth (ZWidth)
  ) u_track (
    .clk_i,
    .rst_ni,
    .valid_i           (cordic_valid),
    .index_i           (cordic_index),
    .x_i               (cordic_x),
    .z_i               (cordic_z),
    .cfg_amp_min_i,
    .cfg_amp_max_i,
    .clear_i,
    .m_valid_o,
    .m_phase_o,
    .m_position_o,
    .m_magnitude_o,
    .m_index_position_o,
    .m_index_seen_o,
    .fault_amplitude_o,
    .fault_overspeed_o
  );

endmodule
`default_nettype wire
