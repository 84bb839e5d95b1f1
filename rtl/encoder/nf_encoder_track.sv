`default_nettype none
// From the CORDIC's angle and the magnitude to the block's outputs, three edges of the sample's
// schedule (nf_encoder_interp):
//   edge 1 (valid_i, the clock after the CORDIC's last iteration): phase = z[19:4] (z carries the
//           rounding constant: nf_cordic_vector), index
//   edge 2 (step_i): step = signed16(phase - previous phase); index rising edge (against the
//           previous sample)
//   edge 3 (out_i): position = first ? phase : position + step; overspeed event |step| > 16384
//           (from the step register: no subtractor in front of the comparators); amplitude window on mag_i
//           (cfg_amp_* of this edge); sticky faults and index flag (clear_i of this edge; an event
//           wins over a clear); index position latched; every output registered.
// Model: nf::ref::encoder::Tracker (refmodel/encoder/encoder_interp.cpp). The outputs hold the last
// sample's values between samples; m_valid_o marks the clock of a new one.
module nf_encoder_track (
  input  logic                                  clk_i,
  input  logic                                  rst_ni,
  input  logic                                  valid_i,
  input  logic                                  index_i,
  input  logic        [nf_encoder_pkg::PhaseBits-1:0]     phase_i,  // z's top PhaseBits of the CORDIC
  input  logic                                  step_i,
  input  logic                                  out_i,
  input  logic        [nf_encoder_pkg::MagnitudeBits-1:0] mag_i,
  input  logic        [nf_encoder_pkg::MagnitudeBits-1:0] cfg_amp_min_i,
  input  logic        [nf_encoder_pkg::MagnitudeBits-1:0] cfg_amp_max_i,
  input  logic                                  clear_i,
  output logic                                  m_valid_o,
  output logic        [nf_encoder_pkg::PhaseBits-1:0]     m_phase_o,
  output logic signed [nf_encoder_pkg::PositionBits-1:0]  m_position_o,
  output logic        [nf_encoder_pkg::MagnitudeBits-1:0] m_magnitude_o,
  output logic signed [nf_encoder_pkg::PositionBits-1:0]  m_index_position_o,
  output logic                                  m_index_seen_o,
  output logic                                  fault_amplitude_o,
  output logic                                  fault_overspeed_o
);

  // Widths and the overspeed step: nf_encoder_pkg (refmodel/encoder/encoder_consts.json).
  localparam int PhW = nf_encoder_pkg::PhaseBits;
  localparam int PosW = nf_encoder_pkg::PositionBits;
  localparam int MagW = nf_encoder_pkg::MagnitudeBits;
  localparam logic signed [PhW-1:0] MaxStep = PhW'(nf_encoder_pkg::MaxStep);

  // ---- edge 1 ----
  logic [PhW-1:0] phase1_d, phase1_q;
  logic index1_d, index1_q;
  always_comb begin
    phase1_d = phase1_q;
    index1_d = index1_q;
    if (valid_i) begin
      phase1_d = phase_i;
      index1_d = index_i;
    end
  end

  // ---- edge 2 ----
  logic [PhW-1:0] phase2_d, phase2_q, prev_phase_d, prev_phase_q;
  logic signed [PhW-1:0] step_d, step_q;
  logic has_prev_d, has_prev_q, first2_d, first2_q;
  logic index_edge2_d, index_edge2_q;
  logic prev_index_d, prev_index_q;
  always_comb begin
    step_d = step_q;
    phase2_d = phase2_q;
    first2_d = first2_q;
    index_edge2_d = index_edge2_q;
    prev_phase_d = prev_phase_q;
    has_prev_d = has_prev_q;
    prev_index_d = prev_index_q;
    if (step_i) begin
      step_d = $signed(phase1_q - prev_phase_q);
      phase2_d = phase1_q;
      first2_d = !has_prev_q;
      index_edge2_d = index1_q && !prev_index_q;
      prev_phase_d = phase1_q;
      has_prev_d = 1'b1;
      prev_index_d = index1_q;
    end
  end

  // ---- edge 3 ----
  logic signed [PosW-1:0] position_d, position_q, index_position_d, index_position_q;
  logic [PhW-1:0] phase_d, phase_q;
  logic [MagW-1:0] mag_d, mag_q;
  logic index_seen_d, index_seen_q, fault_amp_d, fault_amp_q, fault_os_d, fault_os_q;
  logic amp_event, os_event, index_event;
  always_comb begin
    amp_event = out_i && (mag_i < cfg_amp_min_i || mag_i > cfg_amp_max_i);
    os_event = out_i && !first2_q && (step_q > MaxStep || step_q < -MaxStep);
    index_event = out_i && index_edge2_q;
    position_d = position_q;
    phase_d = phase_q;
    mag_d = mag_q;
    if (out_i) begin
      position_d = first2_q ? $signed({{(PosW - PhW){1'b0}}, phase2_q}) : position_q + PosW'(step_q);
      phase_d = phase2_q;
      mag_d = mag_i;
    end
    index_position_d = index_event ? position_d : index_position_q;
    index_seen_d = (index_seen_q && !clear_i) || index_event;
    fault_amp_d = (fault_amp_q && !clear_i) || amp_event;
    fault_os_d = (fault_os_q && !clear_i) || os_event;
  end

  // Data registers of edges 1 and 2 (no reset: the schedule's strobes qualify them).
  always_ff @(posedge clk_i) begin
    phase1_q <= phase1_d;
    index1_q <= index1_d;
    phase2_q <= phase2_d;
    step_q <= step_d;
    first2_q <= first2_d;
    index_edge2_q <= index_edge2_d;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      prev_phase_q <= '0;
      has_prev_q <= 1'b0;
      prev_index_q <= 1'b0;
      position_q <= '0;
      index_position_q <= '0;
      phase_q <= '0;
      mag_q <= '0;
      index_seen_q <= 1'b0;
      fault_amp_q <= 1'b0;
      fault_os_q <= 1'b0;
      m_valid_o <= 1'b0;
    end else begin
      prev_phase_q <= prev_phase_d;
      has_prev_q <= has_prev_d;
      prev_index_q <= prev_index_d;
      position_q <= position_d;
      index_position_q <= index_position_d;
      phase_q <= phase_d;
      mag_q <= mag_d;
      index_seen_q <= index_seen_d;
      fault_amp_q <= fault_amp_d;
      fault_os_q <= fault_os_d;
      m_valid_o <= out_i;
    end
  end

  assign m_phase_o = phase_q;
  assign m_position_o = position_q;
  assign m_magnitude_o = mag_q;
  assign m_index_position_o = index_position_q;
  assign m_index_seen_o = index_seen_q;
  assign fault_amplitude_o = fault_amp_q;
  assign fault_overspeed_o = fault_os_q;

endmodule
`default_nettype wire
