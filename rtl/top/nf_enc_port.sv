`default_nettype none
// The dial encoder as the register map shows it (block `enc`): nf_adc_dual (the dual SPI ADC
// and the index) -> nf_encoder_interp, with one port per register field (nf_regs' ports) so that
// nf_top only wires names. What the register map adds to the interpolator:
//   - a read of position's low word (position_re_i, its read_strobe) captures phase and
//     magnitude with it (nf_regs captures the position's high word in the same clock), so the
//     three belong to one sample;
//   - status.amplitude_now: the last sample's magnitude outside [amp_min, amp_max];
//   - status.sample_count: samples since reset, modulo 2^width;
//   - cmd.clear and cmd.fault_clear both drive the interpolator's clear_i (the sticky faults and
//     index_seen), cmd.stat_clear its stat_clear_i;
//   - the calibration extremes as the registers hold them: bits 16:1 (sin, cos), 17:2 (sum, diff).
module nf_enc_port (
  input  logic        clk_i,
  input  logic        rst_ni,
  // ADC pins and the index mark.
  output logic        adc_cs_no,
  output logic        adc_sclk_o,
  input  logic        adc_sdo_a_i,
  input  logic        adc_sdo_b_i,
  input  logic        index_i,
  // Configuration: the fields of ctrl and cmd, and the registers without fields.
  input  logic        ctrl_adc_en_i,
  input  logic        cmd_clear_i,
  input  logic        cmd_stat_clear_i,
  input  logic        cmd_fault_clear_i,
  input  logic [15:0] adc_period_i,
  input  logic [15:0] sin_offset_i,
  input  logic [15:0] cos_offset_i,
  input  logic [15:0] sin_gain_i,
  input  logic [15:0] cos_gain_i,
  input  logic [15:0] quad_i,
  input  logic [15:0] amp_min_i,
  input  logic [15:0] amp_max_i,
  // Read side.
  input  logic        position_re_i,
  output logic [31:0] position_o,
  output logic [15:0] phase_o,
  output logic [15:0] magnitude_o,
  output logic [31:0] index_position_o,
  output logic        status_index_seen_o,
  output logic        status_fault_amplitude_o,
  output logic        status_fault_overspeed_o,
  output logic        status_amplitude_now_o,
  output logic [7:0]  status_sample_count_o,
  output logic [15:0] stat_sin_min_o,
  output logic [15:0] stat_sin_max_o,
  output logic [15:0] stat_cos_min_o,
  output logic [15:0] stat_cos_max_o,
  output logic [15:0] stat_sum_min_o,
  output logic [15:0] stat_sum_max_o,
  output logic [15:0] stat_diff_min_o,
  output logic [15:0] stat_diff_max_o
);

  logic        adc_valid, adc_index;
  logic [15:0] adc_sin, adc_cos;

  nf_adc_dual u_adc (
    .clk_i,
    .rst_ni,
    .cfg_en_i     (ctrl_adc_en_i),
    .cfg_period_i (adc_period_i),
    .adc_cs_no,
    .adc_sclk_o,
    .adc_sdo_a_i,
    .adc_sdo_b_i,
    .index_i,
    .s_valid_o    (adc_valid),
    .s_sin_o      (adc_sin),
    .s_cos_o      (adc_cos),
    .s_index_o    (adc_index)
  );

  logic               valid, interp_ready, interp_drop;
  logic        [15:0] phase_now, mag_now;
  logic signed [16:0] st_sin_min, st_sin_max, st_cos_min, st_cos_max;
  logic signed [17:0] st_sum_min, st_sum_max, st_diff_min, st_diff_max;

  nf_encoder_interp u_interp (
    .clk_i,
    .rst_ni,
    .s_valid_i          (adc_valid),
    .s_sin_i            (adc_sin),
    .s_cos_i            (adc_cos),
    .s_index_i          (adc_index),
    .cfg_sin_offset_i   (sin_offset_i),
    .cfg_cos_offset_i   (cos_offset_i),
    .cfg_sin_gain_i     (sin_gain_i),
    .cfg_cos_gain_i     (cos_gain_i),
    .cfg_quad_i         (quad_i),
    .cfg_amp_min_i      (amp_min_i),
    .cfg_amp_max_i      (amp_max_i),
    .clear_i            (cmd_clear_i || cmd_fault_clear_i),
    .stat_clear_i       (cmd_stat_clear_i),
    .s_ready_o          (interp_ready),
    .s_drop_o           (interp_drop),
    .m_valid_o          (valid),
    .m_phase_o          (phase_now),
    .m_position_o       (position_o),
    .m_magnitude_o      (mag_now),
    .m_index_position_o (index_position_o),
    .m_index_seen_o     (status_index_seen_o),
    .fault_amplitude_o  (status_fault_amplitude_o),
    .fault_overspeed_o  (status_fault_overspeed_o),
    .stat_sin_min_o     (st_sin_min),
    .stat_sin_max_o     (st_sin_max),
    .stat_cos_min_o     (st_cos_min),
    .stat_cos_max_o     (st_cos_max),
    .stat_sum_min_o     (st_sum_min),
    .stat_sum_max_o     (st_sum_max),
    .stat_diff_min_o    (st_diff_min),
    .stat_diff_max_o    (st_diff_max)
  );

  logic        amp_now_q, amp_now_d;
  logic [15:0] cap_phase_q, cap_phase_d, cap_mag_q, cap_mag_d;
  logic [7:0]  samples_q, samples_d;

  assign cap_phase_d = position_re_i ? phase_now : cap_phase_q;
  assign cap_mag_d   = position_re_i ? mag_now : cap_mag_q;
  assign samples_d   = valid ? samples_q + 8'd1 : samples_q;
  assign amp_now_d   = valid ? ((mag_now < amp_min_i) || (mag_now > amp_max_i)) : amp_now_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      cap_phase_q <= '0;
      cap_mag_q   <= '0;
      samples_q   <= '0;
      amp_now_q   <= 1'b0;
    end else begin
      cap_phase_q <= cap_phase_d;
      cap_mag_q   <= cap_mag_d;
      samples_q   <= samples_d;
      amp_now_q   <= amp_now_d;
    end
  end

  assign phase_o                = cap_phase_q;
  assign magnitude_o            = cap_mag_q;
  assign status_amplitude_now_o = amp_now_q;
  assign status_sample_count_o  = samples_q;
  assign stat_sin_min_o         = st_sin_min[16:1];
  assign stat_sin_max_o         = st_sin_max[16:1];
  assign stat_cos_min_o         = st_cos_min[16:1];
  assign stat_cos_max_o         = st_cos_max[16:1];
  assign stat_sum_min_o         = st_sum_min[17:2];
  assign stat_sum_max_o         = st_sum_max[17:2];
  assign stat_diff_min_o        = st_diff_min[17:2];
  assign stat_diff_max_o        = st_diff_max[17:2];

  // The extremes' bits below the registers' LSB; the interpolator's handshake: the ADC converts
  // at most every 68 clocks, the interpolator takes a sample every 16 (docs/encoder.md), so it is
  // always ready here.
  logic unused;
  assign unused = ^{st_sin_min[0], st_sin_max[0], st_cos_min[0], st_cos_max[0], st_sum_min[1:0],
                    st_sum_max[1:0], st_diff_min[1:0], st_diff_max[1:0], interp_ready, interp_drop};

endmodule
`default_nettype wire
