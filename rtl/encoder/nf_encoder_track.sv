`default_nettype none
// From the CORDIC's (x, z) to the block's outputs, three clocks:
//   edge 1: phase = round(z / 2^4) mod 2^16; magnitude product x * 79594 (1/K in Q0.17)
//   edge 2: magnitude = sat16(round(product / 2^22)); step = signed16(phase - previous phase);
//           overspeed event |step| > 16384; index rising edge (against the previous sample)
//   edge 3: position = first ? phase : position + step; amplitude window (cfg_amp_* of this
//           edge); sticky faults and index flag (clear_i of this edge; an event wins over a
//           clear); index position latched; every output registered.
// Model: nf::ref::encoder::magnitude and nf::ref::encoder::Tracker
// (refmodel/encoder/encoder_interp.cpp). The outputs hold the last sample's values between
// samples; m_valid_o marks the clock of a new one.
module nf_encoder_track #(
  parameter int XyWidth = nf_encoder_pkg::CordicBits,
  parameter int ZWidth  = nf_encoder_pkg::AngleBits
) (
  input  logic                      clk_i,
  input  logic                      rst_ni,
  input  logic                      valid_i,
  input  logic                      index_i,
  input  logic signed [XyWidth-1:0] x_i,
  input  logic        [ZWidth-1:0]  z_i,
  input  logic        [15:0]        cfg_amp_min_i,
  input  logic        [15:0]        cfg_amp_max_i,
  input  logic                      clear_i,
  output logic                      m_valid_o,
  output logic        [15:0]        m_phase_o,
  output logic signed [31:0]        m_position_o,
  output logic        [15:0]        m_magnitude_o,
  output logic signed [31:0]        m_index_position_o,
  output logic                      m_index_seen_o,
  output logic                      fault_amplitude_o,
  output logic                      fault_overspeed_o
);

  // round(2^17 / K), the magnitude's shift and the overspeed step: nf_encoder_pkg
  // (refmodel/encoder/encoder_consts.json).
  localparam logic [17:0] InvGain = nf_encoder_pkg::InvGain;
  localparam int MagShift = nf_encoder_pkg::InvGainFracBits + nf_encoder_pkg::GuardBits;  // 22
  localparam logic signed [15:0] MaxStep = 16'(nf_encoder_pkg::MaxStep);

  // ---- edge 1 ----
  logic [ZWidth-1:0] z_r;
  logic [15:0] phase1_d, phase1_q;
  logic signed [41:0] mag_p_d, mag_p_q;
  logic valid1_q, index1_q;
  always_comb begin
    z_r = z_i + 8;
    phase1_d = 16'(z_r >> (ZWidth - 16));
    mag_p_d = 42'(x_i) * $signed({24'b0, InvGain});
  end

  // ---- edge 2 ----
  logic signed [41:0] mag_r;
  logic [15:0] mag2_d, mag2_q, phase2_q, prev_phase_d, prev_phase_q;
  logic signed [15:0] step_d, step_q;
  logic has_prev_d, has_prev_q, first2_d, first2_q;
  logic overspeed2_d, overspeed2_q, index_edge2_d, index_edge2_q;
  logic prev_index_d, prev_index_q, valid2_q;
  always_comb begin
    mag_r = (mag_p_q + (42'sd1 <<< (MagShift - 1))) >>> MagShift;
    // x >= 0, so the rounded magnitude is >= 0; saturate to 16 bits.
    mag2_d = (mag_r > 42'sd65535) ? 16'hFFFF : 16'(mag_r);
    step_d = $signed(phase1_q - prev_phase_q);
    overspeed2_d = step_d > MaxStep || step_d < -MaxStep;
    first2_d = !has_prev_q;
    index_edge2_d = index1_q && !prev_index_q;
    prev_phase_d = prev_phase_q;
    has_prev_d = has_prev_q;
    prev_index_d = prev_index_q;
    if (valid1_q) begin
      prev_phase_d = phase1_q;
      has_prev_d = 1'b1;
      prev_index_d = index1_q;
    end
  end

  // ---- edge 3 ----
  logic signed [31:0] position_d, position_q, index_position_d, index_position_q;
  logic [15:0] phase_d, phase_q, mag_d, mag_q;
  logic index_seen_d, index_seen_q, fault_amp_d, fault_amp_q, fault_os_d, fault_os_q;
  logic amp_event, os_event, index_event;
  always_comb begin
    amp_event = valid2_q && (mag2_q < cfg_amp_min_i || mag2_q > cfg_amp_max_i);
    os_event = valid2_q && !first2_q && overspeed2_q;
    index_event = valid2_q && index_edge2_q;
    position_d = position_q;
    phase_d = phase_q;
    mag_d = mag_q;
    if (valid2_q) begin
      position_d = first2_q ? $signed({16'b0, phase2_q}) : position_q + 32'(step_q);
      phase_d = phase2_q;
      mag_d = mag2_q;
    end
    index_position_d = index_event ? position_d : index_position_q;
    index_seen_d = (index_seen_q && !clear_i) || index_event;
    fault_amp_d = (fault_amp_q && !clear_i) || amp_event;
    fault_os_d = (fault_os_q && !clear_i) || os_event;
  end

  // Data registers of edges 1 and 2 (no reset: valid1_q, valid2_q qualify them).
  always_ff @(posedge clk_i) begin
    phase1_q <= phase1_d;
    mag_p_q <= mag_p_d;
    index1_q <= index_i;
    mag2_q <= mag2_d;
    phase2_q <= phase1_q;
    step_q <= step_d;
    first2_q <= first2_d;
    overspeed2_q <= overspeed2_d;
    index_edge2_q <= index_edge2_d;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid1_q <= 1'b0;
      valid2_q <= 1'b0;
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
      valid1_q <= valid_i;
      valid2_q <= valid1_q;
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
      m_valid_o <= valid2_q;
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
