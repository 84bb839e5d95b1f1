// Generated from rtl/top/regmap.json by scripts/gen_regmap.py: do not edit.
// The register fields in the FPGA top (included in nf_top's body): one net per nf_regs port,
// named as the port without its _i / _o (a block with instances: instance k at [k * W +: W],
// nf_regmap_pkg's <B>_<R>[_<F>]_WIDTH), and nf_regs on the bus nets rst_n, reg_we, reg_re,
// reg_addr, reg_wdata, reg_rdata, which the top declares.

  logic [15:0] sys_scratch_q;
  logic [31:0] sys_time;
  logic [15:0] sys_irq_status_set;
  logic [15:0] sys_irq_status_q;
  logic [15:0] sys_irq_enable_q;
  logic [15:0] sys_irq_raw;
  logic [15:0] sys_wdog_timeout_q;
  logic [15:0] sys_wdog_kick_wdata;
  logic sys_wdog_kick_we;
  logic [15:0] sys_wdog_status_set;
  logic [15:0] sys_wdog_status_q;
  logic [11:0] uart_ctrl_parity_q;
  logic [5:0] uart_ctrl_stop2_q;
  logic [5:0] uart_ctrl_frame_en_q;
  logic [143:0] uart_baud_q;
  logic [191:0] uart_sync_q;
  logic [17:0] uart_frame_cfg_sync_len_q;
  logic [41:0] uart_frame_cfg_frame_len_q;
  logic [17:0] uart_frame_cfg_checksum_q;
  logic [35:0] uart_checksum_from_q;
  logic [35:0] uart_status_fifo_count;
  logic [5:0] uart_status_overrun;
  logic [5:0] uart_status_byte_valid;
  logic [5:0] uart_status_frame_valid;
  logic [5:0] uart_status_frame_overflow;
  logic [5:0] uart_cmd_clear_overrun_pulse;
  logic [5:0] uart_cmd_clear_frame_overflow_pulse;
  logic [47:0] uart_rx_data_data;
  logic [23:0] uart_rx_data_flags;
  logic [5:0] uart_rx_data_gap;
  logic [5:0] uart_rx_data_valid;
  logic [5:0] uart_rx_data_re;
  logic [191:0] uart_byte_time;
  logic [47:0] uart_frame_data_data;
  logic [5:0] uart_frame_data_first;
  logic [5:0] uart_frame_data_last;
  logic [5:0] uart_frame_data_valid;
  logic [5:0] uart_frame_data_re;
  logic [191:0] uart_frame_time;
  logic [95:0] uart_overrun_count;
  logic [191:0] uart_cnt_good;
  logic [191:0] uart_cnt_checksum;
  logic [191:0] uart_cnt_skipped;
  logic [191:0] uart_cnt_overrun;
  logic [191:0] uart_cnt_line_err;
  logic [95:0] uart_frame_fifo_count;
  logic [95:0] uart_frame_drop_count;
  logic [1:0] tx_ctrl_parity_q;
  logic tx_ctrl_stop2_q;
  logic [23:0] tx_baud_q;
  logic [7:0] tx_data_wdata;
  logic tx_data_we;
  logic [7:0] tx_status_free;
  logic tx_status_busy;
  logic tx_status_empty;
  logic tx_status_dropped;
  logic tx_cmd_clear_dropped_pulse;
  logic enc_ctrl_adc_en_q;
  logic enc_cmd_clear_pulse;
  logic enc_cmd_stat_clear_pulse;
  logic enc_cmd_fault_clear_pulse;
  logic [15:0] enc_adc_period_q;
  logic [15:0] enc_sin_offset_q;
  logic [15:0] enc_cos_offset_q;
  logic [15:0] enc_sin_gain_q;
  logic [15:0] enc_cos_gain_q;
  logic [15:0] enc_quad_q;
  logic [15:0] enc_amp_min_q;
  logic [15:0] enc_amp_max_q;
  logic [31:0] enc_position;
  logic enc_position_re;
  logic [15:0] enc_phase;
  logic [15:0] enc_magnitude;
  logic [31:0] enc_index_position;
  logic enc_status_index_seen;
  logic enc_status_fault_amplitude;
  logic enc_status_fault_overspeed;
  logic enc_status_amplitude_now;
  logic [7:0] enc_status_sample_count;
  logic [15:0] enc_stat_sin_min;
  logic [15:0] enc_stat_sin_max;
  logic [15:0] enc_stat_cos_min;
  logic [15:0] enc_stat_cos_max;
  logic [15:0] enc_stat_sum_min;
  logic [15:0] enc_stat_sum_max;
  logic [15:0] enc_stat_diff_min;
  logic [15:0] enc_stat_diff_max;
  logic pwm_ctrl_enable_q;
  logic pwm_cmd_fault_clear_pulse;
  logic [15:0] pwm_top_q;
  logic [7:0] pwm_deadtime_q;
  logic [15:0] pwm_duty_q;
  logic pwm_duty_we;
  logic [7:0] pwm_watchdog_q;
  logic pwm_status_fault_latched;
  logic pwm_status_watchdog;
  logic [15:0] pwm_period_count;

  nf_regs u_regs (
    .clk_i,
    .rst_ni                                (rst_n),
    .reg_we_i                              (reg_we),
    .reg_re_i                              (reg_re),
    .reg_addr_i                            (reg_addr),
    .reg_wdata_i                           (reg_wdata),
    .reg_rdata_o                           (reg_rdata),
    .sys_scratch_q_o                       (sys_scratch_q),
    .sys_time_i                            (sys_time),
    .sys_irq_status_set_i                  (sys_irq_status_set),
    .sys_irq_status_q_o                    (sys_irq_status_q),
    .sys_irq_enable_q_o                    (sys_irq_enable_q),
    .sys_irq_raw_i                         (sys_irq_raw),
    .sys_wdog_timeout_q_o                  (sys_wdog_timeout_q),
    .sys_wdog_kick_wdata_o                 (sys_wdog_kick_wdata),
    .sys_wdog_kick_we_o                    (sys_wdog_kick_we),
    .sys_wdog_status_set_i                 (sys_wdog_status_set),
    .sys_wdog_status_q_o                   (sys_wdog_status_q),
    .uart_ctrl_parity_q_o                  (uart_ctrl_parity_q),
    .uart_ctrl_stop2_q_o                   (uart_ctrl_stop2_q),
    .uart_ctrl_frame_en_q_o                (uart_ctrl_frame_en_q),
    .uart_baud_q_o                         (uart_baud_q),
    .uart_sync_q_o                         (uart_sync_q),
    .uart_frame_cfg_sync_len_q_o           (uart_frame_cfg_sync_len_q),
    .uart_frame_cfg_frame_len_q_o          (uart_frame_cfg_frame_len_q),
    .uart_frame_cfg_checksum_q_o           (uart_frame_cfg_checksum_q),
    .uart_checksum_from_q_o                (uart_checksum_from_q),
    .uart_status_fifo_count_i              (uart_status_fifo_count),
    .uart_status_overrun_i                 (uart_status_overrun),
    .uart_status_byte_valid_i              (uart_status_byte_valid),
    .uart_status_frame_valid_i             (uart_status_frame_valid),
    .uart_status_frame_overflow_i          (uart_status_frame_overflow),
    .uart_cmd_clear_overrun_pulse_o        (uart_cmd_clear_overrun_pulse),
    .uart_cmd_clear_frame_overflow_pulse_o (uart_cmd_clear_frame_overflow_pulse),
    .uart_rx_data_data_i                   (uart_rx_data_data),
    .uart_rx_data_flags_i                  (uart_rx_data_flags),
    .uart_rx_data_gap_i                    (uart_rx_data_gap),
    .uart_rx_data_valid_i                  (uart_rx_data_valid),
    .uart_rx_data_re_o                     (uart_rx_data_re),
    .uart_byte_time_i                      (uart_byte_time),
    .uart_frame_data_data_i                (uart_frame_data_data),
    .uart_frame_data_first_i               (uart_frame_data_first),
    .uart_frame_data_last_i                (uart_frame_data_last),
    .uart_frame_data_valid_i               (uart_frame_data_valid),
    .uart_frame_data_re_o                  (uart_frame_data_re),
    .uart_frame_time_i                     (uart_frame_time),
    .uart_overrun_count_i                  (uart_overrun_count),
    .uart_cnt_good_i                       (uart_cnt_good),
    .uart_cnt_checksum_i                   (uart_cnt_checksum),
    .uart_cnt_skipped_i                    (uart_cnt_skipped),
    .uart_cnt_overrun_i                    (uart_cnt_overrun),
    .uart_cnt_line_err_i                   (uart_cnt_line_err),
    .uart_frame_fifo_count_i               (uart_frame_fifo_count),
    .uart_frame_drop_count_i               (uart_frame_drop_count),
    .tx_ctrl_parity_q_o                    (tx_ctrl_parity_q),
    .tx_ctrl_stop2_q_o                     (tx_ctrl_stop2_q),
    .tx_baud_q_o                           (tx_baud_q),
    .tx_data_wdata_o                       (tx_data_wdata),
    .tx_data_we_o                          (tx_data_we),
    .tx_status_free_i                      (tx_status_free),
    .tx_status_busy_i                      (tx_status_busy),
    .tx_status_empty_i                     (tx_status_empty),
    .tx_status_dropped_i                   (tx_status_dropped),
    .tx_cmd_clear_dropped_pulse_o          (tx_cmd_clear_dropped_pulse),
    .enc_ctrl_adc_en_q_o                   (enc_ctrl_adc_en_q),
    .enc_cmd_clear_pulse_o                 (enc_cmd_clear_pulse),
    .enc_cmd_stat_clear_pulse_o            (enc_cmd_stat_clear_pulse),
    .enc_cmd_fault_clear_pulse_o           (enc_cmd_fault_clear_pulse),
    .enc_adc_period_q_o                    (enc_adc_period_q),
    .enc_sin_offset_q_o                    (enc_sin_offset_q),
    .enc_cos_offset_q_o                    (enc_cos_offset_q),
    .enc_sin_gain_q_o                      (enc_sin_gain_q),
    .enc_cos_gain_q_o                      (enc_cos_gain_q),
    .enc_quad_q_o                          (enc_quad_q),
    .enc_amp_min_q_o                       (enc_amp_min_q),
    .enc_amp_max_q_o                       (enc_amp_max_q),
    .enc_position_i                        (enc_position),
    .enc_position_re_o                     (enc_position_re),
    .enc_phase_i                           (enc_phase),
    .enc_magnitude_i                       (enc_magnitude),
    .enc_index_position_i                  (enc_index_position),
    .enc_status_index_seen_i               (enc_status_index_seen),
    .enc_status_fault_amplitude_i          (enc_status_fault_amplitude),
    .enc_status_fault_overspeed_i          (enc_status_fault_overspeed),
    .enc_status_amplitude_now_i            (enc_status_amplitude_now),
    .enc_status_sample_count_i             (enc_status_sample_count),
    .enc_stat_sin_min_i                    (enc_stat_sin_min),
    .enc_stat_sin_max_i                    (enc_stat_sin_max),
    .enc_stat_cos_min_i                    (enc_stat_cos_min),
    .enc_stat_cos_max_i                    (enc_stat_cos_max),
    .enc_stat_sum_min_i                    (enc_stat_sum_min),
    .enc_stat_sum_max_i                    (enc_stat_sum_max),
    .enc_stat_diff_min_i                   (enc_stat_diff_min),
    .enc_stat_diff_max_i                   (enc_stat_diff_max),
    .pwm_ctrl_enable_q_o                   (pwm_ctrl_enable_q),
    .pwm_cmd_fault_clear_pulse_o           (pwm_cmd_fault_clear_pulse),
    .pwm_top_q_o                           (pwm_top_q),
    .pwm_deadtime_q_o                      (pwm_deadtime_q),
    .pwm_duty_q_o                          (pwm_duty_q),
    .pwm_duty_we_o                         (pwm_duty_we),
    .pwm_watchdog_q_o                      (pwm_watchdog_q),
    .pwm_status_fault_latched_i            (pwm_status_fault_latched),
    .pwm_status_watchdog_i                 (pwm_status_watchdog),
    .pwm_period_count_i                    (pwm_period_count)
  );
