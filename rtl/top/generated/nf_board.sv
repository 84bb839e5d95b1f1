`default_nettype none
// Generated from rtl/top/pins.json by scripts/gen_pins.py: do not edit
// (change the json, then cmake --build --preset ci --target pins_files).
// The board wrapper: nf_top with its inout pins as the bidirectional pins they are on the board
// (constraints/nf_top_xc7a35t.xdc names these ports). The tri-state buffers are the only logic
// here; synthesis maps them to the pins' IOBUFs. Simulation and the virtual platform use
// nf_top, whose pins have no inout.
module nf_board (
  input  wire        clk_i,
  input  wire        rst_ni,
  input  wire        emif_ce_ni,
  input  wire        emif_oe_ni,
  input  wire        emif_we_ni,
  input  wire [11:0] emif_a_i,
  inout  wire [15:0] emif_d_io,
  output wire        emif_wait_o,
  output wire        irq_o,
  input  wire        fog_rxd_i,
  input  wire        incl_rxd_i,
  input  wire        compass_rxd_i,
  input  wire        gps_rxd_i,
  input  wire        spare_rxd_i,
  input  wire        host_rxd_i,
  output wire        host_txd_o,
  output wire        adc_cs_no,
  output wire        adc_sclk_o,
  input  wire        adc_sdo_a_i,
  input  wire        adc_sdo_b_i,
  input  wire        enc_index_i,
  output wire        pwm_ah_o,
  output wire        pwm_al_o,
  output wire        pwm_bh_o,
  output wire        pwm_bl_o,
  input  wire        motor_fault_ni,
  output wire        wdog_expired_o
);

  wire [15:0] emif_d_io_out;
  wire        emif_d_io_oe;

  nf_top u_top (
    .clk_i,
    .rst_ni,
    .emif_ce_ni,
    .emif_oe_ni,
    .emif_we_ni,
    .emif_a_i,
    .emif_d_i    (emif_d_io),
    .emif_d_o    (emif_d_io_out),
    .emif_d_oe_o (emif_d_io_oe),
    .emif_wait_o,
    .irq_o,
    .fog_rxd_i,
    .incl_rxd_i,
    .compass_rxd_i,
    .gps_rxd_i,
    .spare_rxd_i,
    .host_rxd_i,
    .host_txd_o,
    .adc_cs_no,
    .adc_sclk_o,
    .adc_sdo_a_i,
    .adc_sdo_b_i,
    .enc_index_i,
    .pwm_ah_o,
    .pwm_al_o,
    .pwm_bh_o,
    .pwm_bl_o,
    .motor_fault_ni,
    .wdog_expired_o
  );

  assign emif_d_io = emif_d_io_oe ? emif_d_io_out : 16'hzzzz;

endmodule
`default_nettype wire
