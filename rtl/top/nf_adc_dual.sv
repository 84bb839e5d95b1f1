`default_nettype none
// Interface of the dual simultaneous-sampling SPI ADC that digitizes the encoder's sin and cos
// (pin contract of nf_top): one conversion every cfg_period_i clocks while cfg_en_i, the pair out
// as one sample for nf_encoder_interp (s_valid_o for one clock with s_sin_o, s_cos_o, s_index_o).
//
// One conversion, edge E0 = its start (cs_no falls; the ADC samples both channels there and puts
// bit 15 of each two's-complement result on sdo_a / sdo_b):
//   sclk_o = bit 1 of a clock count 0..63 from E0: 2 clocks low, 2 high (f_clk / 4), idle low.
//   Rising edges of sclk at E0 + 2 + 4k (k = 0..15): the FPGA samples sdo there (into an input
//   register, shifted in one clock later); the ADC shifts its next bit out at each falling edge.
//   At E0 + 64 sclk returns low, cs_no rises and the sample leaves (s_valid_o high after that
//   edge, the first sample one clock later than cs_no rises).
// Conversion starts are cfg_period_i clocks apart, at least MinPeriod (a conversion takes 65
// clocks, and cs_no stays high a few clocks between two); a smaller value is taken as MinPeriod.
// cfg_en_i low stops new conversions; one that has started finishes. The first conversion starts
// in the clock after cfg_en_i rises.
// index_i (asynchronous) passes nf_sync2; its level at the conversion start goes with the sample.
// Model: nf::ref::top::AdcDual (refmodel/top/adc_dual.hpp).
module nf_adc_dual #(
  parameter int MinPeriod = nf_top_pkg::AdcMinPeriod
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        cfg_en_i,
  input  logic [15:0] cfg_period_i,
  // Pins.
  output logic        adc_cs_no,
  output logic        adc_sclk_o,
  input  logic        adc_sdo_a_i,
  input  logic        adc_sdo_b_i,
  input  logic        index_i,
  // Samples.
  output logic        s_valid_o,
  output logic [15:0] s_sin_o,
  output logic [15:0] s_cos_o,
  output logic        s_index_o
);

  localparam logic [15:0] MinPeriodW = 16'(MinPeriod);

  logic index_sync;

  nf_sync2 #(.Width(1), .ResetValue(1'b0)) u_sync_index (
    .clk_i,
    .rst_ni,
    .d_i (index_i),
    .q_o (index_sync)
  );

  logic        busy_q, busy_d, cs_n_q, cs_n_d, sclk_q, sclk_d, valid_q, valid_d;
  logic        index_q, index_d, sdo_a_q, sdo_b_q;
  logic [5:0]  bit_cnt_q, bit_cnt_d;
  logic [15:0] timer_q, timer_d, period_m1, shift_a_q, shift_a_d, shift_b_q, shift_b_d;
  logic        start, shift_now, sclk_next;
  logic [5:0]  bit_cnt_next;
  logic [15:0] shift_a_in, shift_b_in;

  // max(cfg_period_i, MinPeriod) - 1, the compare and the decrement side by side (one carry chain
  // deep, not two).
  assign period_m1 = (cfg_period_i < MinPeriodW) ? MinPeriodW - 16'd1 : cfg_period_i - 16'd1;
  assign start  = cfg_en_i && !busy_q && (timer_q == 16'd0);
  // Constant selects outside always_comb (Icarus 11).
  assign bit_cnt_next = bit_cnt_q + 6'd1;
  // The input registers took sdo at the rising edge (count 1 -> 2 mod 4); shift it in now.
  assign sclk_next  = bit_cnt_next[1];
  assign shift_now  = (bit_cnt_q[1:0] == 2'd2);
  assign shift_a_in = {shift_a_q[14:0], sdo_a_q};
  assign shift_b_in = {shift_b_q[14:0], sdo_b_q};

  always_comb begin
    busy_d    = busy_q;
    cs_n_d    = cs_n_q;
    sclk_d    = sclk_q;
    bit_cnt_d = bit_cnt_q;
    timer_d   = (timer_q != 16'd0) ? timer_q - 16'd1 : 16'd0;
    shift_a_d = shift_a_q;
    shift_b_d = shift_b_q;
    index_d   = index_q;
    valid_d   = 1'b0;
    if (start) begin
      busy_d    = 1'b1;
      cs_n_d    = 1'b0;
      sclk_d    = 1'b0;
      bit_cnt_d = 6'd0;
      timer_d   = period_m1;
      index_d   = index_sync;
    end else if (busy_q) begin
      bit_cnt_d = bit_cnt_next;
      if (shift_now) begin
        shift_a_d = shift_a_in;
        shift_b_d = shift_b_in;
      end
      if (bit_cnt_q == 6'd63) begin
        busy_d  = 1'b0;
        cs_n_d  = 1'b1;
        sclk_d  = 1'b0;
        valid_d = 1'b1;
      end else begin
        sclk_d = sclk_next;
      end
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      busy_q    <= 1'b0;
      cs_n_q    <= 1'b1;
      sclk_q    <= 1'b0;
      valid_q   <= 1'b0;
      bit_cnt_q <= '0;
      timer_q   <= '0;
    end else begin
      busy_q    <= busy_d;
      cs_n_q    <= cs_n_d;
      sclk_q    <= sclk_d;
      valid_q   <= valid_d;
      bit_cnt_q <= bit_cnt_d;
      timer_q   <= timer_d;
    end
  end

  // Data registers: the sdo input registers (every clock) and the shift registers; no reset.
  always_ff @(posedge clk_i) begin
    sdo_a_q   <= adc_sdo_a_i;
    sdo_b_q   <= adc_sdo_b_i;
    shift_a_q <= shift_a_d;
    shift_b_q <= shift_b_d;
    index_q   <= index_d;
  end

  assign adc_cs_no  = cs_n_q;
  assign adc_sclk_o = sclk_q;
  assign s_valid_o  = valid_q;
  assign s_sin_o    = shift_a_q;
  assign s_cos_o    = shift_b_q;
  assign s_index_o  = index_q;

endmodule
`default_nettype wire
