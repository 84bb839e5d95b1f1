`default_nettype none
// The FPGA top of the core board (xc7a35t, 100 MHz): every block behind the DSP's register bus.
// Pins: the contract in docs/fpga-flow.md "The top" (shared with the virtual platform and the XDC);
// nf_board adds the EMIF data tri-state. One clock domain, clk_i; rst_ni passes nf_reset_sync
// once here (asynchronous assert, synchronous release) and feeds every block.
//
//   EMIF pins -> nf_emif_bridge -> one-clock reg_re / reg_we -> nf_regs (generated from
//   rtl/top/regmap.json) -> the blocks' configuration, strobes and status:
//     sys:  nf_timebase (microsecond counter, sys.time, the stamp of every byte), nf_irq,
//           nf_watchdog (sys.wdog_*: its expiry forces the PWM gates off);
//     uart: 6 x nf_rx_port (nf_serial_port + nf_frame_fifo): fog, incl, compass, gps, spare, host;
//     tx:   nf_tx_port (transmit FIFO + nf_uart_tx) on host_txd_o;
//     enc:  nf_adc_dual (dual SPI ADC) -> nf_encoder_interp;
//     pwm:  nf_pwm on the H-bridge gates.
// Asynchronous inputs pass a 2-flop synchronizer inside the block that uses them (serial lines in
// nf_uart_rx, the index in nf_adc_dual, the motor fault in nf_pwm, the EMIF strobes in the bridge).
module nf_top #(
  parameter int ClkPerUs = 100  // clocks per microsecond: 100 at 100 MHz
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

  logic [31:0] time_us;
  logic        us_tick;

  nf_timebase #(.ClkPerUs(ClkPerUs)) u_time (
    .clk_i,
    .rst_ni    (rst_n),
    .time_o    (time_us),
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

  // ---- Register signals (names as nf_regs' ports without the _i / _o) ---------------------------

  logic [15:0] sys_scratch_q, sys_irq_status_set, sys_irq_status_q, sys_irq_enable_q, sys_irq_raw;
  logic [15:0] sys_wdog_timeout_q, sys_wdog_kick_wdata, sys_wdog_status_set, sys_wdog_status_q;
  logic        sys_wdog_kick_we;
  logic [15:0] uart_fog_ctrl_q, uart_fog_frame_cfg_q, uart_fog_checksum_from_q, uart_fog_cmd_pulse;
  logic [31:0] uart_fog_baud_q, uart_fog_sync_q;
  logic [15:0] uart_fog_status, uart_fog_rx_data, uart_fog_frame_data, uart_fog_overrun_count;
  logic [15:0] uart_fog_frame_fifo_count, uart_fog_frame_drop_count;
  logic [31:0] uart_fog_byte_time, uart_fog_frame_time, uart_fog_cnt_good, uart_fog_cnt_checksum;
  logic [31:0] uart_fog_cnt_skipped, uart_fog_cnt_overrun, uart_fog_cnt_line_err;
  logic        uart_fog_rx_data_re, uart_fog_frame_data_re, uart_fog_irq_event, uart_fog_irq_level;
  logic [15:0] uart_incl_ctrl_q, uart_incl_frame_cfg_q, uart_incl_checksum_from_q, uart_incl_cmd_pulse;
  logic [31:0] uart_incl_baud_q, uart_incl_sync_q;
  logic [15:0] uart_incl_status, uart_incl_rx_data, uart_incl_frame_data, uart_incl_overrun_count;
  logic [15:0] uart_incl_frame_fifo_count, uart_incl_frame_drop_count;
  logic [31:0] uart_incl_byte_time, uart_incl_frame_time, uart_incl_cnt_good, uart_incl_cnt_checksum;
  logic [31:0] uart_incl_cnt_skipped, uart_incl_cnt_overrun, uart_incl_cnt_line_err;
  logic        uart_incl_rx_data_re, uart_incl_frame_data_re, uart_incl_irq_event, uart_incl_irq_level;
  logic [15:0] uart_compass_ctrl_q, uart_compass_frame_cfg_q, uart_compass_checksum_from_q, uart_compass_cmd_pulse;
  logic [31:0] uart_compass_baud_q, uart_compass_sync_q;
  logic [15:0] uart_compass_status, uart_compass_rx_data, uart_compass_frame_data, uart_compass_overrun_count;
  logic [15:0] uart_compass_frame_fifo_count, uart_compass_frame_drop_count;
  logic [31:0] uart_compass_byte_time, uart_compass_frame_time, uart_compass_cnt_good, uart_compass_cnt_checksum;
  logic [31:0] uart_compass_cnt_skipped, uart_compass_cnt_overrun, uart_compass_cnt_line_err;
  logic        uart_compass_rx_data_re, uart_compass_frame_data_re, uart_compass_irq_event, uart_compass_irq_level;
  logic [15:0] uart_gps_ctrl_q, uart_gps_frame_cfg_q, uart_gps_checksum_from_q, uart_gps_cmd_pulse;
  logic [31:0] uart_gps_baud_q, uart_gps_sync_q;
  logic [15:0] uart_gps_status, uart_gps_rx_data, uart_gps_frame_data, uart_gps_overrun_count;
  logic [15:0] uart_gps_frame_fifo_count, uart_gps_frame_drop_count;
  logic [31:0] uart_gps_byte_time, uart_gps_frame_time, uart_gps_cnt_good, uart_gps_cnt_checksum;
  logic [31:0] uart_gps_cnt_skipped, uart_gps_cnt_overrun, uart_gps_cnt_line_err;
  logic        uart_gps_rx_data_re, uart_gps_frame_data_re, uart_gps_irq_event, uart_gps_irq_level;
  logic [15:0] uart_spare_ctrl_q, uart_spare_frame_cfg_q, uart_spare_checksum_from_q, uart_spare_cmd_pulse;
  logic [31:0] uart_spare_baud_q, uart_spare_sync_q;
  logic [15:0] uart_spare_status, uart_spare_rx_data, uart_spare_frame_data, uart_spare_overrun_count;
  logic [15:0] uart_spare_frame_fifo_count, uart_spare_frame_drop_count;
  logic [31:0] uart_spare_byte_time, uart_spare_frame_time, uart_spare_cnt_good, uart_spare_cnt_checksum;
  logic [31:0] uart_spare_cnt_skipped, uart_spare_cnt_overrun, uart_spare_cnt_line_err;
  logic        uart_spare_rx_data_re, uart_spare_frame_data_re, uart_spare_irq_event, uart_spare_irq_level;
  logic [15:0] uart_host_ctrl_q, uart_host_frame_cfg_q, uart_host_checksum_from_q, uart_host_cmd_pulse;
  logic [31:0] uart_host_baud_q, uart_host_sync_q;
  logic [15:0] uart_host_status, uart_host_rx_data, uart_host_frame_data, uart_host_overrun_count;
  logic [15:0] uart_host_frame_fifo_count, uart_host_frame_drop_count;
  logic [31:0] uart_host_byte_time, uart_host_frame_time, uart_host_cnt_good, uart_host_cnt_checksum;
  logic [31:0] uart_host_cnt_skipped, uart_host_cnt_overrun, uart_host_cnt_line_err;
  logic        uart_host_rx_data_re, uart_host_frame_data_re, uart_host_irq_event, uart_host_irq_level;
  logic [15:0] tx_ctrl_q, tx_data_wdata, tx_status, tx_cmd_pulse;
  logic [31:0] tx_baud_q;
  logic        tx_data_we;
  logic [15:0] enc_ctrl_q, enc_cmd_pulse, enc_adc_period_q, enc_sin_offset_q, enc_cos_offset_q;
  logic [15:0] enc_sin_gain_q, enc_cos_gain_q, enc_quad_q, enc_amp_min_q, enc_amp_max_q;
  logic [31:0] enc_position, enc_index_position;
  logic        enc_capture;  // a read of enc.position: phase and magnitude are captured with it
  logic [15:0] enc_phase, enc_magnitude, enc_status;
  logic [15:0] enc_stat_sin_min, enc_stat_sin_max, enc_stat_cos_min, enc_stat_cos_max;
  logic [15:0] enc_stat_sum_min, enc_stat_sum_max, enc_stat_diff_min, enc_stat_diff_max;
  logic [15:0] pwm_ctrl_q, pwm_cmd_pulse, pwm_top_q, pwm_deadtime_q, pwm_duty_q, pwm_watchdog_q;
  logic [15:0] pwm_status, pwm_period_count;
  logic        pwm_duty_we;

  nf_regs u_regs (
    .clk_i,
    .rst_ni                (rst_n),
    .reg_we_i              (reg_we),
    .reg_re_i              (reg_re),
    .reg_addr_i            (reg_addr),
    .reg_wdata_i           (reg_wdata),
    .reg_rdata_o           (reg_rdata),
    .sys_scratch_q_o       (sys_scratch_q),
    .sys_time_i            (time_us),
    .sys_irq_status_set_i  (sys_irq_status_set),
    .sys_irq_status_q_o    (sys_irq_status_q),
    .sys_irq_enable_q_o    (sys_irq_enable_q),
    .sys_irq_raw_i         (sys_irq_raw),
    .sys_wdog_timeout_q_o  (sys_wdog_timeout_q),
    .sys_wdog_kick_wdata_o (sys_wdog_kick_wdata),
    .sys_wdog_kick_we_o    (sys_wdog_kick_we),
    .sys_wdog_status_set_i (sys_wdog_status_set),
    .sys_wdog_status_q_o   (sys_wdog_status_q),
    .uart_fog_ctrl_q_o               (uart_fog_ctrl_q),
    .uart_fog_baud_q_o               (uart_fog_baud_q),
    .uart_fog_sync_q_o               (uart_fog_sync_q),
    .uart_fog_frame_cfg_q_o          (uart_fog_frame_cfg_q),
    .uart_fog_checksum_from_q_o      (uart_fog_checksum_from_q),
    .uart_fog_status_i               (uart_fog_status),
    .uart_fog_cmd_pulse_o            (uart_fog_cmd_pulse),
    .uart_fog_rx_data_i              (uart_fog_rx_data),
    .uart_fog_rx_data_re_o           (uart_fog_rx_data_re),
    .uart_fog_byte_time_i            (uart_fog_byte_time),
    .uart_fog_frame_data_i           (uart_fog_frame_data),
    .uart_fog_frame_data_re_o        (uart_fog_frame_data_re),
    .uart_fog_frame_time_i           (uart_fog_frame_time),
    .uart_fog_overrun_count_i        (uart_fog_overrun_count),
    .uart_fog_cnt_good_i             (uart_fog_cnt_good),
    .uart_fog_cnt_checksum_i         (uart_fog_cnt_checksum),
    .uart_fog_cnt_skipped_i          (uart_fog_cnt_skipped),
    .uart_fog_cnt_overrun_i          (uart_fog_cnt_overrun),
    .uart_fog_cnt_line_err_i         (uart_fog_cnt_line_err),
    .uart_fog_frame_fifo_count_i     (uart_fog_frame_fifo_count),
    .uart_fog_frame_drop_count_i     (uart_fog_frame_drop_count),
    .uart_incl_ctrl_q_o              (uart_incl_ctrl_q),
    .uart_incl_baud_q_o              (uart_incl_baud_q),
    .uart_incl_sync_q_o              (uart_incl_sync_q),
    .uart_incl_frame_cfg_q_o         (uart_incl_frame_cfg_q),
    .uart_incl_checksum_from_q_o     (uart_incl_checksum_from_q),
    .uart_incl_status_i              (uart_incl_status),
    .uart_incl_cmd_pulse_o           (uart_incl_cmd_pulse),
    .uart_incl_rx_data_i             (uart_incl_rx_data),
    .uart_incl_rx_data_re_o          (uart_incl_rx_data_re),
    .uart_incl_byte_time_i           (uart_incl_byte_time),
    .uart_incl_frame_data_i          (uart_incl_frame_data),
    .uart_incl_frame_data_re_o       (uart_incl_frame_data_re),
    .uart_incl_frame_time_i          (uart_incl_frame_time),
    .uart_incl_overrun_count_i       (uart_incl_overrun_count),
    .uart_incl_cnt_good_i            (uart_incl_cnt_good),
    .uart_incl_cnt_checksum_i        (uart_incl_cnt_checksum),
    .uart_incl_cnt_skipped_i         (uart_incl_cnt_skipped),
    .uart_incl_cnt_overrun_i         (uart_incl_cnt_overrun),
    .uart_incl_cnt_line_err_i        (uart_incl_cnt_line_err),
    .uart_incl_frame_fifo_count_i    (uart_incl_frame_fifo_count),
    .uart_incl_frame_drop_count_i    (uart_incl_frame_drop_count),
    .uart_compass_ctrl_q_o           (uart_compass_ctrl_q),
    .uart_compass_baud_q_o           (uart_compass_baud_q),
    .uart_compass_sync_q_o           (uart_compass_sync_q),
    .uart_compass_frame_cfg_q_o      (uart_compass_frame_cfg_q),
    .uart_compass_checksum_from_q_o  (uart_compass_checksum_from_q),
    .uart_compass_status_i           (uart_compass_status),
    .uart_compass_cmd_pulse_o        (uart_compass_cmd_pulse),
    .uart_compass_rx_data_i          (uart_compass_rx_data),
    .uart_compass_rx_data_re_o       (uart_compass_rx_data_re),
    .uart_compass_byte_time_i        (uart_compass_byte_time),
    .uart_compass_frame_data_i       (uart_compass_frame_data),
    .uart_compass_frame_data_re_o    (uart_compass_frame_data_re),
    .uart_compass_frame_time_i       (uart_compass_frame_time),
    .uart_compass_overrun_count_i    (uart_compass_overrun_count),
    .uart_compass_cnt_good_i         (uart_compass_cnt_good),
    .uart_compass_cnt_checksum_i     (uart_compass_cnt_checksum),
    .uart_compass_cnt_skipped_i      (uart_compass_cnt_skipped),
    .uart_compass_cnt_overrun_i      (uart_compass_cnt_overrun),
    .uart_compass_cnt_line_err_i     (uart_compass_cnt_line_err),
    .uart_compass_frame_fifo_count_i (uart_compass_frame_fifo_count),
    .uart_compass_frame_drop_count_i (uart_compass_frame_drop_count),
    .uart_gps_ctrl_q_o               (uart_gps_ctrl_q),
    .uart_gps_baud_q_o               (uart_gps_baud_q),
    .uart_gps_sync_q_o               (uart_gps_sync_q),
    .uart_gps_frame_cfg_q_o          (uart_gps_frame_cfg_q),
    .uart_gps_checksum_from_q_o      (uart_gps_checksum_from_q),
    .uart_gps_status_i               (uart_gps_status),
    .uart_gps_cmd_pulse_o            (uart_gps_cmd_pulse),
    .uart_gps_rx_data_i              (uart_gps_rx_data),
    .uart_gps_rx_data_re_o           (uart_gps_rx_data_re),
    .uart_gps_byte_time_i            (uart_gps_byte_time),
    .uart_gps_frame_data_i           (uart_gps_frame_data),
    .uart_gps_frame_data_re_o        (uart_gps_frame_data_re),
    .uart_gps_frame_time_i           (uart_gps_frame_time),
    .uart_gps_overrun_count_i        (uart_gps_overrun_count),
    .uart_gps_cnt_good_i             (uart_gps_cnt_good),
    .uart_gps_cnt_checksum_i         (uart_gps_cnt_checksum),
    .uart_gps_cnt_skipped_i          (uart_gps_cnt_skipped),
    .uart_gps_cnt_overrun_i          (uart_gps_cnt_overrun),
    .uart_gps_cnt_line_err_i         (uart_gps_cnt_line_err),
    .uart_gps_frame_fifo_count_i     (uart_gps_frame_fifo_count),
    .uart_gps_frame_drop_count_i     (uart_gps_frame_drop_count),
    .uart_spare_ctrl_q_o             (uart_spare_ctrl_q),
    .uart_spare_baud_q_o             (uart_spare_baud_q),
    .uart_spare_sync_q_o             (uart_spare_sync_q),
    .uart_spare_frame_cfg_q_o        (uart_spare_frame_cfg_q),
    .uart_spare_checksum_from_q_o    (uart_spare_checksum_from_q),
    .uart_spare_status_i             (uart_spare_status),
    .uart_spare_cmd_pulse_o          (uart_spare_cmd_pulse),
    .uart_spare_rx_data_i            (uart_spare_rx_data),
    .uart_spare_rx_data_re_o         (uart_spare_rx_data_re),
    .uart_spare_byte_time_i          (uart_spare_byte_time),
    .uart_spare_frame_data_i         (uart_spare_frame_data),
    .uart_spare_frame_data_re_o      (uart_spare_frame_data_re),
    .uart_spare_frame_time_i         (uart_spare_frame_time),
    .uart_spare_overrun_count_i      (uart_spare_overrun_count),
    .uart_spare_cnt_good_i           (uart_spare_cnt_good),
    .uart_spare_cnt_checksum_i       (uart_spare_cnt_checksum),
    .uart_spare_cnt_skipped_i        (uart_spare_cnt_skipped),
    .uart_spare_cnt_overrun_i        (uart_spare_cnt_overrun),
    .uart_spare_cnt_line_err_i       (uart_spare_cnt_line_err),
    .uart_spare_frame_fifo_count_i   (uart_spare_frame_fifo_count),
    .uart_spare_frame_drop_count_i   (uart_spare_frame_drop_count),
    .uart_host_ctrl_q_o              (uart_host_ctrl_q),
    .uart_host_baud_q_o              (uart_host_baud_q),
    .uart_host_sync_q_o              (uart_host_sync_q),
    .uart_host_frame_cfg_q_o         (uart_host_frame_cfg_q),
    .uart_host_checksum_from_q_o     (uart_host_checksum_from_q),
    .uart_host_status_i              (uart_host_status),
    .uart_host_cmd_pulse_o           (uart_host_cmd_pulse),
    .uart_host_rx_data_i             (uart_host_rx_data),
    .uart_host_rx_data_re_o          (uart_host_rx_data_re),
    .uart_host_byte_time_i           (uart_host_byte_time),
    .uart_host_frame_data_i          (uart_host_frame_data),
    .uart_host_frame_data_re_o       (uart_host_frame_data_re),
    .uart_host_frame_time_i          (uart_host_frame_time),
    .uart_host_overrun_count_i       (uart_host_overrun_count),
    .uart_host_cnt_good_i            (uart_host_cnt_good),
    .uart_host_cnt_checksum_i        (uart_host_cnt_checksum),
    .uart_host_cnt_skipped_i         (uart_host_cnt_skipped),
    .uart_host_cnt_overrun_i         (uart_host_cnt_overrun),
    .uart_host_cnt_line_err_i        (uart_host_cnt_line_err),
    .uart_host_frame_fifo_count_i    (uart_host_frame_fifo_count),
    .uart_host_frame_drop_count_i    (uart_host_frame_drop_count),
    .tx_ctrl_q_o                     (tx_ctrl_q),
    .tx_baud_q_o                     (tx_baud_q),
    .tx_data_wdata_o                 (tx_data_wdata),
    .tx_data_we_o                    (tx_data_we),
    .tx_status_i                     (tx_status),
    .tx_cmd_pulse_o                  (tx_cmd_pulse),
    .enc_ctrl_q_o                    (enc_ctrl_q),
    .enc_cmd_pulse_o                 (enc_cmd_pulse),
    .enc_adc_period_q_o              (enc_adc_period_q),
    .enc_sin_offset_q_o              (enc_sin_offset_q),
    .enc_cos_offset_q_o              (enc_cos_offset_q),
    .enc_sin_gain_q_o                (enc_sin_gain_q),
    .enc_cos_gain_q_o                (enc_cos_gain_q),
    .enc_quad_q_o                    (enc_quad_q),
    .enc_amp_min_q_o                 (enc_amp_min_q),
    .enc_amp_max_q_o                 (enc_amp_max_q),
    .enc_position_i                  (enc_position),
    .enc_position_re_o               (enc_capture),
    .enc_phase_i                     (enc_phase),
    .enc_magnitude_i                 (enc_magnitude),
    .enc_index_position_i            (enc_index_position),
    .enc_status_i                    (enc_status),
    .enc_stat_sin_min_i              (enc_stat_sin_min),
    .enc_stat_sin_max_i              (enc_stat_sin_max),
    .enc_stat_cos_min_i              (enc_stat_cos_min),
    .enc_stat_cos_max_i              (enc_stat_cos_max),
    .enc_stat_sum_min_i              (enc_stat_sum_min),
    .enc_stat_sum_max_i              (enc_stat_sum_max),
    .enc_stat_diff_min_i             (enc_stat_diff_min),
    .enc_stat_diff_max_i             (enc_stat_diff_max),
    .pwm_ctrl_q_o                    (pwm_ctrl_q),
    .pwm_cmd_pulse_o                 (pwm_cmd_pulse),
    .pwm_top_q_o                     (pwm_top_q),
    .pwm_deadtime_q_o                (pwm_deadtime_q),
    .pwm_duty_q_o                    (pwm_duty_q),
    .pwm_duty_we_o                   (pwm_duty_we),
    .pwm_watchdog_q_o                (pwm_watchdog_q),
    .pwm_status_i                    (pwm_status),
    .pwm_period_count_i              (pwm_period_count)
  );

  // ---- Serial receive ports ------------------------------------------------------------------

  nf_rx_port u_fog (
    .clk_i,
    .rst_ni             (rst_n),
    .rxd_i              (fog_rxd_i),
    .time_us_i          (time_us),
    .ctrl_i             (uart_fog_ctrl_q),
    .baud_i             (uart_fog_baud_q),
    .sync_i             (uart_fog_sync_q),
    .frame_cfg_i        (uart_fog_frame_cfg_q),
    .checksum_from_i    (uart_fog_checksum_from_q),
    .cmd_pulse_i        (uart_fog_cmd_pulse),
    .rx_data_re_i       (uart_fog_rx_data_re),
    .frame_data_re_i    (uart_fog_frame_data_re),
    .status_o           (uart_fog_status),
    .rx_data_o          (uart_fog_rx_data),
    .byte_time_o        (uart_fog_byte_time),
    .frame_data_o       (uart_fog_frame_data),
    .frame_time_o       (uart_fog_frame_time),
    .overrun_count_o    (uart_fog_overrun_count),
    .cnt_good_o         (uart_fog_cnt_good),
    .cnt_checksum_o     (uart_fog_cnt_checksum),
    .cnt_skipped_o      (uart_fog_cnt_skipped),
    .cnt_overrun_o      (uart_fog_cnt_overrun),
    .cnt_line_err_o     (uart_fog_cnt_line_err),
    .frame_fifo_count_o (uart_fog_frame_fifo_count),
    .frame_drop_count_o (uart_fog_frame_drop_count),
    .irq_event_o        (uart_fog_irq_event),
    .irq_level_o        (uart_fog_irq_level)
  );

  nf_rx_port u_incl (
    .clk_i,
    .rst_ni             (rst_n),
    .rxd_i              (incl_rxd_i),
    .time_us_i          (time_us),
    .ctrl_i             (uart_incl_ctrl_q),
    .baud_i             (uart_incl_baud_q),
    .sync_i             (uart_incl_sync_q),
    .frame_cfg_i        (uart_incl_frame_cfg_q),
    .checksum_from_i    (uart_incl_checksum_from_q),
    .cmd_pulse_i        (uart_incl_cmd_pulse),
    .rx_data_re_i       (uart_incl_rx_data_re),
    .frame_data_re_i    (uart_incl_frame_data_re),
    .status_o           (uart_incl_status),
    .rx_data_o          (uart_incl_rx_data),
    .byte_time_o        (uart_incl_byte_time),
    .frame_data_o       (uart_incl_frame_data),
    .frame_time_o       (uart_incl_frame_time),
    .overrun_count_o    (uart_incl_overrun_count),
    .cnt_good_o         (uart_incl_cnt_good),
    .cnt_checksum_o     (uart_incl_cnt_checksum),
    .cnt_skipped_o      (uart_incl_cnt_skipped),
    .cnt_overrun_o      (uart_incl_cnt_overrun),
    .cnt_line_err_o     (uart_incl_cnt_line_err),
    .frame_fifo_count_o (uart_incl_frame_fifo_count),
    .frame_drop_count_o (uart_incl_frame_drop_count),
    .irq_event_o        (uart_incl_irq_event),
    .irq_level_o        (uart_incl_irq_level)
  );

  nf_rx_port u_compass (
    .clk_i,
    .rst_ni             (rst_n),
    .rxd_i              (compass_rxd_i),
    .time_us_i          (time_us),
    .ctrl_i             (uart_compass_ctrl_q),
    .baud_i             (uart_compass_baud_q),
    .sync_i             (uart_compass_sync_q),
    .frame_cfg_i        (uart_compass_frame_cfg_q),
    .checksum_from_i    (uart_compass_checksum_from_q),
    .cmd_pulse_i        (uart_compass_cmd_pulse),
    .rx_data_re_i       (uart_compass_rx_data_re),
    .frame_data_re_i    (uart_compass_frame_data_re),
    .status_o           (uart_compass_status),
    .rx_data_o          (uart_compass_rx_data),
    .byte_time_o        (uart_compass_byte_time),
    .frame_data_o       (uart_compass_frame_data),
    .frame_time_o       (uart_compass_frame_time),
    .overrun_count_o    (uart_compass_overrun_count),
    .cnt_good_o         (uart_compass_cnt_good),
    .cnt_checksum_o     (uart_compass_cnt_checksum),
    .cnt_skipped_o      (uart_compass_cnt_skipped),
    .cnt_overrun_o      (uart_compass_cnt_overrun),
    .cnt_line_err_o     (uart_compass_cnt_line_err),
    .frame_fifo_count_o (uart_compass_frame_fifo_count),
    .frame_drop_count_o (uart_compass_frame_drop_count),
    .irq_event_o        (uart_compass_irq_event),
    .irq_level_o        (uart_compass_irq_level)
  );

  nf_rx_port u_gps (
    .clk_i,
    .rst_ni             (rst_n),
    .rxd_i              (gps_rxd_i),
    .time_us_i          (time_us),
    .ctrl_i             (uart_gps_ctrl_q),
    .baud_i             (uart_gps_baud_q),
    .sync_i             (uart_gps_sync_q),
    .frame_cfg_i        (uart_gps_frame_cfg_q),
    .checksum_from_i    (uart_gps_checksum_from_q),
    .cmd_pulse_i        (uart_gps_cmd_pulse),
    .rx_data_re_i       (uart_gps_rx_data_re),
    .frame_data_re_i    (uart_gps_frame_data_re),
    .status_o           (uart_gps_status),
    .rx_data_o          (uart_gps_rx_data),
    .byte_time_o        (uart_gps_byte_time),
    .frame_data_o       (uart_gps_frame_data),
    .frame_time_o       (uart_gps_frame_time),
    .overrun_count_o    (uart_gps_overrun_count),
    .cnt_good_o         (uart_gps_cnt_good),
    .cnt_checksum_o     (uart_gps_cnt_checksum),
    .cnt_skipped_o      (uart_gps_cnt_skipped),
    .cnt_overrun_o      (uart_gps_cnt_overrun),
    .cnt_line_err_o     (uart_gps_cnt_line_err),
    .frame_fifo_count_o (uart_gps_frame_fifo_count),
    .frame_drop_count_o (uart_gps_frame_drop_count),
    .irq_event_o        (uart_gps_irq_event),
    .irq_level_o        (uart_gps_irq_level)
  );

  nf_rx_port u_spare (
    .clk_i,
    .rst_ni             (rst_n),
    .rxd_i              (spare_rxd_i),
    .time_us_i          (time_us),
    .ctrl_i             (uart_spare_ctrl_q),
    .baud_i             (uart_spare_baud_q),
    .sync_i             (uart_spare_sync_q),
    .frame_cfg_i        (uart_spare_frame_cfg_q),
    .checksum_from_i    (uart_spare_checksum_from_q),
    .cmd_pulse_i        (uart_spare_cmd_pulse),
    .rx_data_re_i       (uart_spare_rx_data_re),
    .frame_data_re_i    (uart_spare_frame_data_re),
    .status_o           (uart_spare_status),
    .rx_data_o          (uart_spare_rx_data),
    .byte_time_o        (uart_spare_byte_time),
    .frame_data_o       (uart_spare_frame_data),
    .frame_time_o       (uart_spare_frame_time),
    .overrun_count_o    (uart_spare_overrun_count),
    .cnt_good_o         (uart_spare_cnt_good),
    .cnt_checksum_o     (uart_spare_cnt_checksum),
    .cnt_skipped_o      (uart_spare_cnt_skipped),
    .cnt_overrun_o      (uart_spare_cnt_overrun),
    .cnt_line_err_o     (uart_spare_cnt_line_err),
    .frame_fifo_count_o (uart_spare_frame_fifo_count),
    .frame_drop_count_o (uart_spare_frame_drop_count),
    .irq_event_o        (uart_spare_irq_event),
    .irq_level_o        (uart_spare_irq_level)
  );

  nf_rx_port u_host (
    .clk_i,
    .rst_ni             (rst_n),
    .rxd_i              (host_rxd_i),
    .time_us_i          (time_us),
    .ctrl_i             (uart_host_ctrl_q),
    .baud_i             (uart_host_baud_q),
    .sync_i             (uart_host_sync_q),
    .frame_cfg_i        (uart_host_frame_cfg_q),
    .checksum_from_i    (uart_host_checksum_from_q),
    .cmd_pulse_i        (uart_host_cmd_pulse),
    .rx_data_re_i       (uart_host_rx_data_re),
    .frame_data_re_i    (uart_host_frame_data_re),
    .status_o           (uart_host_status),
    .rx_data_o          (uart_host_rx_data),
    .byte_time_o        (uart_host_byte_time),
    .frame_data_o       (uart_host_frame_data),
    .frame_time_o       (uart_host_frame_time),
    .overrun_count_o    (uart_host_overrun_count),
    .cnt_good_o         (uart_host_cnt_good),
    .cnt_checksum_o     (uart_host_cnt_checksum),
    .cnt_skipped_o      (uart_host_cnt_skipped),
    .cnt_overrun_o      (uart_host_cnt_overrun),
    .cnt_line_err_o     (uart_host_cnt_line_err),
    .frame_fifo_count_o (uart_host_frame_fifo_count),
    .frame_drop_count_o (uart_host_frame_drop_count),
    .irq_event_o        (uart_host_irq_event),
    .irq_level_o        (uart_host_irq_level)
  );

  // ---- Output port -----------------------------------------------------------------------------

  logic [7:0] tx_free;
  logic       tx_busy, tx_empty, tx_dropped;

  nf_tx_port u_tx (
    .clk_i,
    .rst_ni          (rst_n),
    .cfg_baud_inc_i  (tx_baud_q[23:0]),
    .cfg_parity_i    (tx_ctrl_q[1:0]),
    .cfg_stop2_i     (tx_ctrl_q[2]),
    .wr_i            (tx_data_we),
    .wr_data_i       (tx_data_wdata[7:0]),
    .clear_dropped_i (tx_cmd_pulse[0]),
    .txd_o           (host_txd_o),
    .free_o          (tx_free),
    .busy_o          (tx_busy),
    .empty_o         (tx_empty),
    .dropped_o       (tx_dropped)
  );

  assign tx_status = {5'b00000, tx_dropped, tx_empty, tx_busy, tx_free};

  // ---- Encoder ---------------------------------------------------------------------------------

  logic        adc_valid, adc_index;
  logic [15:0] adc_sin, adc_cos;

  nf_adc_dual u_adc (
    .clk_i,
    .rst_ni       (rst_n),
    .cfg_en_i     (enc_ctrl_q[0]),
    .cfg_period_i (enc_adc_period_q),
    .adc_cs_no,
    .adc_sclk_o,
    .adc_sdo_a_i,
    .adc_sdo_b_i,
    .index_i      (enc_index_i),
    .s_valid_o    (adc_valid),
    .s_sin_o      (adc_sin),
    .s_cos_o      (adc_cos),
    .s_index_o    (adc_index)
  );

  logic               enc_valid, enc_index_seen, enc_fault_amp, enc_fault_os;
  logic        [15:0] enc_phase_now, enc_mag_now;
  logic signed [31:0] enc_pos_now, enc_index_pos;
  logic signed [16:0] st_sin_min, st_sin_max, st_cos_min, st_cos_max;
  logic signed [17:0] st_sum_min, st_sum_max, st_diff_min, st_diff_max;

  nf_encoder_interp u_interp (
    .clk_i,
    .rst_ni             (rst_n),
    .s_valid_i          (adc_valid),
    .s_sin_i            (adc_sin),
    .s_cos_i            (adc_cos),
    .s_index_i          (adc_index),
    .cfg_sin_offset_i   (enc_sin_offset_q),
    .cfg_cos_offset_i   (enc_cos_offset_q),
    .cfg_sin_gain_i     (enc_sin_gain_q),
    .cfg_cos_gain_i     (enc_cos_gain_q),
    .cfg_quad_i         (enc_quad_q),
    .cfg_amp_min_i      (enc_amp_min_q),
    .cfg_amp_max_i      (enc_amp_max_q),
    // enc.cmd.clear and enc.cmd.fault_clear both clear the sticky faults and index_seen (clear_i).
    .clear_i            (enc_cmd_pulse[0] || enc_cmd_pulse[2]),
    .stat_clear_i       (enc_cmd_pulse[1]),
    .m_valid_o          (enc_valid),
    .m_phase_o          (enc_phase_now),
    .m_position_o       (enc_pos_now),
    .m_magnitude_o      (enc_mag_now),
    .m_index_position_o (enc_index_pos),
    .m_index_seen_o     (enc_index_seen),
    .fault_amplitude_o  (enc_fault_amp),
    .fault_overspeed_o  (enc_fault_os),
    .stat_sin_min_o     (st_sin_min),
    .stat_sin_max_o     (st_sin_max),
    .stat_cos_min_o     (st_cos_min),
    .stat_cos_max_o     (st_cos_max),
    .stat_sum_min_o     (st_sum_min),
    .stat_sum_max_o     (st_sum_max),
    .stat_diff_min_o    (st_diff_min),
    .stat_diff_max_o    (st_diff_max)
  );

  // A read of enc.position's low word captures phase and magnitude with it (nf_regs captures the
  // position's high word in the same clock), so the three belong to one sample.
  logic        amp_now_q, amp_now_d;
  logic [15:0] cap_phase_q, cap_phase_d, cap_mag_q, cap_mag_d;
  logic [7:0]  samples_q, samples_d;

  // enc_capture: nf_regs' enc_position_re_o (the map's read_strobe on enc.position).
  assign cap_phase_d = enc_capture ? enc_phase_now : cap_phase_q;
  assign cap_mag_d   = enc_capture ? enc_mag_now : cap_mag_q;
  assign samples_d   = enc_valid ? samples_q + 8'd1 : samples_q;
  assign amp_now_d   = enc_valid ? ((enc_mag_now < enc_amp_min_q) || (enc_mag_now > enc_amp_max_q))
                                 : amp_now_q;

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

  assign enc_position       = enc_pos_now;
  assign enc_index_position = enc_index_pos;
  assign enc_phase          = cap_phase_q;
  assign enc_magnitude      = cap_mag_q;
  assign enc_status         = {samples_q, 4'b0000, amp_now_q, enc_fault_os, enc_fault_amp, enc_index_seen};
  assign enc_stat_sin_min   = st_sin_min[16:1];
  assign enc_stat_sin_max   = st_sin_max[16:1];
  assign enc_stat_cos_min   = st_cos_min[16:1];
  assign enc_stat_cos_max   = st_cos_max[16:1];
  assign enc_stat_sum_min   = st_sum_min[17:2];
  assign enc_stat_sum_max   = st_sum_max[17:2];
  assign enc_stat_diff_min  = st_diff_min[17:2];
  assign enc_stat_diff_max  = st_diff_max[17:2];

  // ---- Motor PWM and the watchdog ------------------------------------------------------------

  logic wdog_expired, wdog_off, pwm_fault, pwm_period_start, pwm_wd;

  nf_watchdog u_wdog (
    .clk_i,
    .rst_ni        (rst_n),
    .us_tick_i     (us_tick),
    .cfg_timeout_i (sys_wdog_timeout_q),
    .kick_i        (sys_wdog_kick_we),
    .kick_data_i   (sys_wdog_kick_wdata),
    .expired_o     (wdog_expired)
  );

  assign sys_wdog_status_set = {15'd0, wdog_expired};
  // While sys.wdog_status.expired is set the gates are off (the firmware kicks, then clears it).
  assign wdog_off            = sys_wdog_status_q[0];

  nf_pwm u_pwm (
    .clk_i,
    .rst_ni          (rst_n),
    .cfg_top_i       (pwm_top_q),
    .cfg_deadtime_i  (pwm_deadtime_q[7:0]),
    .duty_i          (pwm_duty_q),
    .duty_valid_i    (pwm_duty_we),
    .enable_i        (pwm_ctrl_q[0] && !wdog_off),
    .fault_ni        (motor_fault_ni),
    .fault_clear_i   (pwm_cmd_pulse[0]),
    .cfg_watchdog_i  (pwm_watchdog_q[7:0]),
    .ah_o            (pwm_ah_o),
    .al_o            (pwm_al_o),
    .bh_o            (pwm_bh_o),
    .bl_o            (pwm_bl_o),
    .fault_latched_o (pwm_fault),
    .period_start_o  (pwm_period_start),
    .watchdog_o      (pwm_wd)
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

  assign pwm_status       = {14'd0, pwm_wd, pwm_fault};
  assign pwm_period_count = periods_q;
  assign wdog_expired_o   = wdog_off;

  // ---- Interrupts -------------------------------------------------------------------------------

  logic [8:0] irq_event, irq_edge, irq_level;
  logic       fault_any;

  assign fault_any = pwm_fault || pwm_wd || enc_fault_amp || enc_fault_os || wdog_expired;
  // Bits as sys.irq_status: fog, incl, compass, gps, spare, host, pwm_period, fault, tx_empty.
  assign irq_event = {1'b0, 1'b0, pwm_period_start, uart_host_irq_event, uart_spare_irq_event,
                      uart_gps_irq_event, uart_compass_irq_event, uart_incl_irq_event,
                      uart_fog_irq_event};
  assign irq_edge  = {tx_empty, fault_any, 7'd0};
  assign irq_level = {tx_empty, fault_any, pwm_period_start, uart_host_irq_level,
                      uart_spare_irq_level, uart_gps_irq_level, uart_compass_irq_level,
                      uart_incl_irq_level, uart_fog_irq_level};

  nf_irq #(.N(9)) u_irq (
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

  // Register bits the map leaves reserved, and sys.scratch (it drives nothing: the bus test).
  logic unused;
  assign unused = ^{sys_scratch_q, sys_wdog_status_q[15:1], tx_ctrl_q[15:3], tx_baud_q[31:24],
                    tx_data_wdata[15:8], tx_cmd_pulse[15:1], enc_ctrl_q[15:1], enc_cmd_pulse[15:3],
                    pwm_ctrl_q[15:1], pwm_cmd_pulse[15:1], pwm_deadtime_q[15:8],
                    pwm_watchdog_q[15:8], st_sin_min[0], st_sin_max[0], st_cos_min[0],
                    st_cos_max[0], st_sum_min[1:0], st_sum_max[1:0], st_diff_min[1:0],
                    st_diff_max[1:0]};

endmodule
`default_nettype wire
