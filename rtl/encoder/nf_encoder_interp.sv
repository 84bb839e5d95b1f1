`default_nettype none
// Sin/cos encoder interpolator (DESIGN.md "Block contracts", nf_encoder_interp; docs/encoder.md).
//
// From each pair of signed 16-bit ADC samples: offset and gain correction per channel, first-order
// quadrature correction (cos'' = cos' - quad * sin'), a 16-iteration vectoring CORDIC giving the
// phase (2^16 per signal period, 0 at sin 0 / cos > 0, rising as sin rises first) and the magnitude
// (input LSB units, CORDIC gain divided out), period counting by signed phase steps into a 32-bit
// absolute position, index latching, and two sticky faults (amplitude outside
// [cfg_amp_min_i, cfg_amp_max_i]; a step above a quarter period) cleared by clear_i.
//
// Sized to the ADC's sample rate (one conversion every 68 clocks at the least), not to the clock:
// shift-add multipliers and one CORDIC stage iterating. A sample taken at edge E0 runs on a fixed
// schedule of 32 edges (ph[k] is high in the clock after its edge E_k):
//   E0        nf_encoder_correct takes the sample and the offsets, gains and quadrature
//   E1..E11   gain (E1..E6) and quadrature (E7..E11) on radix-4 Booth shift-add accumulators;
//             nf_encoder_stats takes the corrected pair at E9
//   E12..E27  nf_cordic_vector, one iteration per clock (iteration 0 from the corrected pair)
//   E23..E30  nf_encoder_mag, from x after iteration 10, on one accumulator
//   E28..E31  nf_encoder_track: phase (E28), step (E29), outputs with m_valid_o (E31)
// so every output comes after a fixed latency of 32 clocks (s_valid_i before edge t, m_valid_o
// after edge t + 31), in input order. The stages overlap: a sample is taken (s_ready_o high)
// when none was taken at the 15 edges before (the CORDIC's 16 iterations), so one every 16
// clocks at most (6.25 MS/s at 100 MHz, 4.25 times the ADC's fastest rate). A sample presented
// while s_ready_o is low is dropped: it reaches neither the outputs nor the statistics, and
// s_drop_o is high in the clock after it.
//
// Configuration: offsets, gains and quadrature act on the sample that enters with them; the
// amplitude window and clear_i act in the output clock. The statistics outputs (extremes of the
// corrected signals, for the DSP's calibration: docs/encoder.md) take a sample 9 edges after it
// enters; stat_clear_i empties them (tied to 0 they cover everything since reset).
// s_index_i is sampled with s_valid_i: the FPGA top synchronizes the index mark (nf_sync2) and
// aligns it with the ADC conversion.
//
// Bit-accurate model: nf::ref::encoder::EncoderInterpCycle (refmodel/encoder/encoder_interp.hpp).
module nf_encoder_interp (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic                                        s_valid_i,
  input  logic signed [nf_encoder_pkg::InputBits-1:0]           s_sin_i,
  input  logic signed [nf_encoder_pkg::InputBits-1:0]           s_cos_i,
  input  logic                                        s_index_i,
  input  logic signed [nf_encoder_pkg::InputBits-1:0]           cfg_sin_offset_i,
  input  logic signed [nf_encoder_pkg::InputBits-1:0]           cfg_cos_offset_i,
  input  logic        [nf_encoder_pkg::GainFracBits+1:0]        cfg_sin_gain_i,    // Q2.14
  input  logic        [nf_encoder_pkg::GainFracBits+1:0]        cfg_cos_gain_i,
  input  logic signed [nf_encoder_pkg::QuadFracBits:0]          cfg_quad_i,        // Q1.15
  input  logic        [nf_encoder_pkg::MagnitudeBits-1:0]       cfg_amp_min_i,
  input  logic        [nf_encoder_pkg::MagnitudeBits-1:0]       cfg_amp_max_i,
  input  logic                                        clear_i,
  input  logic                                        stat_clear_i,
  output logic                                        s_ready_o,   // a sample presented now is taken
  output logic                                        s_drop_o,    // last clock's sample dropped (busy)
  output logic                                        m_valid_o,
  output logic        [nf_encoder_pkg::PhaseBits-1:0]           m_phase_o,
  output logic signed [nf_encoder_pkg::PositionBits-1:0]        m_position_o,
  output logic        [nf_encoder_pkg::MagnitudeBits-1:0]       m_magnitude_o,
  output logic signed [nf_encoder_pkg::PositionBits-1:0]        m_index_position_o,
  output logic                                        m_index_seen_o,
  output logic                                        fault_amplitude_o,
  output logic                                        fault_overspeed_o,
  output logic signed [nf_encoder_pkg::CorrectedBits-1:0]       stat_sin_min_o,
  output logic signed [nf_encoder_pkg::CorrectedBits-1:0]       stat_sin_max_o,
  output logic signed [nf_encoder_pkg::CorrectedBits-1:0]       stat_cos_min_o,
  output logic signed [nf_encoder_pkg::CorrectedBits-1:0]       stat_cos_max_o,
  output logic signed [nf_encoder_pkg::SumBits-1:0]             stat_sum_min_o,
  output logic signed [nf_encoder_pkg::SumBits-1:0]             stat_sum_max_o,
  output logic signed [nf_encoder_pkg::SumBits-1:0]             stat_diff_min_o,
  output logic signed [nf_encoder_pkg::SumBits-1:0]             stat_diff_max_o
);

  localparam int XyWidth   = nf_encoder_pkg::CordicBits;  // refmodel/encoder/encoder_consts.json
  localparam int ZWidth    = nf_encoder_pkg::AngleBits;
  localparam int Depth     = nf_encoder_pkg::Latency - 1;   // ph_q[0 .. 29]
  localparam int MinGap    = nf_encoder_pkg::MinInterval;   // 16
  localparam int CorW      = nf_encoder_pkg::CorrectedBits;
  localparam int PhW       = nf_encoder_pkg::PhaseBits;

  // The schedule: one token per sample taken, shifted one place per clock, with its index bit.
  logic [Depth-1:0] ph, idx;
  logic             ready, ready_d, take, drop_q;
  // ready = no take at the MinGap - 1 edges before (~|ph[MinGap-2:0]), as a register of its own
  // (ready_d is that of the next clock), so that take, which loads most of nf_encoder_correct,
  // is one LUT from flops.
  assign ready_d = !take && ~|ph[MinGap-3:0];
  assign take  = s_valid_i && ready;
  nf_valid_pipe #(
    .Depth(Depth)
  ) u_schedule (
    .clk_i,
    .rst_ni,
    .valid_i(take),
    .side_i (s_index_i),
    .valid_o(ph),
    .side_o (idx)
  );

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      drop_q <= 1'b0;
      ready  <= 1'b1;
    end else begin
      drop_q <= s_valid_i && !ready;
      ready  <= ready_d;
    end
  end
  assign s_ready_o = ready;
  assign s_drop_o  = drop_q;

  logic signed [CorW-1:0] cor_sin, cor_cos, tap_sin, tap_cos;
  logic               cor_cos_neg;

  nf_encoder_correct u_correct (
    .clk_i,
    .load_i          (take),
    .ph_i            (ph[10:0]),
    .sin_i           (s_sin_i),
    .cos_i           (s_cos_i),
    .cfg_sin_offset_i,
    .cfg_cos_offset_i,
    .cfg_sin_gain_i,
    .cfg_cos_gain_i,
    .cfg_quad_i,
    .tap_sin_o       (tap_sin),
    .tap_cos_o       (tap_cos),
    .sin_o           (cor_sin),
    .cos_o           (cor_cos),
    .cos_neg_o       (cor_cos_neg)
  );

  nf_encoder_stats u_stats (
    .clk_i,
    .rst_ni,
    .pre_i     (ph[6]),
    .cmp_i     (ph[7]),
    .valid_i   (ph[8]),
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

  logic                      cordic_done;
  logic signed [XyWidth-1:0] cordic_x;
  logic        [ZWidth-1:0]  cordic_z;

  nf_cordic_vector #(
    .InWidth   (CorW),
    .GuardBits (nf_encoder_pkg::GuardBits),
    .XyWidth   (XyWidth),
    .ZWidth    (ZWidth),
    .Iterations(nf_encoder_pkg::Iterations)
  ) u_cordic (
    .clk_i,
    .rst_ni,
    .pre_i  (ph[10]),
    .sin_i  (cor_sin),
    .cos_i  (cor_cos),
    .cos_neg_i(cor_cos_neg),
    .done_o (cordic_done),
    .x_o    (cordic_x),
    .z_o    (cordic_z)
  );

  logic [nf_encoder_pkg::MagnitudeBits-1:0] mag;

  nf_encoder_mag #(
    .XyWidth(XyWidth)
  ) u_mag (
    .clk_i,
    .load_i (ph[22]),
    .final_i(ph[27]),
    .sat_i  (ph[29]),
    .x_i    (cordic_x),
    .mag_o  (mag)
  );

  nf_encoder_track u_track (
    .clk_i,
    .rst_ni,
    .valid_i           (cordic_done),
    .index_i           (idx[27]),
    .phase_i           (cordic_z[ZWidth-1:ZWidth-PhW]),
    .step_i            (ph[28]),
    .out_i             (ph[30]),
    .mag_i             (mag),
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

  // The index bit is read once, at E28; the CORDIC's places E12..E22 need no strobe of their own;
  // z's low bits are below the phase LSB.
  logic unused_sched;
  assign unused_sched = ^{idx[Depth-1:28], idx[26:0], ph[21:11], ph[26:23], cordic_z[ZWidth-PhW-1:0]};

endmodule
`default_nettype wire
