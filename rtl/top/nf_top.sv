`default_nettype none
// The FPGA top of the core board (xc7a35t, 100 MHz): every block behind the DSP's register bus.
// Pins: the contract in docs/fpga-flow.md "The top" (shared with the virtual platform and the XDC);
// nf_board adds the EMIF data tri-state. One clock domain, clk_i; rst_ni passes nf_reset_sync
// once here (asynchronous assert, synchronous release) and feeds every block.
//
//   EMIF pins -> nf_emif_bridge -> one-clock reg_re / reg_we -> nf_regs (generated from
//   rtl/top/regmap.json, with its field nets: nf_regs_wiring.svh) -> the blocks, wired to the
//   fields by name:
//     sys:  nf_timebase (microsecond counter, sys.time, the stamp of every byte), nf_irq,
//           nf_watchdog (sys.wdog_*: its expiry forces the PWM gates off);
//     uart: one nf_rx_port (nf_serial_rx + nf_frame_fifo) per instance: fog, incl, compass,
//           gps, spare, host; one nf_frame_engine, the frame assembler of all six in turn;
//     tx:   nf_tx_port (transmit FIFO + nf_uart_tx) on host_txd_o;
//     enc:  nf_enc_port (nf_adc_dual, the dual SPI ADC -> nf_encoder_interp);
//     pwm:  nf_pwm on the H-bridge gates.
// Asynchronous inputs pass a 2-flop synchronizer inside the block that uses them (serial lines in
// nf_uart_rx, the index in nf_adc_dual, the motor fault in nf_pwm, the EMIF strobes in the bridge).
module nf_top #(
  parameter int ClkPerUs = nf_top_pkg::ClkPerUs  // clocks per microsecond: 100 at 100 MHz
) (
  // BEGIN pins: generated from rtl/top/pins.json by scripts/gen_pins.py (target pins_files): do not edit
  // Clock and reset.
  input  logic        clk_i,
  input  logic        rst_ni,
  // DSP EMIF.
  input  logic        emif_ce_ni,
  input  logic        emif_oe_ni,
  input  logic        emif_we_ni,
  input  logic [11:0] emif_a_i,
  input  logic [15:0] emif_d_i,
  output logic [15:0] emif_d_o,
  output logic        emif_d_oe_o,
  output logic        emif_wait_o,
  output logic        irq_o,
  // Serial lines.
  input  logic        fog_rxd_i,
  input  logic        incl_rxd_i,
  input  logic        compass_rxd_i,
  input  logic        gps_rxd_i,
  input  logic        spare_rxd_i,
  input  logic        host_rxd_i,
  output logic        host_txd_o,
  // Encoder ADC and index.
  output logic        adc_cs_no,
  output logic        adc_sclk_o,
  input  logic        adc_sdo_a_i,
  input  logic        adc_sdo_b_i,
  input  logic        enc_index_i,
  // H-bridge.
  output logic        pwm_ah_o,
  output logic        pwm_al_o,
  output logic        pwm_bh_o,
  output logic        pwm_bl_o,
  input  logic        motor_fault_ni,
  // Supervisor.
  output logic        wdog_expired_o
  // END pins
);

  // ---- Reset, time ----------------------------------------------------------------------------

  logic rst_n;

  nf_reset_sync u_reset (
    .clk_i,
    .rst_ni,
    .rst_no (rst_n)
  );

  logic us_tick;

  nf_timebase #(.ClkPerUs(ClkPerUs)) u_time (
    .clk_i,
    .rst_ni    (rst_n),
    .time_o    (sys_time),
    .us_tick_o (us_tick)
  );

  // ---- The bus ----------------------------------------------------------------------------------

  logic        reg_re, reg_we;
  logic [11:0] reg_addr;
  logic [15:0] reg_wdata, reg_rdata;

  nf_emif_bridge u_bridge (
    .clk_i,
    .rst_ni      (rst_n),
    .emif_ce_ni,
    .emif_oe_ni,
    .emif_we_ni,
    .emif_a_i,
    .emif_d_i,
    .emif_d_o,
    .emif_d_oe_o,
    .emif_wait_o,
    .reg_re_o    (reg_re),
    .reg_we_o    (reg_we),
    .reg_addr_o  (reg_addr),
    .reg_wdata_o (reg_wdata),
    .reg_rdata_i (reg_rdata)
  );

  // ---- The register fields and nf_regs (generated from regmap.json) ---------------------------
  // One net per field (per register without fields) and block: <block>_<register>[_<field>]_<kind>
  // (q, pulse, we, re, set; ro inputs have no kind); uart's instances side by side, instance i at
  // [i * W +: W] with W = nf_regmap_pkg::UART_<REGISTER>[_<FIELD>]_WIDTH.
`include "nf_regs_wiring.svh"

  // ---- Serial receive ports: one nf_rx_port per uart instance, one nf_frame_engine for all ----

  localparam int NPorts = nf_regmap_pkg::UART_COUNT;

  logic [NPorts-1:0] rxd, rx_irq_event, rx_irq_level;
  // The engine's side of each port (port i in slice i) and its one frame stream.
  logic [NPorts-1:0]    asm_valid, asm_ready, asm_err, asm_gap, fr_valid;
  logic [NPorts*8-1:0]  asm_data;
  logic [NPorts*32-1:0] asm_time;
  logic                 fe_valid, fe_first, fe_last;
  logic [$clog2(NPorts)-1:0] fe_port;
  logic [7:0]           fe_data;
  logic [31:0]          fe_time;

  // The profiles and counters are the uart fields' nets as they are: instance i in slice i.
  nf_frame_engine #(.NPorts(NPorts)) u_frames (
    .clk_i,
    .rst_ni              (rst_n),
    .s_valid_i           (asm_valid),
    .s_ready_o           (asm_ready),
    .s_data_i            (asm_data),
    .s_time_i            (asm_time),
    .s_err_i             (asm_err),
    .s_gap_i             (asm_gap),
    .cfg_sync_i          (uart_sync_q),
    .cfg_sync_len_i      (uart_frame_cfg_sync_len_q),
    .cfg_frame_len_i     (uart_frame_cfg_frame_len_q),
    .cfg_checksum_i      (uart_frame_cfg_checksum_q),
    .cfg_checksum_from_i (uart_checksum_from_q),
    .m_valid_o           (fe_valid),
    .m_port_o            (fe_port),
    .m_data_o            (fe_data),
    .m_first_o           (fe_first),
    .m_last_o            (fe_last),
    .m_time_o            (fe_time),
    .cnt_good_o          (uart_cnt_good),
    .cnt_checksum_o      (uart_cnt_checksum),
    .cnt_skipped_o       (uart_cnt_skipped),
    .cnt_overrun_o       (uart_cnt_overrun),
    .cnt_line_err_o      (uart_cnt_line_err)
  );

  // Instance order: nf_regmap_pkg::UART_<NAME>_IDX.
  assign rxd[nf_regmap_pkg::UART_FOG_IDX]     = fog_rxd_i;
  assign rxd[nf_regmap_pkg::UART_INCL_IDX]    = incl_rxd_i;
  assign rxd[nf_regmap_pkg::UART_COMPASS_IDX] = compass_rxd_i;
  assign rxd[nf_regmap_pkg::UART_GPS_IDX]     = gps_rxd_i;
  assign rxd[nf_regmap_pkg::UART_SPARE_IDX]   = spare_rxd_i;
  assign rxd[nf_regmap_pkg::UART_HOST_IDX]    = host_rxd_i;

  for (genvar i = 0; i < NPorts; i++) begin : g_rx
    // Field widths (nf_regmap_pkg): instance i's slice of a field's net is [i * W +: W].
    localparam int WPar = nf_regmap_pkg::UART_CTRL_PARITY_WIDTH;
    localparam int WBaud = nf_regmap_pkg::UART_BAUD_BITS;
    localparam int WLen = nf_regmap_pkg::UART_FRAME_CFG_FRAME_LEN_WIDTH;
    localparam int WCnt = nf_regmap_pkg::UART_STATUS_FIFO_COUNT_WIDTH;
    localparam int WDat = nf_regmap_pkg::UART_RX_DATA_DATA_WIDTH;
    localparam int WFlg = nf_regmap_pkg::UART_RX_DATA_FLAGS_WIDTH;
    localparam int WFrm = nf_regmap_pkg::UART_FRAME_DATA_DATA_WIDTH;

    nf_rx_port u_port (
      .clk_i,
      .rst_ni                     (rst_n),
      .rxd_i                      (rxd[i]),
      .time_us_i                  (sys_time),
      .ctrl_parity_i              (uart_ctrl_parity_q[i*WPar +: WPar]),
      .ctrl_stop2_i               (uart_ctrl_stop2_q[i]),
      .ctrl_frame_en_i            (uart_ctrl_frame_en_q[i]),
      .baud_i                     (uart_baud_q[i*WBaud +: WBaud]),
      .frame_cfg_frame_len_i      (uart_frame_cfg_frame_len_q[i*WLen +: WLen]),
      .cmd_clear_overrun_i        (uart_cmd_clear_overrun_pulse[i]),
      .cmd_clear_frame_overflow_i (uart_cmd_clear_frame_overflow_pulse[i]),
      .rx_data_re_i               (uart_rx_data_re[i]),
      .frame_data_re_i            (uart_frame_data_re[i]),
      .status_fifo_count_o        (uart_status_fifo_count[i*WCnt +: WCnt]),
      .status_overrun_o           (uart_status_overrun[i]),
      .status_byte_valid_o        (uart_status_byte_valid[i]),
      .status_frame_valid_o       (uart_status_frame_valid[i]),
      .status_frame_overflow_o    (uart_status_frame_overflow[i]),
      .rx_data_data_o             (uart_rx_data_data[i*WDat +: WDat]),
      .rx_data_flags_o            (uart_rx_data_flags[i*WFlg +: WFlg]),
      .rx_data_gap_o              (uart_rx_data_gap[i]),
      .rx_data_valid_o            (uart_rx_data_valid[i]),
      .byte_time_o                (uart_byte_time[i*32 +: 32]),
      .frame_data_data_o          (uart_frame_data_data[i*WFrm +: WFrm]),
      .frame_data_first_o         (uart_frame_data_first[i]),
      .frame_data_last_o          (uart_frame_data_last[i]),
      .frame_data_valid_o         (uart_frame_data_valid[i]),
      .frame_time_o               (uart_frame_time[i*32 +: 32]),
      .overrun_count_o            (uart_overrun_count[i*16 +: 16]),
      .frame_fifo_count_o         (uart_frame_fifo_count[i*16 +: 16]),
      .frame_drop_count_o         (uart_frame_drop_count[i*16 +: 16]),
      .asm_valid_o                (asm_valid[i]),
      .asm_ready_i                (asm_ready[i]),
      .asm_data_o                 (asm_data[i*8 +: 8]),
      .asm_time_o                 (asm_time[i*32 +: 32]),
      .asm_err_o                  (asm_err[i]),
      .asm_gap_o                  (asm_gap[i]),
      .fr_valid_i                 (fr_valid[i]),
      .fr_data_i                  (fe_data),
      .fr_first_i                 (fe_first),
      .fr_last_i                  (fe_last),
      .fr_time_i                  (fe_time),
      .irq_event_o                (rx_irq_event[i]),
      .irq_level_o                (rx_irq_level[i])
    );
    assign fr_valid[i] = fe_valid && (fe_port == $clog2(NPorts)'(i));
  end

  // ---- Output port -----------------------------------------------------------------------------

  nf_tx_port u_tx (
    .clk_i,
    .rst_ni          (rst_n),
    .cfg_baud_inc_i  (tx_baud_q),
    .cfg_parity_i    (tx_ctrl_parity_q),
    .cfg_stop2_i     (tx_ctrl_stop2_q),
    .wr_i            (tx_data_we),
    .wr_data_i       (tx_data_wdata),
    .clear_dropped_i (tx_cmd_clear_dropped_pulse),
    .txd_o           (host_txd_o),
    .free_o          (tx_status_free),
    .busy_o          (tx_status_busy),
    .empty_o         (tx_status_empty),
    .dropped_o       (tx_status_dropped)
  );

  // ---- Encoder ---------------------------------------------------------------------------------

  nf_enc_port u_enc (
    .clk_i,
    .rst_ni                   (rst_n),
    .adc_cs_no,
    .adc_sclk_o,
    .adc_sdo_a_i,
    .adc_sdo_b_i,
    .index_i                  (enc_index_i),
    .ctrl_adc_en_i            (enc_ctrl_adc_en_q),
    .cmd_clear_i              (enc_cmd_clear_pulse),
    .cmd_stat_clear_i         (enc_cmd_stat_clear_pulse),
    .cmd_fault_clear_i        (enc_cmd_fault_clear_pulse),
    .adc_period_i             (enc_adc_period_q),
    .sin_offset_i             (enc_sin_offset_q),
    .cos_offset_i             (enc_cos_offset_q),
    .sin_gain_i               (enc_sin_gain_q),
    .cos_gain_i               (enc_cos_gain_q),
    .quad_i                   (enc_quad_q),
    .amp_min_i                (enc_amp_min_q),
    .amp_max_i                (enc_amp_max_q),
    .position_re_i            (enc_position_re),
    .position_o               (enc_position),
    .phase_o                  (enc_phase),
    .magnitude_o              (enc_magnitude),
    .index_position_o         (enc_index_position),
    .status_index_seen_o      (enc_status_index_seen),
    .status_fault_amplitude_o (enc_status_fault_amplitude),
    .status_fault_overspeed_o (enc_status_fault_overspeed),
    .status_amplitude_now_o   (enc_status_amplitude_now),
    .status_sample_count_o    (enc_status_sample_count),
    .stat_sin_min_o           (enc_stat_sin_min),
    .stat_sin_max_o           (enc_stat_sin_max),
    .stat_cos_min_o           (enc_stat_cos_min),
    .stat_cos_max_o           (enc_stat_cos_max),
    .stat_sum_min_o           (enc_stat_sum_min),
    .stat_sum_max_o           (enc_stat_sum_max),
    .stat_diff_min_o          (enc_stat_diff_min),
    .stat_diff_max_o          (enc_stat_diff_max)
  );

  // ---- Motor PWM and the watchdog ------------------------------------------------------------

  logic wdog_expired, wdog_off, pwm_period_start;

  nf_watchdog u_wdog (
    .clk_i,
    .rst_ni        (rst_n),
    .us_tick_i     (us_tick),
    .cfg_timeout_i (sys_wdog_timeout_q),
    .kick_i        (sys_wdog_kick_we),
    .kick_data_i   (sys_wdog_kick_wdata),
    .expired_o     (wdog_expired)
  );

  assign sys_wdog_status_set = wdog_expired ? nf_regmap_pkg::SYS_WDOG_STATUS_EXPIRED_MASK : 16'h0;
  // While sys.wdog_status.expired is set the gates are off (the firmware kicks, then clears it).
  assign wdog_off            = sys_wdog_status_q[nf_regmap_pkg::SYS_WDOG_STATUS_EXPIRED_LSB];

  nf_pwm u_pwm (
    .clk_i,
    .rst_ni          (rst_n),
    .cfg_top_i       (pwm_top_q),
    .cfg_deadtime_i  (pwm_deadtime_q),
    .duty_i          (pwm_duty_q),
    .duty_valid_i    (pwm_duty_we),
    .enable_i        (pwm_ctrl_enable_q && !wdog_off),
    .fault_ni        (motor_fault_ni),
    .fault_clear_i   (pwm_cmd_fault_clear_pulse),
    .cfg_watchdog_i  (pwm_watchdog_q),
    .ah_o            (pwm_ah_o),
    .al_o            (pwm_al_o),
    .bh_o            (pwm_bh_o),
    .bl_o            (pwm_bl_o),
    .fault_latched_o (pwm_status_fault_latched),
    .period_start_o  (pwm_period_start),
    .watchdog_o      (pwm_status_watchdog)
  );

  logic [15:0] periods_q, periods_d;

  assign periods_d = pwm_period_start ? periods_q + 16'd1 : periods_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      periods_q <= '0;
    end else begin
      periods_q <= periods_d;
    end
  end

  assign pwm_period_count = periods_q;
  assign wdog_expired_o   = wdog_off;

  // ---- Interrupts: each source to its sys.irq_status field by name ----------------------------

  localparam int NIrq = nf_regmap_pkg::SYS_IRQ_STATUS_BITS;

  logic [NIrq-1:0] irq_event, irq_edge, irq_level;
  logic            fault_any;

  assign fault_any = pwm_status_fault_latched || pwm_status_watchdog || enc_status_fault_amplitude ||
                     enc_status_fault_overspeed || wdog_expired;

  // The receive ports: events, and levels for sys.irq_raw.
  assign irq_event[nf_regmap_pkg::SYS_IRQ_STATUS_FOG_LSB]        = rx_irq_event[nf_regmap_pkg::UART_FOG_IDX];
  assign irq_event[nf_regmap_pkg::SYS_IRQ_STATUS_INCL_LSB]       = rx_irq_event[nf_regmap_pkg::UART_INCL_IDX];
  assign irq_event[nf_regmap_pkg::SYS_IRQ_STATUS_COMPASS_LSB]    = rx_irq_event[nf_regmap_pkg::UART_COMPASS_IDX];
  assign irq_event[nf_regmap_pkg::SYS_IRQ_STATUS_GPS_LSB]        = rx_irq_event[nf_regmap_pkg::UART_GPS_IDX];
  assign irq_event[nf_regmap_pkg::SYS_IRQ_STATUS_SPARE_LSB]      = rx_irq_event[nf_regmap_pkg::UART_SPARE_IDX];
  assign irq_event[nf_regmap_pkg::SYS_IRQ_STATUS_HOST_LSB]       = rx_irq_event[nf_regmap_pkg::UART_HOST_IDX];
  assign irq_level[nf_regmap_pkg::SYS_IRQ_STATUS_FOG_LSB]        = rx_irq_level[nf_regmap_pkg::UART_FOG_IDX];
  assign irq_level[nf_regmap_pkg::SYS_IRQ_STATUS_INCL_LSB]       = rx_irq_level[nf_regmap_pkg::UART_INCL_IDX];
  assign irq_level[nf_regmap_pkg::SYS_IRQ_STATUS_COMPASS_LSB]    = rx_irq_level[nf_regmap_pkg::UART_COMPASS_IDX];
  assign irq_level[nf_regmap_pkg::SYS_IRQ_STATUS_GPS_LSB]        = rx_irq_level[nf_regmap_pkg::UART_GPS_IDX];
  assign irq_level[nf_regmap_pkg::SYS_IRQ_STATUS_SPARE_LSB]      = rx_irq_level[nf_regmap_pkg::UART_SPARE_IDX];
  assign irq_level[nf_regmap_pkg::SYS_IRQ_STATUS_HOST_LSB]       = rx_irq_level[nf_regmap_pkg::UART_HOST_IDX];
  // The PWM period: an event; the faults and the transmit FIFO empty: levels, their rising edge.
  assign irq_event[nf_regmap_pkg::SYS_IRQ_STATUS_PWM_PERIOD_LSB] = pwm_period_start;
  assign irq_level[nf_regmap_pkg::SYS_IRQ_STATUS_PWM_PERIOD_LSB] = pwm_period_start;
  assign irq_event[nf_regmap_pkg::SYS_IRQ_STATUS_FAULT_LSB]      = 1'b0;
  assign irq_level[nf_regmap_pkg::SYS_IRQ_STATUS_FAULT_LSB]      = fault_any;
  assign irq_event[nf_regmap_pkg::SYS_IRQ_STATUS_TX_EMPTY_LSB]   = 1'b0;
  assign irq_level[nf_regmap_pkg::SYS_IRQ_STATUS_TX_EMPTY_LSB]   = tx_status_empty;
  assign irq_edge = irq_level & (nf_regmap_pkg::SYS_IRQ_STATUS_FAULT_MASK[NIrq-1:0] |
                                 nf_regmap_pkg::SYS_IRQ_STATUS_TX_EMPTY_MASK[NIrq-1:0]);

  nf_irq #(.N(NIrq)) u_irq (
    .clk_i,
    .rst_ni       (rst_n),
    .event_i      (irq_event),
    .edge_i       (irq_edge),
    .level_i      (irq_level),
    .status_q_i   (sys_irq_status_q),
    .enable_q_i   (sys_irq_enable_q),
    .status_set_o (sys_irq_status_set),
    .raw_o        (sys_irq_raw),
    .irq_o
  );

  // Register bits no block takes (sys.scratch drives nothing: the bus test).
  logic unused;
  assign unused = ^{sys_scratch_q, sys_wdog_status_q};

endmodule
`default_nettype wire
