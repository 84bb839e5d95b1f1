`default_nettype none
// Generated from refmodel/encoder/encoder_consts.json by scripts/gen_consts.py: do not edit
// (change the json, then cmake --build --preset ci --target consts_files).
// The constants of the sin/cos encoder interpolator nf_encoder_interp (docs/encoder.md says where
// each comes from): the same numbers as the refmodel's
// refmodel/encoder/generated/encoder_consts.hpp. Read it before the block's files (every tool); use
// the names qualified (nf_encoder_pkg::Name).
package nf_encoder_pkg;
  // Every constant of the block is here and each module uses some: Verilator would call the others
  // unused in that module's lint.
  /* verilator lint_off UNUSEDPARAM */

  // s_sin_i, s_cos_i: signed ADC samples
  localparam int InputBits = 16;

  // m_phase_o: 2^16 per signal period
  localparam int PhaseBits = 16;

  // m_position_o: signed, 2^16 per period
  localparam int PositionBits = 32;

  // m_magnitude_o: unsigned, input LSB units
  localparam int MagnitudeBits = 16;

  // cfg_*_gain_i: unsigned Q2.14, 16384 = 1.0
  localparam int GainFracBits = 14;

  // cfg_quad_i: signed Q1.15
  localparam int QuadFracBits = 15;

  // corrected sin/cos (signed, saturated): the CORDIC's input
  localparam int CorrectedBits = 17;

  // sin' + cos', sin' - cos' of the statistics
  localparam int SumBits = 18;

  // fraction bits appended to x, y in the CORDIC
  localparam int GuardBits = 5;

  // x, y inside the CORDIC (signed)
  localparam int CordicBits = 24;

  // fraction bits of the CORDIC angle z below the phase LSB
  localparam int AngleFracBits = 4;

  // z: 2^20 per period, wraps
  localparam int AngleBits = PhaseBits + AngleFracBits;

  // CORDIC iterations i = 0..iterations-1 (shift i)
  localparam int Iterations = 16;

  // Width of y after iteration 0; after iteration i it is y_bits_first - i, at most cordic_bits.
  // The residual angle after iteration i is below atan(2^-i) and x < 2^23, so |y| < 2^(23 - i); one
  // bit of margin gives 25 - i bits. The hardware keeps only these bits; the model wraps y to them
  // the same way.
  localparam int YBitsFirst = 25;

  // atan(2^-i) / (2 pi) * 2^20, rounded to nearest: the angle step of iteration i. Entry i in bits
  // [20i+19 : 20i].
  localparam logic [Iterations*20-1:0] Atan = {
    20'd5, 20'd10, 20'd20, 20'd41, 20'd81, 20'd163, 20'd326, 20'd652, 20'd1304, 20'd2607, 20'd5213,
    20'd10417, 20'd20753, 20'd40884, 20'd77376, 20'd131072
  };

  // fraction bits of inv_gain
  localparam int InvGainFracBits = 17;

  // Magnitude: x_final = K * r * 2^guard_bits with K = prod sqrt(1 + 2^-2i) = 1.6467602578...;
  // magnitude = round(x_final * inv_gain / 2^(inv_gain_frac_bits + guard_bits)), inv_gain =
  // round(2^17 / K).
  localparam logic [17:0] InvGain = 18'd79594;

  // Schedule (RTL): a sample accepted with s_valid_i at clock edge t leaves on the outputs after
  // edge t + latency - 1, i.e. m_valid_o is high latency cycles after s_valid_i (correction 12
  // edges, iterative CORDIC 16, magnitude and tracking 4: docs/encoder.md).
  localparam int Latency = 32;

  // The statistics registers take the sample at edge t + stats_latency - 1.
  localparam int StatsLatency = 10;

  // Throughput: a sample is taken at edge t only if none was taken at edges t - min_interval + 1 ..
  // t - 1 (the CORDIC's 16 iterations); one presented earlier is dropped (s_ready_o low, s_drop_o
  // high the clock after). The dual ADC converts at most every 68 clocks.
  localparam int MinInterval = 16;

  // |step| above this (a quarter period) is overspeed.
  localparam int MaxStep = 16384;

  /* verilator lint_on UNUSEDPARAM */
endpackage
`default_nettype wire
