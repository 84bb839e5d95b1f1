// Generated from rtl/top/regmap.json by scripts/gen_regmap.py: do not edit.
// Register decode: the DSP's bus side (one-clock reg_we_i / reg_re_i strobes in this clock
// domain, word address, 16-bit data) to one port per field (per register without fields) and
// block, docs/registers.md "Hardware side": a block with instances has its instances side by
// side in each port, instance k at [k * W +: W] (nf_regmap_pkg: <B>_<R>[_<F>]_WIDTH, <B>_<I>_IDX).
// Timing: reg_rdata_o is registered, valid the clock after reg_re_i and held until the next
// read; rc pops (*_re_o) come in the clock of reg_re_i, so each bus read pops exactly once;
// write strobes (rws/wo *_we_o, wp *_pulse_o) come the clock after reg_we_i, with the new
// value on *_q_o / *_wdata_o. Reading a 32-bit ro register's low word captures its high
// word into a shadow that the high-word read returns. Unmapped addresses read 0; only the
// bits covered by fields (the whole word without fields) are stored and read back.
// Addresses and resets are literals (nf_regmap_pkg has them by name): this file stands alone.

`default_nettype none

module nf_regs (
  input  logic clk_i,
  input  logic rst_ni,
  input  logic reg_we_i,
  input  logic reg_re_i,
  input  logic [11:0] reg_addr_i,  // word address
  input  logic [15:0] reg_wdata_i,
  output logic [15:0] reg_rdata_o,  // registered
  output logic [15:0] sys_scratch_q_o,  // rw, reset 16'h0000
  input  logic [31:0] sys_time_i,  // ro
  input  logic [15:0] sys_irq_status_set_i,  // w1c: bits set by the hardware (fields: nf_regmap_pkg <..>_MASK)
  output logic [15:0] sys_irq_status_q_o,  // w1c: sticky
  output logic [15:0] sys_irq_enable_q_o,  // rw, reset 16'h0000
  input  logic [15:0] sys_irq_raw_i,  // ro
  output logic [15:0] sys_wdog_timeout_q_o,  // rw, reset 16'h0000
  output logic [15:0] sys_wdog_kick_wdata_o,  // wo, valid with we_o
  output logic sys_wdog_kick_we_o,  // push, one clock after the write
  input  logic [15:0] sys_wdog_status_set_i,  // w1c: bits set by the hardware (fields: nf_regmap_pkg <..>_MASK)
  output logic [15:0] sys_wdog_status_q_o,  // w1c: sticky
  output logic [11:0] uart_ctrl_parity_q_o,  // rw, reset 16'h0000: bits 1:0
  output logic [5:0] uart_ctrl_stop2_q_o,  // rw, reset 16'h0000: bits 2:2
  output logic [5:0] uart_ctrl_frame_en_q_o,  // rw, reset 16'h0000: bits 3:3
  output logic [143:0] uart_baud_q_o,  // rw, reset 32'h00000000: bits 23:0
  output logic [191:0] uart_sync_q_o,  // rw, reset 32'h00000000
  output logic [17:0] uart_frame_cfg_sync_len_q_o,  // rw, reset 16'h0000: bits 2:0
  output logic [41:0] uart_frame_cfg_frame_len_q_o,  // rw, reset 16'h0000: bits 9:3
  output logic [17:0] uart_frame_cfg_checksum_q_o,  // rw, reset 16'h0000: bits 12:10
  output logic [35:0] uart_checksum_from_q_o,  // rw, reset 16'h0000: bits 5:0
  input  logic [35:0] uart_status_fifo_count_i,  // ro: bits 5:0
  input  logic [5:0] uart_status_overrun_i,  // ro: bits 8:8
  input  logic [5:0] uart_status_byte_valid_i,  // ro: bits 9:9
  input  logic [5:0] uart_status_frame_valid_i,  // ro: bits 10:10
  input  logic [5:0] uart_status_frame_overflow_i,  // ro: bits 11:11
  output logic [5:0] uart_cmd_clear_overrun_pulse_o,  // wp: the bit written 1, one clock after the write: bits 0:0
  output logic [5:0] uart_cmd_clear_frame_overflow_pulse_o,  // wp: the bit written 1, one clock after the write: bits 1:1
  input  logic [47:0] uart_rx_data_data_i,  // rc: bits 7:0
  input  logic [23:0] uart_rx_data_flags_i,  // rc: bits 11:8
  input  logic [5:0] uart_rx_data_gap_i,  // rc: bits 12:12
  input  logic [5:0] uart_rx_data_valid_i,  // rc: bits 15:15
  output logic [5:0] uart_rx_data_re_o,  // pop, in the clock of the bus read
  input  logic [191:0] uart_byte_time_i,  // ro
  input  logic [47:0] uart_frame_data_data_i,  // rc: bits 7:0
  input  logic [5:0] uart_frame_data_first_i,  // rc: bits 8:8
  input  logic [5:0] uart_frame_data_last_i,  // rc: bits 9:9
  input  logic [5:0] uart_frame_data_valid_i,  // rc: bits 15:15
  output logic [5:0] uart_frame_data_re_o,  // pop, in the clock of the bus read
  input  logic [191:0] uart_frame_time_i,  // ro
  input  logic [95:0] uart_overrun_count_i,  // ro
  input  logic [191:0] uart_cnt_good_i,  // ro
  input  logic [191:0] uart_cnt_checksum_i,  // ro
  input  logic [191:0] uart_cnt_skipped_i,  // ro
  input  logic [191:0] uart_cnt_overrun_i,  // ro
  input  logic [191:0] uart_cnt_line_err_i,  // ro
  input  logic [95:0] uart_frame_fifo_count_i,  // ro
  input  logic [95:0] uart_frame_drop_count_i,  // ro
  output logic [1:0] tx_ctrl_parity_q_o,  // rw, reset 16'h0000: bits 1:0
  output logic tx_ctrl_stop2_q_o,  // rw, reset 16'h0000: bits 2:2
  output logic [23:0] tx_baud_q_o,  // rw, reset 32'h00000000: bits 23:0
  output logic [7:0] tx_data_wdata_o,  // wo, valid with we_o: bits 7:0
  output logic tx_data_we_o,  // push, one clock after the write
  input  logic [7:0] tx_status_free_i,  // ro: bits 7:0
  input  logic tx_status_busy_i,  // ro: bits 8:8
  input  logic tx_status_empty_i,  // ro: bits 9:9
  input  logic tx_status_dropped_i,  // ro: bits 10:10
  output logic tx_cmd_clear_dropped_pulse_o,  // wp: the bit written 1, one clock after the write: bits 0:0
  output logic enc_ctrl_adc_en_q_o,  // rw, reset 16'h0000: bits 0:0
  output logic enc_cmd_clear_pulse_o,  // wp: the bit written 1, one clock after the write: bits 0:0
  output logic enc_cmd_stat_clear_pulse_o,  // wp: the bit written 1, one clock after the write: bits 1:1
  output logic enc_cmd_fault_clear_pulse_o,  // wp: the bit written 1, one clock after the write: bits 2:2
  output logic [15:0] enc_adc_period_q_o,  // rw, reset 16'h1388
  output logic [15:0] enc_sin_offset_q_o,  // rw, reset 16'h0000
  output logic [15:0] enc_cos_offset_q_o,  // rw, reset 16'h0000
  output logic [15:0] enc_sin_gain_q_o,  // rw, reset 16'h4000
  output logic [15:0] enc_cos_gain_q_o,  // rw, reset 16'h4000
  output logic [15:0] enc_quad_q_o,  // rw, reset 16'h0000
  output logic [15:0] enc_amp_min_q_o,  // rw, reset 16'h0000
  output logic [15:0] enc_amp_max_q_o,  // rw, reset 16'h0000
  input  logic [31:0] enc_position_i,  // ro
  output logic enc_position_re_o,  // the (low-word) read, in the clock of the bus read
  input  logic [15:0] enc_phase_i,  // ro
  input  logic [15:0] enc_magnitude_i,  // ro
  input  logic [31:0] enc_index_position_i,  // ro
  input  logic enc_status_index_seen_i,  // ro: bits 0:0
  input  logic enc_status_fault_amplitude_i,  // ro: bits 1:1
  input  logic enc_status_fault_overspeed_i,  // ro: bits 2:2
  input  logic enc_status_amplitude_now_i,  // ro: bits 3:3
  input  logic [7:0] enc_status_sample_count_i,  // ro: bits 15:8
  input  logic [15:0] enc_stat_sin_min_i,  // ro
  input  logic [15:0] enc_stat_sin_max_i,  // ro
  input  logic [15:0] enc_stat_cos_min_i,  // ro
  input  logic [15:0] enc_stat_cos_max_i,  // ro
  input  logic [15:0] enc_stat_sum_min_i,  // ro
  input  logic [15:0] enc_stat_sum_max_i,  // ro
  input  logic [15:0] enc_stat_diff_min_i,  // ro
  input  logic [15:0] enc_stat_diff_max_i,  // ro
  output logic pwm_ctrl_enable_q_o,  // rw, reset 16'h0000: bits 0:0
  output logic pwm_cmd_fault_clear_pulse_o,  // wp: the bit written 1, one clock after the write: bits 0:0
  output logic [15:0] pwm_top_q_o,  // rw, reset 16'h09C4
  output logic [7:0] pwm_deadtime_q_o,  // rw, reset 16'h0032: bits 7:0
  output logic [15:0] pwm_duty_q_o,  // rws, reset 16'h0000
  output logic pwm_duty_we_o,  // one clock after the write, with the new q
  output logic [7:0] pwm_watchdog_q_o,  // rw, reset 16'h0000: bits 7:0
  input  logic pwm_status_fault_latched_i,  // ro: bits 0:0
  input  logic pwm_status_watchdog_i,  // ro: bits 1:1
  input  logic [15:0] pwm_period_count_i  // ro
);

  logic [15:0] sys_scratch_d, sys_scratch_q;
  logic [31:0] sys_time_hw;
  logic [15:0] sys_time_hi_d, sys_time_hi_q;
  logic [15:0] sys_time_lo_w, sys_time_hi_w;
  logic [15:0] sys_irq_status_d, sys_irq_status_q;
  logic [15:0] sys_irq_status_set;
  logic [15:0] sys_irq_enable_d, sys_irq_enable_q;
  logic [15:0] sys_irq_raw_hw;
  logic [15:0] sys_wdog_timeout_d, sys_wdog_timeout_q;
  logic [15:0] sys_wdog_kick_wdata_d, sys_wdog_kick_wdata_q;
  logic sys_wdog_kick_we_d, sys_wdog_kick_we_q;
  logic [15:0] sys_wdog_status_d, sys_wdog_status_q;
  logic [15:0] sys_wdog_status_set;
  logic [15:0] uart_fog_ctrl_d, uart_fog_ctrl_q;
  logic [15:0] uart_incl_ctrl_d, uart_incl_ctrl_q;
  logic [15:0] uart_compass_ctrl_d, uart_compass_ctrl_q;
  logic [15:0] uart_gps_ctrl_d, uart_gps_ctrl_q;
  logic [15:0] uart_spare_ctrl_d, uart_spare_ctrl_q;
  logic [15:0] uart_host_ctrl_d, uart_host_ctrl_q;
  logic [15:0] uart_fog_baud_lo_d, uart_fog_baud_lo_q;
  logic [15:0] uart_fog_baud_hi_d, uart_fog_baud_hi_q;
  logic [15:0] uart_incl_baud_lo_d, uart_incl_baud_lo_q;
  logic [15:0] uart_incl_baud_hi_d, uart_incl_baud_hi_q;
  logic [15:0] uart_compass_baud_lo_d, uart_compass_baud_lo_q;
  logic [15:0] uart_compass_baud_hi_d, uart_compass_baud_hi_q;
  logic [15:0] uart_gps_baud_lo_d, uart_gps_baud_lo_q;
  logic [15:0] uart_gps_baud_hi_d, uart_gps_baud_hi_q;
  logic [15:0] uart_spare_baud_lo_d, uart_spare_baud_lo_q;
  logic [15:0] uart_spare_baud_hi_d, uart_spare_baud_hi_q;
  logic [15:0] uart_host_baud_lo_d, uart_host_baud_lo_q;
  logic [15:0] uart_host_baud_hi_d, uart_host_baud_hi_q;
  logic [15:0] uart_fog_sync_lo_d, uart_fog_sync_lo_q;
  logic [15:0] uart_fog_sync_hi_d, uart_fog_sync_hi_q;
  logic [15:0] uart_incl_sync_lo_d, uart_incl_sync_lo_q;
  logic [15:0] uart_incl_sync_hi_d, uart_incl_sync_hi_q;
  logic [15:0] uart_compass_sync_lo_d, uart_compass_sync_lo_q;
  logic [15:0] uart_compass_sync_hi_d, uart_compass_sync_hi_q;
  logic [15:0] uart_gps_sync_lo_d, uart_gps_sync_lo_q;
  logic [15:0] uart_gps_sync_hi_d, uart_gps_sync_hi_q;
  logic [15:0] uart_spare_sync_lo_d, uart_spare_sync_lo_q;
  logic [15:0] uart_spare_sync_hi_d, uart_spare_sync_hi_q;
  logic [15:0] uart_host_sync_lo_d, uart_host_sync_lo_q;
  logic [15:0] uart_host_sync_hi_d, uart_host_sync_hi_q;
  logic [15:0] uart_fog_frame_cfg_d, uart_fog_frame_cfg_q;
  logic [15:0] uart_incl_frame_cfg_d, uart_incl_frame_cfg_q;
  logic [15:0] uart_compass_frame_cfg_d, uart_compass_frame_cfg_q;
  logic [15:0] uart_gps_frame_cfg_d, uart_gps_frame_cfg_q;
  logic [15:0] uart_spare_frame_cfg_d, uart_spare_frame_cfg_q;
  logic [15:0] uart_host_frame_cfg_d, uart_host_frame_cfg_q;
  logic [15:0] uart_fog_checksum_from_d, uart_fog_checksum_from_q;
  logic [15:0] uart_incl_checksum_from_d, uart_incl_checksum_from_q;
  logic [15:0] uart_compass_checksum_from_d, uart_compass_checksum_from_q;
  logic [15:0] uart_gps_checksum_from_d, uart_gps_checksum_from_q;
  logic [15:0] uart_spare_checksum_from_d, uart_spare_checksum_from_q;
  logic [15:0] uart_host_checksum_from_d, uart_host_checksum_from_q;
  logic [15:0] uart_fog_status_hw;
  logic [15:0] uart_incl_status_hw;
  logic [15:0] uart_compass_status_hw;
  logic [15:0] uart_gps_status_hw;
  logic [15:0] uart_spare_status_hw;
  logic [15:0] uart_host_status_hw;
  logic [15:0] uart_fog_cmd_pulse_d, uart_fog_cmd_pulse_q;
  logic [15:0] uart_incl_cmd_pulse_d, uart_incl_cmd_pulse_q;
  logic [15:0] uart_compass_cmd_pulse_d, uart_compass_cmd_pulse_q;
  logic [15:0] uart_gps_cmd_pulse_d, uart_gps_cmd_pulse_q;
  logic [15:0] uart_spare_cmd_pulse_d, uart_spare_cmd_pulse_q;
  logic [15:0] uart_host_cmd_pulse_d, uart_host_cmd_pulse_q;
  logic [15:0] uart_fog_rx_data_hw;
  logic [15:0] uart_incl_rx_data_hw;
  logic [15:0] uart_compass_rx_data_hw;
  logic [15:0] uart_gps_rx_data_hw;
  logic [15:0] uart_spare_rx_data_hw;
  logic [15:0] uart_host_rx_data_hw;
  logic uart_fog_rx_data_re;
  logic uart_incl_rx_data_re;
  logic uart_compass_rx_data_re;
  logic uart_gps_rx_data_re;
  logic uart_spare_rx_data_re;
  logic uart_host_rx_data_re;
  logic [31:0] uart_fog_byte_time_hw;
  logic [31:0] uart_incl_byte_time_hw;
  logic [31:0] uart_compass_byte_time_hw;
  logic [31:0] uart_gps_byte_time_hw;
  logic [31:0] uart_spare_byte_time_hw;
  logic [31:0] uart_host_byte_time_hw;
  logic [15:0] uart_fog_byte_time_hi_d, uart_fog_byte_time_hi_q;
  logic [15:0] uart_fog_byte_time_lo_w, uart_fog_byte_time_hi_w;
  logic [15:0] uart_incl_byte_time_hi_d, uart_incl_byte_time_hi_q;
  logic [15:0] uart_incl_byte_time_lo_w, uart_incl_byte_time_hi_w;
  logic [15:0] uart_compass_byte_time_hi_d, uart_compass_byte_time_hi_q;
  logic [15:0] uart_compass_byte_time_lo_w, uart_compass_byte_time_hi_w;
  logic [15:0] uart_gps_byte_time_hi_d, uart_gps_byte_time_hi_q;
  logic [15:0] uart_gps_byte_time_lo_w, uart_gps_byte_time_hi_w;
  logic [15:0] uart_spare_byte_time_hi_d, uart_spare_byte_time_hi_q;
  logic [15:0] uart_spare_byte_time_lo_w, uart_spare_byte_time_hi_w;
  logic [15:0] uart_host_byte_time_hi_d, uart_host_byte_time_hi_q;
  logic [15:0] uart_host_byte_time_lo_w, uart_host_byte_time_hi_w;
  logic [15:0] uart_fog_frame_data_hw;
  logic [15:0] uart_incl_frame_data_hw;
  logic [15:0] uart_compass_frame_data_hw;
  logic [15:0] uart_gps_frame_data_hw;
  logic [15:0] uart_spare_frame_data_hw;
  logic [15:0] uart_host_frame_data_hw;
  logic uart_fog_frame_data_re;
  logic uart_incl_frame_data_re;
  logic uart_compass_frame_data_re;
  logic uart_gps_frame_data_re;
  logic uart_spare_frame_data_re;
  logic uart_host_frame_data_re;
  logic [31:0] uart_fog_frame_time_hw;
  logic [31:0] uart_incl_frame_time_hw;
  logic [31:0] uart_compass_frame_time_hw;
  logic [31:0] uart_gps_frame_time_hw;
  logic [31:0] uart_spare_frame_time_hw;
  logic [31:0] uart_host_frame_time_hw;
  logic [15:0] uart_fog_frame_time_hi_d, uart_fog_frame_time_hi_q;
  logic [15:0] uart_fog_frame_time_lo_w, uart_fog_frame_time_hi_w;
  logic [15:0] uart_incl_frame_time_hi_d, uart_incl_frame_time_hi_q;
  logic [15:0] uart_incl_frame_time_lo_w, uart_incl_frame_time_hi_w;
  logic [15:0] uart_compass_frame_time_hi_d, uart_compass_frame_time_hi_q;
  logic [15:0] uart_compass_frame_time_lo_w, uart_compass_frame_time_hi_w;
  logic [15:0] uart_gps_frame_time_hi_d, uart_gps_frame_time_hi_q;
  logic [15:0] uart_gps_frame_time_lo_w, uart_gps_frame_time_hi_w;
  logic [15:0] uart_spare_frame_time_hi_d, uart_spare_frame_time_hi_q;
  logic [15:0] uart_spare_frame_time_lo_w, uart_spare_frame_time_hi_w;
  logic [15:0] uart_host_frame_time_hi_d, uart_host_frame_time_hi_q;
  logic [15:0] uart_host_frame_time_lo_w, uart_host_frame_time_hi_w;
  logic [15:0] uart_fog_overrun_count_hw;
  logic [15:0] uart_incl_overrun_count_hw;
  logic [15:0] uart_compass_overrun_count_hw;
  logic [15:0] uart_gps_overrun_count_hw;
  logic [15:0] uart_spare_overrun_count_hw;
  logic [15:0] uart_host_overrun_count_hw;
  logic [31:0] uart_fog_cnt_good_hw;
  logic [31:0] uart_incl_cnt_good_hw;
  logic [31:0] uart_compass_cnt_good_hw;
  logic [31:0] uart_gps_cnt_good_hw;
  logic [31:0] uart_spare_cnt_good_hw;
  logic [31:0] uart_host_cnt_good_hw;
  logic [15:0] uart_fog_cnt_good_hi_d, uart_fog_cnt_good_hi_q;
  logic [15:0] uart_fog_cnt_good_lo_w, uart_fog_cnt_good_hi_w;
  logic [15:0] uart_incl_cnt_good_hi_d, uart_incl_cnt_good_hi_q;
  logic [15:0] uart_incl_cnt_good_lo_w, uart_incl_cnt_good_hi_w;
  logic [15:0] uart_compass_cnt_good_hi_d, uart_compass_cnt_good_hi_q;
  logic [15:0] uart_compass_cnt_good_lo_w, uart_compass_cnt_good_hi_w;
  logic [15:0] uart_gps_cnt_good_hi_d, uart_gps_cnt_good_hi_q;
  logic [15:0] uart_gps_cnt_good_lo_w, uart_gps_cnt_good_hi_w;
  logic [15:0] uart_spare_cnt_good_hi_d, uart_spare_cnt_good_hi_q;
  logic [15:0] uart_spare_cnt_good_lo_w, uart_spare_cnt_good_hi_w;
  logic [15:0] uart_host_cnt_good_hi_d, uart_host_cnt_good_hi_q;
  logic [15:0] uart_host_cnt_good_lo_w, uart_host_cnt_good_hi_w;
  logic [31:0] uart_fog_cnt_checksum_hw;
  logic [31:0] uart_incl_cnt_checksum_hw;
  logic [31:0] uart_compass_cnt_checksum_hw;
  logic [31:0] uart_gps_cnt_checksum_hw;
  logic [31:0] uart_spare_cnt_checksum_hw;
  logic [31:0] uart_host_cnt_checksum_hw;
  logic [15:0] uart_fog_cnt_checksum_hi_d, uart_fog_cnt_checksum_hi_q;
  logic [15:0] uart_fog_cnt_checksum_lo_w, uart_fog_cnt_checksum_hi_w;
  logic [15:0] uart_incl_cnt_checksum_hi_d, uart_incl_cnt_checksum_hi_q;
  logic [15:0] uart_incl_cnt_checksum_lo_w, uart_incl_cnt_checksum_hi_w;
  logic [15:0] uart_compass_cnt_checksum_hi_d, uart_compass_cnt_checksum_hi_q;
  logic [15:0] uart_compass_cnt_checksum_lo_w, uart_compass_cnt_checksum_hi_w;
  logic [15:0] uart_gps_cnt_checksum_hi_d, uart_gps_cnt_checksum_hi_q;
  logic [15:0] uart_gps_cnt_checksum_lo_w, uart_gps_cnt_checksum_hi_w;
  logic [15:0] uart_spare_cnt_checksum_hi_d, uart_spare_cnt_checksum_hi_q;
  logic [15:0] uart_spare_cnt_checksum_lo_w, uart_spare_cnt_checksum_hi_w;
  logic [15:0] uart_host_cnt_checksum_hi_d, uart_host_cnt_checksum_hi_q;
  logic [15:0] uart_host_cnt_checksum_lo_w, uart_host_cnt_checksum_hi_w;
  logic [31:0] uart_fog_cnt_skipped_hw;
  logic [31:0] uart_incl_cnt_skipped_hw;
  logic [31:0] uart_compass_cnt_skipped_hw;
  logic [31:0] uart_gps_cnt_skipped_hw;
  logic [31:0] uart_spare_cnt_skipped_hw;
  logic [31:0] uart_host_cnt_skipped_hw;
  logic [15:0] uart_fog_cnt_skipped_hi_d, uart_fog_cnt_skipped_hi_q;
  logic [15:0] uart_fog_cnt_skipped_lo_w, uart_fog_cnt_skipped_hi_w;
  logic [15:0] uart_incl_cnt_skipped_hi_d, uart_incl_cnt_skipped_hi_q;
  logic [15:0] uart_incl_cnt_skipped_lo_w, uart_incl_cnt_skipped_hi_w;
  logic [15:0] uart_compass_cnt_skipped_hi_d, uart_compass_cnt_skipped_hi_q;
  logic [15:0] uart_compass_cnt_skipped_lo_w, uart_compass_cnt_skipped_hi_w;
  logic [15:0] uart_gps_cnt_skipped_hi_d, uart_gps_cnt_skipped_hi_q;
  logic [15:0] uart_gps_cnt_skipped_lo_w, uart_gps_cnt_skipped_hi_w;
  logic [15:0] uart_spare_cnt_skipped_hi_d, uart_spare_cnt_skipped_hi_q;
  logic [15:0] uart_spare_cnt_skipped_lo_w, uart_spare_cnt_skipped_hi_w;
  logic [15:0] uart_host_cnt_skipped_hi_d, uart_host_cnt_skipped_hi_q;
  logic [15:0] uart_host_cnt_skipped_lo_w, uart_host_cnt_skipped_hi_w;
  logic [31:0] uart_fog_cnt_overrun_hw;
  logic [31:0] uart_incl_cnt_overrun_hw;
  logic [31:0] uart_compass_cnt_overrun_hw;
  logic [31:0] uart_gps_cnt_overrun_hw;
  logic [31:0] uart_spare_cnt_overrun_hw;
  logic [31:0] uart_host_cnt_overrun_hw;
  logic [15:0] uart_fog_cnt_overrun_hi_d, uart_fog_cnt_overrun_hi_q;
  logic [15:0] uart_fog_cnt_overrun_lo_w, uart_fog_cnt_overrun_hi_w;
  logic [15:0] uart_incl_cnt_overrun_hi_d, uart_incl_cnt_overrun_hi_q;
  logic [15:0] uart_incl_cnt_overrun_lo_w, uart_incl_cnt_overrun_hi_w;
  logic [15:0] uart_compass_cnt_overrun_hi_d, uart_compass_cnt_overrun_hi_q;
  logic [15:0] uart_compass_cnt_overrun_lo_w, uart_compass_cnt_overrun_hi_w;
  logic [15:0] uart_gps_cnt_overrun_hi_d, uart_gps_cnt_overrun_hi_q;
  logic [15:0] uart_gps_cnt_overrun_lo_w, uart_gps_cnt_overrun_hi_w;
  logic [15:0] uart_spare_cnt_overrun_hi_d, uart_spare_cnt_overrun_hi_q;
  logic [15:0] uart_spare_cnt_overrun_lo_w, uart_spare_cnt_overrun_hi_w;
  logic [15:0] uart_host_cnt_overrun_hi_d, uart_host_cnt_overrun_hi_q;
  logic [15:0] uart_host_cnt_overrun_lo_w, uart_host_cnt_overrun_hi_w;
  logic [31:0] uart_fog_cnt_line_err_hw;
  logic [31:0] uart_incl_cnt_line_err_hw;
  logic [31:0] uart_compass_cnt_line_err_hw;
  logic [31:0] uart_gps_cnt_line_err_hw;
  logic [31:0] uart_spare_cnt_line_err_hw;
  logic [31:0] uart_host_cnt_line_err_hw;
  logic [15:0] uart_fog_cnt_line_err_hi_d, uart_fog_cnt_line_err_hi_q;
  logic [15:0] uart_fog_cnt_line_err_lo_w, uart_fog_cnt_line_err_hi_w;
  logic [15:0] uart_incl_cnt_line_err_hi_d, uart_incl_cnt_line_err_hi_q;
  logic [15:0] uart_incl_cnt_line_err_lo_w, uart_incl_cnt_line_err_hi_w;
  logic [15:0] uart_compass_cnt_line_err_hi_d, uart_compass_cnt_line_err_hi_q;
  logic [15:0] uart_compass_cnt_line_err_lo_w, uart_compass_cnt_line_err_hi_w;
  logic [15:0] uart_gps_cnt_line_err_hi_d, uart_gps_cnt_line_err_hi_q;
  logic [15:0] uart_gps_cnt_line_err_lo_w, uart_gps_cnt_line_err_hi_w;
  logic [15:0] uart_spare_cnt_line_err_hi_d, uart_spare_cnt_line_err_hi_q;
  logic [15:0] uart_spare_cnt_line_err_lo_w, uart_spare_cnt_line_err_hi_w;
  logic [15:0] uart_host_cnt_line_err_hi_d, uart_host_cnt_line_err_hi_q;
  logic [15:0] uart_host_cnt_line_err_lo_w, uart_host_cnt_line_err_hi_w;
  logic [15:0] uart_fog_frame_fifo_count_hw;
  logic [15:0] uart_incl_frame_fifo_count_hw;
  logic [15:0] uart_compass_frame_fifo_count_hw;
  logic [15:0] uart_gps_frame_fifo_count_hw;
  logic [15:0] uart_spare_frame_fifo_count_hw;
  logic [15:0] uart_host_frame_fifo_count_hw;
  logic [15:0] uart_fog_frame_drop_count_hw;
  logic [15:0] uart_incl_frame_drop_count_hw;
  logic [15:0] uart_compass_frame_drop_count_hw;
  logic [15:0] uart_gps_frame_drop_count_hw;
  logic [15:0] uart_spare_frame_drop_count_hw;
  logic [15:0] uart_host_frame_drop_count_hw;
  logic [15:0] tx_ctrl_d, tx_ctrl_q;
  logic [15:0] tx_baud_lo_d, tx_baud_lo_q;
  logic [15:0] tx_baud_hi_d, tx_baud_hi_q;
  logic [15:0] tx_data_wdata_d, tx_data_wdata_q;
  logic tx_data_we_d, tx_data_we_q;
  logic [15:0] tx_status_hw;
  logic [15:0] tx_cmd_pulse_d, tx_cmd_pulse_q;
  logic [15:0] enc_ctrl_d, enc_ctrl_q;
  logic [15:0] enc_cmd_pulse_d, enc_cmd_pulse_q;
  logic [15:0] enc_adc_period_d, enc_adc_period_q;
  logic [15:0] enc_sin_offset_d, enc_sin_offset_q;
  logic [15:0] enc_cos_offset_d, enc_cos_offset_q;
  logic [15:0] enc_sin_gain_d, enc_sin_gain_q;
  logic [15:0] enc_cos_gain_d, enc_cos_gain_q;
  logic [15:0] enc_quad_d, enc_quad_q;
  logic [15:0] enc_amp_min_d, enc_amp_min_q;
  logic [15:0] enc_amp_max_d, enc_amp_max_q;
  logic [31:0] enc_position_hw;
  logic enc_position_re;
  logic [15:0] enc_position_hi_d, enc_position_hi_q;
  logic [15:0] enc_position_lo_w, enc_position_hi_w;
  logic [15:0] enc_phase_hw;
  logic [15:0] enc_magnitude_hw;
  logic [31:0] enc_index_position_hw;
  logic [15:0] enc_index_position_hi_d, enc_index_position_hi_q;
  logic [15:0] enc_index_position_lo_w, enc_index_position_hi_w;
  logic [15:0] enc_status_hw;
  logic [15:0] enc_stat_sin_min_hw;
  logic [15:0] enc_stat_sin_max_hw;
  logic [15:0] enc_stat_cos_min_hw;
  logic [15:0] enc_stat_cos_max_hw;
  logic [15:0] enc_stat_sum_min_hw;
  logic [15:0] enc_stat_sum_max_hw;
  logic [15:0] enc_stat_diff_min_hw;
  logic [15:0] enc_stat_diff_max_hw;
  logic [15:0] pwm_ctrl_d, pwm_ctrl_q;
  logic [15:0] pwm_cmd_pulse_d, pwm_cmd_pulse_q;
  logic [15:0] pwm_top_d, pwm_top_q;
  logic [15:0] pwm_deadtime_d, pwm_deadtime_q;
  logic [15:0] pwm_duty_d, pwm_duty_q;
  logic pwm_duty_we_d, pwm_duty_we_q;
  logic [15:0] pwm_watchdog_d, pwm_watchdog_q;
  logic [15:0] pwm_status_hw;
  logic [15:0] pwm_period_count_hw;
  logic [15:0] rdata_d, rdata_q;

  assign sys_time_hw = sys_time_i;
  assign sys_irq_status_set = sys_irq_status_set_i;
  assign sys_irq_raw_hw = sys_irq_raw_i;
  assign sys_wdog_status_set = sys_wdog_status_set_i;
  assign uart_fog_status_hw = {4'h0, uart_status_frame_overflow_i[0], uart_status_frame_valid_i[0], uart_status_byte_valid_i[0], uart_status_overrun_i[0], 2'h0, uart_status_fifo_count_i[5:0]};
  assign uart_incl_status_hw = {4'h0, uart_status_frame_overflow_i[1], uart_status_frame_valid_i[1], uart_status_byte_valid_i[1], uart_status_overrun_i[1], 2'h0, uart_status_fifo_count_i[11:6]};
  assign uart_compass_status_hw = {4'h0, uart_status_frame_overflow_i[2], uart_status_frame_valid_i[2], uart_status_byte_valid_i[2], uart_status_overrun_i[2], 2'h0, uart_status_fifo_count_i[17:12]};
  assign uart_gps_status_hw = {4'h0, uart_status_frame_overflow_i[3], uart_status_frame_valid_i[3], uart_status_byte_valid_i[3], uart_status_overrun_i[3], 2'h0, uart_status_fifo_count_i[23:18]};
  assign uart_spare_status_hw = {4'h0, uart_status_frame_overflow_i[4], uart_status_frame_valid_i[4], uart_status_byte_valid_i[4], uart_status_overrun_i[4], 2'h0, uart_status_fifo_count_i[29:24]};
  assign uart_host_status_hw = {4'h0, uart_status_frame_overflow_i[5], uart_status_frame_valid_i[5], uart_status_byte_valid_i[5], uart_status_overrun_i[5], 2'h0, uart_status_fifo_count_i[35:30]};
  assign uart_fog_rx_data_hw = {uart_rx_data_valid_i[0], 2'h0, uart_rx_data_gap_i[0], uart_rx_data_flags_i[3:0], uart_rx_data_data_i[7:0]};
  assign uart_incl_rx_data_hw = {uart_rx_data_valid_i[1], 2'h0, uart_rx_data_gap_i[1], uart_rx_data_flags_i[7:4], uart_rx_data_data_i[15:8]};
  assign uart_compass_rx_data_hw = {uart_rx_data_valid_i[2], 2'h0, uart_rx_data_gap_i[2], uart_rx_data_flags_i[11:8], uart_rx_data_data_i[23:16]};
  assign uart_gps_rx_data_hw = {uart_rx_data_valid_i[3], 2'h0, uart_rx_data_gap_i[3], uart_rx_data_flags_i[15:12], uart_rx_data_data_i[31:24]};
  assign uart_spare_rx_data_hw = {uart_rx_data_valid_i[4], 2'h0, uart_rx_data_gap_i[4], uart_rx_data_flags_i[19:16], uart_rx_data_data_i[39:32]};
  assign uart_host_rx_data_hw = {uart_rx_data_valid_i[5], 2'h0, uart_rx_data_gap_i[5], uart_rx_data_flags_i[23:20], uart_rx_data_data_i[47:40]};
  assign uart_fog_byte_time_hw = uart_byte_time_i[31:0];
  assign uart_incl_byte_time_hw = uart_byte_time_i[63:32];
  assign uart_compass_byte_time_hw = uart_byte_time_i[95:64];
  assign uart_gps_byte_time_hw = uart_byte_time_i[127:96];
  assign uart_spare_byte_time_hw = uart_byte_time_i[159:128];
  assign uart_host_byte_time_hw = uart_byte_time_i[191:160];
  assign uart_fog_frame_data_hw = {uart_frame_data_valid_i[0], 5'h0, uart_frame_data_last_i[0], uart_frame_data_first_i[0], uart_frame_data_data_i[7:0]};
  assign uart_incl_frame_data_hw = {uart_frame_data_valid_i[1], 5'h0, uart_frame_data_last_i[1], uart_frame_data_first_i[1], uart_frame_data_data_i[15:8]};
  assign uart_compass_frame_data_hw = {uart_frame_data_valid_i[2], 5'h0, uart_frame_data_last_i[2], uart_frame_data_first_i[2], uart_frame_data_data_i[23:16]};
  assign uart_gps_frame_data_hw = {uart_frame_data_valid_i[3], 5'h0, uart_frame_data_last_i[3], uart_frame_data_first_i[3], uart_frame_data_data_i[31:24]};
  assign uart_spare_frame_data_hw = {uart_frame_data_valid_i[4], 5'h0, uart_frame_data_last_i[4], uart_frame_data_first_i[4], uart_frame_data_data_i[39:32]};
  assign uart_host_frame_data_hw = {uart_frame_data_valid_i[5], 5'h0, uart_frame_data_last_i[5], uart_frame_data_first_i[5], uart_frame_data_data_i[47:40]};
  assign uart_fog_frame_time_hw = uart_frame_time_i[31:0];
  assign uart_incl_frame_time_hw = uart_frame_time_i[63:32];
  assign uart_compass_frame_time_hw = uart_frame_time_i[95:64];
  assign uart_gps_frame_time_hw = uart_frame_time_i[127:96];
  assign uart_spare_frame_time_hw = uart_frame_time_i[159:128];
  assign uart_host_frame_time_hw = uart_frame_time_i[191:160];
  assign uart_fog_overrun_count_hw = uart_overrun_count_i[15:0];
  assign uart_incl_overrun_count_hw = uart_overrun_count_i[31:16];
  assign uart_compass_overrun_count_hw = uart_overrun_count_i[47:32];
  assign uart_gps_overrun_count_hw = uart_overrun_count_i[63:48];
  assign uart_spare_overrun_count_hw = uart_overrun_count_i[79:64];
  assign uart_host_overrun_count_hw = uart_overrun_count_i[95:80];
  assign uart_fog_cnt_good_hw = uart_cnt_good_i[31:0];
  assign uart_incl_cnt_good_hw = uart_cnt_good_i[63:32];
  assign uart_compass_cnt_good_hw = uart_cnt_good_i[95:64];
  assign uart_gps_cnt_good_hw = uart_cnt_good_i[127:96];
  assign uart_spare_cnt_good_hw = uart_cnt_good_i[159:128];
  assign uart_host_cnt_good_hw = uart_cnt_good_i[191:160];
  assign uart_fog_cnt_checksum_hw = uart_cnt_checksum_i[31:0];
  assign uart_incl_cnt_checksum_hw = uart_cnt_checksum_i[63:32];
  assign uart_compass_cnt_checksum_hw = uart_cnt_checksum_i[95:64];
  assign uart_gps_cnt_checksum_hw = uart_cnt_checksum_i[127:96];
  assign uart_spare_cnt_checksum_hw = uart_cnt_checksum_i[159:128];
  assign uart_host_cnt_checksum_hw = uart_cnt_checksum_i[191:160];
  assign uart_fog_cnt_skipped_hw = uart_cnt_skipped_i[31:0];
  assign uart_incl_cnt_skipped_hw = uart_cnt_skipped_i[63:32];
  assign uart_compass_cnt_skipped_hw = uart_cnt_skipped_i[95:64];
  assign uart_gps_cnt_skipped_hw = uart_cnt_skipped_i[127:96];
  assign uart_spare_cnt_skipped_hw = uart_cnt_skipped_i[159:128];
  assign uart_host_cnt_skipped_hw = uart_cnt_skipped_i[191:160];
  assign uart_fog_cnt_overrun_hw = uart_cnt_overrun_i[31:0];
  assign uart_incl_cnt_overrun_hw = uart_cnt_overrun_i[63:32];
  assign uart_compass_cnt_overrun_hw = uart_cnt_overrun_i[95:64];
  assign uart_gps_cnt_overrun_hw = uart_cnt_overrun_i[127:96];
  assign uart_spare_cnt_overrun_hw = uart_cnt_overrun_i[159:128];
  assign uart_host_cnt_overrun_hw = uart_cnt_overrun_i[191:160];
  assign uart_fog_cnt_line_err_hw = uart_cnt_line_err_i[31:0];
  assign uart_incl_cnt_line_err_hw = uart_cnt_line_err_i[63:32];
  assign uart_compass_cnt_line_err_hw = uart_cnt_line_err_i[95:64];
  assign uart_gps_cnt_line_err_hw = uart_cnt_line_err_i[127:96];
  assign uart_spare_cnt_line_err_hw = uart_cnt_line_err_i[159:128];
  assign uart_host_cnt_line_err_hw = uart_cnt_line_err_i[191:160];
  assign uart_fog_frame_fifo_count_hw = uart_frame_fifo_count_i[15:0];
  assign uart_incl_frame_fifo_count_hw = uart_frame_fifo_count_i[31:16];
  assign uart_compass_frame_fifo_count_hw = uart_frame_fifo_count_i[47:32];
  assign uart_gps_frame_fifo_count_hw = uart_frame_fifo_count_i[63:48];
  assign uart_spare_frame_fifo_count_hw = uart_frame_fifo_count_i[79:64];
  assign uart_host_frame_fifo_count_hw = uart_frame_fifo_count_i[95:80];
  assign uart_fog_frame_drop_count_hw = uart_frame_drop_count_i[15:0];
  assign uart_incl_frame_drop_count_hw = uart_frame_drop_count_i[31:16];
  assign uart_compass_frame_drop_count_hw = uart_frame_drop_count_i[47:32];
  assign uart_gps_frame_drop_count_hw = uart_frame_drop_count_i[63:48];
  assign uart_spare_frame_drop_count_hw = uart_frame_drop_count_i[79:64];
  assign uart_host_frame_drop_count_hw = uart_frame_drop_count_i[95:80];
  assign tx_status_hw = {5'h0, tx_status_dropped_i, tx_status_empty_i, tx_status_busy_i, tx_status_free_i};
  assign enc_position_hw = enc_position_i;
  assign enc_phase_hw = enc_phase_i;
  assign enc_magnitude_hw = enc_magnitude_i;
  assign enc_index_position_hw = enc_index_position_i;
  assign enc_status_hw = {enc_status_sample_count_i, 4'h0, enc_status_amplitude_now_i, enc_status_fault_overspeed_i, enc_status_fault_amplitude_i, enc_status_index_seen_i};
  assign enc_stat_sin_min_hw = enc_stat_sin_min_i;
  assign enc_stat_sin_max_hw = enc_stat_sin_max_i;
  assign enc_stat_cos_min_hw = enc_stat_cos_min_i;
  assign enc_stat_cos_max_hw = enc_stat_cos_max_i;
  assign enc_stat_sum_min_hw = enc_stat_sum_min_i;
  assign enc_stat_sum_max_hw = enc_stat_sum_max_i;
  assign enc_stat_diff_min_hw = enc_stat_diff_min_i;
  assign enc_stat_diff_max_hw = enc_stat_diff_max_i;
  assign pwm_status_hw = {14'h0, pwm_status_watchdog_i, pwm_status_fault_latched_i};
  assign pwm_period_count_hw = pwm_period_count_i;

  always_comb begin
    sys_scratch_d = sys_scratch_q;
    sys_time_hi_d = sys_time_hi_q;
    sys_irq_status_d = sys_irq_status_q;
    sys_irq_enable_d = sys_irq_enable_q;
    sys_wdog_timeout_d = sys_wdog_timeout_q;
    sys_wdog_kick_wdata_d = sys_wdog_kick_wdata_q;
    sys_wdog_kick_we_d = sys_wdog_kick_we_q;
    sys_wdog_kick_we_d = 1'b0;
    sys_wdog_status_d = sys_wdog_status_q;
    uart_fog_ctrl_d = uart_fog_ctrl_q;
    uart_incl_ctrl_d = uart_incl_ctrl_q;
    uart_compass_ctrl_d = uart_compass_ctrl_q;
    uart_gps_ctrl_d = uart_gps_ctrl_q;
    uart_spare_ctrl_d = uart_spare_ctrl_q;
    uart_host_ctrl_d = uart_host_ctrl_q;
    uart_fog_baud_lo_d = uart_fog_baud_lo_q;
    uart_fog_baud_hi_d = uart_fog_baud_hi_q;
    uart_incl_baud_lo_d = uart_incl_baud_lo_q;
    uart_incl_baud_hi_d = uart_incl_baud_hi_q;
    uart_compass_baud_lo_d = uart_compass_baud_lo_q;
    uart_compass_baud_hi_d = uart_compass_baud_hi_q;
    uart_gps_baud_lo_d = uart_gps_baud_lo_q;
    uart_gps_baud_hi_d = uart_gps_baud_hi_q;
    uart_spare_baud_lo_d = uart_spare_baud_lo_q;
    uart_spare_baud_hi_d = uart_spare_baud_hi_q;
    uart_host_baud_lo_d = uart_host_baud_lo_q;
    uart_host_baud_hi_d = uart_host_baud_hi_q;
    uart_fog_sync_lo_d = uart_fog_sync_lo_q;
    uart_fog_sync_hi_d = uart_fog_sync_hi_q;
    uart_incl_sync_lo_d = uart_incl_sync_lo_q;
    uart_incl_sync_hi_d = uart_incl_sync_hi_q;
    uart_compass_sync_lo_d = uart_compass_sync_lo_q;
    uart_compass_sync_hi_d = uart_compass_sync_hi_q;
    uart_gps_sync_lo_d = uart_gps_sync_lo_q;
    uart_gps_sync_hi_d = uart_gps_sync_hi_q;
    uart_spare_sync_lo_d = uart_spare_sync_lo_q;
    uart_spare_sync_hi_d = uart_spare_sync_hi_q;
    uart_host_sync_lo_d = uart_host_sync_lo_q;
    uart_host_sync_hi_d = uart_host_sync_hi_q;
    uart_fog_frame_cfg_d = uart_fog_frame_cfg_q;
    uart_incl_frame_cfg_d = uart_incl_frame_cfg_q;
    uart_compass_frame_cfg_d = uart_compass_frame_cfg_q;
    uart_gps_frame_cfg_d = uart_gps_frame_cfg_q;
    uart_spare_frame_cfg_d = uart_spare_frame_cfg_q;
    uart_host_frame_cfg_d = uart_host_frame_cfg_q;
    uart_fog_checksum_from_d = uart_fog_checksum_from_q;
    uart_incl_checksum_from_d = uart_incl_checksum_from_q;
    uart_compass_checksum_from_d = uart_compass_checksum_from_q;
    uart_gps_checksum_from_d = uart_gps_checksum_from_q;
    uart_spare_checksum_from_d = uart_spare_checksum_from_q;
    uart_host_checksum_from_d = uart_host_checksum_from_q;
    uart_fog_cmd_pulse_d = uart_fog_cmd_pulse_q;
    uart_fog_cmd_pulse_d = 16'h0;
    uart_incl_cmd_pulse_d = uart_incl_cmd_pulse_q;
    uart_incl_cmd_pulse_d = 16'h0;
    uart_compass_cmd_pulse_d = uart_compass_cmd_pulse_q;
    uart_compass_cmd_pulse_d = 16'h0;
    uart_gps_cmd_pulse_d = uart_gps_cmd_pulse_q;
    uart_gps_cmd_pulse_d = 16'h0;
    uart_spare_cmd_pulse_d = uart_spare_cmd_pulse_q;
    uart_spare_cmd_pulse_d = 16'h0;
    uart_host_cmd_pulse_d = uart_host_cmd_pulse_q;
    uart_host_cmd_pulse_d = 16'h0;
    uart_fog_byte_time_hi_d = uart_fog_byte_time_hi_q;
    uart_incl_byte_time_hi_d = uart_incl_byte_time_hi_q;
    uart_compass_byte_time_hi_d = uart_compass_byte_time_hi_q;
    uart_gps_byte_time_hi_d = uart_gps_byte_time_hi_q;
    uart_spare_byte_time_hi_d = uart_spare_byte_time_hi_q;
    uart_host_byte_time_hi_d = uart_host_byte_time_hi_q;
    uart_fog_frame_time_hi_d = uart_fog_frame_time_hi_q;
    uart_incl_frame_time_hi_d = uart_incl_frame_time_hi_q;
    uart_compass_frame_time_hi_d = uart_compass_frame_time_hi_q;
    uart_gps_frame_time_hi_d = uart_gps_frame_time_hi_q;
    uart_spare_frame_time_hi_d = uart_spare_frame_time_hi_q;
    uart_host_frame_time_hi_d = uart_host_frame_time_hi_q;
    uart_fog_cnt_good_hi_d = uart_fog_cnt_good_hi_q;
    uart_incl_cnt_good_hi_d = uart_incl_cnt_good_hi_q;
    uart_compass_cnt_good_hi_d = uart_compass_cnt_good_hi_q;
    uart_gps_cnt_good_hi_d = uart_gps_cnt_good_hi_q;
    uart_spare_cnt_good_hi_d = uart_spare_cnt_good_hi_q;
    uart_host_cnt_good_hi_d = uart_host_cnt_good_hi_q;
    uart_fog_cnt_checksum_hi_d = uart_fog_cnt_checksum_hi_q;
    uart_incl_cnt_checksum_hi_d = uart_incl_cnt_checksum_hi_q;
    uart_compass_cnt_checksum_hi_d = uart_compass_cnt_checksum_hi_q;
    uart_gps_cnt_checksum_hi_d = uart_gps_cnt_checksum_hi_q;
    uart_spare_cnt_checksum_hi_d = uart_spare_cnt_checksum_hi_q;
    uart_host_cnt_checksum_hi_d = uart_host_cnt_checksum_hi_q;
    uart_fog_cnt_skipped_hi_d = uart_fog_cnt_skipped_hi_q;
    uart_incl_cnt_skipped_hi_d = uart_incl_cnt_skipped_hi_q;
    uart_compass_cnt_skipped_hi_d = uart_compass_cnt_skipped_hi_q;
    uart_gps_cnt_skipped_hi_d = uart_gps_cnt_skipped_hi_q;
    uart_spare_cnt_skipped_hi_d = uart_spare_cnt_skipped_hi_q;
    uart_host_cnt_skipped_hi_d = uart_host_cnt_skipped_hi_q;
    uart_fog_cnt_overrun_hi_d = uart_fog_cnt_overrun_hi_q;
    uart_incl_cnt_overrun_hi_d = uart_incl_cnt_overrun_hi_q;
    uart_compass_cnt_overrun_hi_d = uart_compass_cnt_overrun_hi_q;
    uart_gps_cnt_overrun_hi_d = uart_gps_cnt_overrun_hi_q;
    uart_spare_cnt_overrun_hi_d = uart_spare_cnt_overrun_hi_q;
    uart_host_cnt_overrun_hi_d = uart_host_cnt_overrun_hi_q;
    uart_fog_cnt_line_err_hi_d = uart_fog_cnt_line_err_hi_q;
    uart_incl_cnt_line_err_hi_d = uart_incl_cnt_line_err_hi_q;
    uart_compass_cnt_line_err_hi_d = uart_compass_cnt_line_err_hi_q;
    uart_gps_cnt_line_err_hi_d = uart_gps_cnt_line_err_hi_q;
    uart_spare_cnt_line_err_hi_d = uart_spare_cnt_line_err_hi_q;
    uart_host_cnt_line_err_hi_d = uart_host_cnt_line_err_hi_q;
    tx_ctrl_d = tx_ctrl_q;
    tx_baud_lo_d = tx_baud_lo_q;
    tx_baud_hi_d = tx_baud_hi_q;
    tx_data_wdata_d = tx_data_wdata_q;
    tx_data_we_d = tx_data_we_q;
    tx_data_we_d = 1'b0;
    tx_cmd_pulse_d = tx_cmd_pulse_q;
    tx_cmd_pulse_d = 16'h0;
    enc_ctrl_d = enc_ctrl_q;
    enc_cmd_pulse_d = enc_cmd_pulse_q;
    enc_cmd_pulse_d = 16'h0;
    enc_adc_period_d = enc_adc_period_q;
    enc_sin_offset_d = enc_sin_offset_q;
    enc_cos_offset_d = enc_cos_offset_q;
    enc_sin_gain_d = enc_sin_gain_q;
    enc_cos_gain_d = enc_cos_gain_q;
    enc_quad_d = enc_quad_q;
    enc_amp_min_d = enc_amp_min_q;
    enc_amp_max_d = enc_amp_max_q;
    enc_position_hi_d = enc_position_hi_q;
    enc_index_position_hi_d = enc_index_position_hi_q;
    pwm_ctrl_d = pwm_ctrl_q;
    pwm_cmd_pulse_d = pwm_cmd_pulse_q;
    pwm_cmd_pulse_d = 16'h0;
    pwm_top_d = pwm_top_q;
    pwm_deadtime_d = pwm_deadtime_q;
    pwm_duty_d = pwm_duty_q;
    pwm_duty_we_d = pwm_duty_we_q;
    pwm_duty_we_d = 1'b0;
    pwm_watchdog_d = pwm_watchdog_q;
    rdata_d = rdata_q;
    if (reg_we_i) begin
      if (reg_addr_i == 12'h002) sys_scratch_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h005) sys_irq_status_d = sys_irq_status_d & ~reg_wdata_i;
      if (reg_addr_i == 12'h006) sys_irq_enable_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h008) sys_wdog_timeout_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h009) begin
        sys_wdog_kick_wdata_d = reg_wdata_i & 16'hFFFF;
        sys_wdog_kick_we_d = 1'b1;
      end
      if (reg_addr_i == 12'h00A) sys_wdog_status_d = sys_wdog_status_d & ~reg_wdata_i;
      if (reg_addr_i == 12'h100) uart_fog_ctrl_d = reg_wdata_i & 16'h000F;
      if (reg_addr_i == 12'h120) uart_incl_ctrl_d = reg_wdata_i & 16'h000F;
      if (reg_addr_i == 12'h140) uart_compass_ctrl_d = reg_wdata_i & 16'h000F;
      if (reg_addr_i == 12'h160) uart_gps_ctrl_d = reg_wdata_i & 16'h000F;
      if (reg_addr_i == 12'h180) uart_spare_ctrl_d = reg_wdata_i & 16'h000F;
      if (reg_addr_i == 12'h1A0) uart_host_ctrl_d = reg_wdata_i & 16'h000F;
      if (reg_addr_i == 12'h101) uart_fog_baud_lo_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h102) uart_fog_baud_hi_d = reg_wdata_i & 16'h00FF;
      if (reg_addr_i == 12'h121) uart_incl_baud_lo_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h122) uart_incl_baud_hi_d = reg_wdata_i & 16'h00FF;
      if (reg_addr_i == 12'h141) uart_compass_baud_lo_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h142) uart_compass_baud_hi_d = reg_wdata_i & 16'h00FF;
      if (reg_addr_i == 12'h161) uart_gps_baud_lo_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h162) uart_gps_baud_hi_d = reg_wdata_i & 16'h00FF;
      if (reg_addr_i == 12'h181) uart_spare_baud_lo_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h182) uart_spare_baud_hi_d = reg_wdata_i & 16'h00FF;
      if (reg_addr_i == 12'h1A1) uart_host_baud_lo_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h1A2) uart_host_baud_hi_d = reg_wdata_i & 16'h00FF;
      if (reg_addr_i == 12'h103) uart_fog_sync_lo_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h104) uart_fog_sync_hi_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h123) uart_incl_sync_lo_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h124) uart_incl_sync_hi_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h143) uart_compass_sync_lo_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h144) uart_compass_sync_hi_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h163) uart_gps_sync_lo_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h164) uart_gps_sync_hi_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h183) uart_spare_sync_lo_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h184) uart_spare_sync_hi_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h1A3) uart_host_sync_lo_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h1A4) uart_host_sync_hi_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h105) uart_fog_frame_cfg_d = reg_wdata_i & 16'h1FFF;
      if (reg_addr_i == 12'h125) uart_incl_frame_cfg_d = reg_wdata_i & 16'h1FFF;
      if (reg_addr_i == 12'h145) uart_compass_frame_cfg_d = reg_wdata_i & 16'h1FFF;
      if (reg_addr_i == 12'h165) uart_gps_frame_cfg_d = reg_wdata_i & 16'h1FFF;
      if (reg_addr_i == 12'h185) uart_spare_frame_cfg_d = reg_wdata_i & 16'h1FFF;
      if (reg_addr_i == 12'h1A5) uart_host_frame_cfg_d = reg_wdata_i & 16'h1FFF;
      if (reg_addr_i == 12'h106) uart_fog_checksum_from_d = reg_wdata_i & 16'h003F;
      if (reg_addr_i == 12'h126) uart_incl_checksum_from_d = reg_wdata_i & 16'h003F;
      if (reg_addr_i == 12'h146) uart_compass_checksum_from_d = reg_wdata_i & 16'h003F;
      if (reg_addr_i == 12'h166) uart_gps_checksum_from_d = reg_wdata_i & 16'h003F;
      if (reg_addr_i == 12'h186) uart_spare_checksum_from_d = reg_wdata_i & 16'h003F;
      if (reg_addr_i == 12'h1A6) uart_host_checksum_from_d = reg_wdata_i & 16'h003F;
      if (reg_addr_i == 12'h108) uart_fog_cmd_pulse_d = reg_wdata_i & 16'h0003;
      if (reg_addr_i == 12'h128) uart_incl_cmd_pulse_d = reg_wdata_i & 16'h0003;
      if (reg_addr_i == 12'h148) uart_compass_cmd_pulse_d = reg_wdata_i & 16'h0003;
      if (reg_addr_i == 12'h168) uart_gps_cmd_pulse_d = reg_wdata_i & 16'h0003;
      if (reg_addr_i == 12'h188) uart_spare_cmd_pulse_d = reg_wdata_i & 16'h0003;
      if (reg_addr_i == 12'h1A8) uart_host_cmd_pulse_d = reg_wdata_i & 16'h0003;
      if (reg_addr_i == 12'h200) tx_ctrl_d = reg_wdata_i & 16'h0007;
      if (reg_addr_i == 12'h201) tx_baud_lo_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h202) tx_baud_hi_d = reg_wdata_i & 16'h00FF;
      if (reg_addr_i == 12'h203) begin
        tx_data_wdata_d = reg_wdata_i & 16'h00FF;
        tx_data_we_d = 1'b1;
      end
      if (reg_addr_i == 12'h205) tx_cmd_pulse_d = reg_wdata_i & 16'h0001;
      if (reg_addr_i == 12'h300) enc_ctrl_d = reg_wdata_i & 16'h0001;
      if (reg_addr_i == 12'h301) enc_cmd_pulse_d = reg_wdata_i & 16'h0007;
      if (reg_addr_i == 12'h302) enc_adc_period_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h303) enc_sin_offset_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h304) enc_cos_offset_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h305) enc_sin_gain_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h306) enc_cos_gain_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h307) enc_quad_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h308) enc_amp_min_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h309) enc_amp_max_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h380) pwm_ctrl_d = reg_wdata_i & 16'h0001;
      if (reg_addr_i == 12'h381) pwm_cmd_pulse_d = reg_wdata_i & 16'h0001;
      if (reg_addr_i == 12'h382) pwm_top_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h383) pwm_deadtime_d = reg_wdata_i & 16'h00FF;
      if (reg_addr_i == 12'h384) pwm_duty_d = reg_wdata_i & 16'hFFFF;
      if (reg_addr_i == 12'h384) pwm_duty_we_d = 1'b1;
      if (reg_addr_i == 12'h385) pwm_watchdog_d = reg_wdata_i & 16'h00FF;
    end
    if (reg_re_i) begin
      if (reg_addr_i == 12'h003) sys_time_hi_d = sys_time_hi_w;
      if (reg_addr_i == 12'h10A) uart_fog_byte_time_hi_d = uart_fog_byte_time_hi_w;
      if (reg_addr_i == 12'h12A) uart_incl_byte_time_hi_d = uart_incl_byte_time_hi_w;
      if (reg_addr_i == 12'h14A) uart_compass_byte_time_hi_d = uart_compass_byte_time_hi_w;
      if (reg_addr_i == 12'h16A) uart_gps_byte_time_hi_d = uart_gps_byte_time_hi_w;
      if (reg_addr_i == 12'h18A) uart_spare_byte_time_hi_d = uart_spare_byte_time_hi_w;
      if (reg_addr_i == 12'h1AA) uart_host_byte_time_hi_d = uart_host_byte_time_hi_w;
      if (reg_addr_i == 12'h10D) uart_fog_frame_time_hi_d = uart_fog_frame_time_hi_w;
      if (reg_addr_i == 12'h12D) uart_incl_frame_time_hi_d = uart_incl_frame_time_hi_w;
      if (reg_addr_i == 12'h14D) uart_compass_frame_time_hi_d = uart_compass_frame_time_hi_w;
      if (reg_addr_i == 12'h16D) uart_gps_frame_time_hi_d = uart_gps_frame_time_hi_w;
      if (reg_addr_i == 12'h18D) uart_spare_frame_time_hi_d = uart_spare_frame_time_hi_w;
      if (reg_addr_i == 12'h1AD) uart_host_frame_time_hi_d = uart_host_frame_time_hi_w;
      if (reg_addr_i == 12'h110) uart_fog_cnt_good_hi_d = uart_fog_cnt_good_hi_w;
      if (reg_addr_i == 12'h130) uart_incl_cnt_good_hi_d = uart_incl_cnt_good_hi_w;
      if (reg_addr_i == 12'h150) uart_compass_cnt_good_hi_d = uart_compass_cnt_good_hi_w;
      if (reg_addr_i == 12'h170) uart_gps_cnt_good_hi_d = uart_gps_cnt_good_hi_w;
      if (reg_addr_i == 12'h190) uart_spare_cnt_good_hi_d = uart_spare_cnt_good_hi_w;
      if (reg_addr_i == 12'h1B0) uart_host_cnt_good_hi_d = uart_host_cnt_good_hi_w;
      if (reg_addr_i == 12'h112) uart_fog_cnt_checksum_hi_d = uart_fog_cnt_checksum_hi_w;
      if (reg_addr_i == 12'h132) uart_incl_cnt_checksum_hi_d = uart_incl_cnt_checksum_hi_w;
      if (reg_addr_i == 12'h152) uart_compass_cnt_checksum_hi_d = uart_compass_cnt_checksum_hi_w;
      if (reg_addr_i == 12'h172) uart_gps_cnt_checksum_hi_d = uart_gps_cnt_checksum_hi_w;
      if (reg_addr_i == 12'h192) uart_spare_cnt_checksum_hi_d = uart_spare_cnt_checksum_hi_w;
      if (reg_addr_i == 12'h1B2) uart_host_cnt_checksum_hi_d = uart_host_cnt_checksum_hi_w;
      if (reg_addr_i == 12'h114) uart_fog_cnt_skipped_hi_d = uart_fog_cnt_skipped_hi_w;
      if (reg_addr_i == 12'h134) uart_incl_cnt_skipped_hi_d = uart_incl_cnt_skipped_hi_w;
      if (reg_addr_i == 12'h154) uart_compass_cnt_skipped_hi_d = uart_compass_cnt_skipped_hi_w;
      if (reg_addr_i == 12'h174) uart_gps_cnt_skipped_hi_d = uart_gps_cnt_skipped_hi_w;
      if (reg_addr_i == 12'h194) uart_spare_cnt_skipped_hi_d = uart_spare_cnt_skipped_hi_w;
      if (reg_addr_i == 12'h1B4) uart_host_cnt_skipped_hi_d = uart_host_cnt_skipped_hi_w;
      if (reg_addr_i == 12'h116) uart_fog_cnt_overrun_hi_d = uart_fog_cnt_overrun_hi_w;
      if (reg_addr_i == 12'h136) uart_incl_cnt_overrun_hi_d = uart_incl_cnt_overrun_hi_w;
      if (reg_addr_i == 12'h156) uart_compass_cnt_overrun_hi_d = uart_compass_cnt_overrun_hi_w;
      if (reg_addr_i == 12'h176) uart_gps_cnt_overrun_hi_d = uart_gps_cnt_overrun_hi_w;
      if (reg_addr_i == 12'h196) uart_spare_cnt_overrun_hi_d = uart_spare_cnt_overrun_hi_w;
      if (reg_addr_i == 12'h1B6) uart_host_cnt_overrun_hi_d = uart_host_cnt_overrun_hi_w;
      if (reg_addr_i == 12'h118) uart_fog_cnt_line_err_hi_d = uart_fog_cnt_line_err_hi_w;
      if (reg_addr_i == 12'h138) uart_incl_cnt_line_err_hi_d = uart_incl_cnt_line_err_hi_w;
      if (reg_addr_i == 12'h158) uart_compass_cnt_line_err_hi_d = uart_compass_cnt_line_err_hi_w;
      if (reg_addr_i == 12'h178) uart_gps_cnt_line_err_hi_d = uart_gps_cnt_line_err_hi_w;
      if (reg_addr_i == 12'h198) uart_spare_cnt_line_err_hi_d = uart_spare_cnt_line_err_hi_w;
      if (reg_addr_i == 12'h1B8) uart_host_cnt_line_err_hi_d = uart_host_cnt_line_err_hi_w;
      if (reg_addr_i == 12'h30A) enc_position_hi_d = enc_position_hi_w;
      if (reg_addr_i == 12'h30E) enc_index_position_hi_d = enc_index_position_hi_w;
    end
    sys_irq_status_d = (sys_irq_status_d | sys_irq_status_set) & 16'h01FF;
    sys_wdog_status_d = (sys_wdog_status_d | sys_wdog_status_set) & 16'h0001;
    if (reg_re_i) begin
      case (reg_addr_i)  // distinct constant addresses
        12'h000: rdata_d = 16'h4E53;
        12'h001: rdata_d = 16'h0100;
        12'h002: rdata_d = sys_scratch_q;
        12'h003: rdata_d = sys_time_lo_w;
        12'h004: rdata_d = sys_time_hi_q;
        12'h005: rdata_d = sys_irq_status_q;
        12'h006: rdata_d = sys_irq_enable_q;
        12'h007: rdata_d = sys_irq_raw_hw;
        12'h008: rdata_d = sys_wdog_timeout_q;
        12'h00A: rdata_d = sys_wdog_status_q;
        12'h100: rdata_d = uart_fog_ctrl_q;
        12'h120: rdata_d = uart_incl_ctrl_q;
        12'h140: rdata_d = uart_compass_ctrl_q;
        12'h160: rdata_d = uart_gps_ctrl_q;
        12'h180: rdata_d = uart_spare_ctrl_q;
        12'h1A0: rdata_d = uart_host_ctrl_q;
        12'h101: rdata_d = uart_fog_baud_lo_q;
        12'h102: rdata_d = uart_fog_baud_hi_q;
        12'h121: rdata_d = uart_incl_baud_lo_q;
        12'h122: rdata_d = uart_incl_baud_hi_q;
        12'h141: rdata_d = uart_compass_baud_lo_q;
        12'h142: rdata_d = uart_compass_baud_hi_q;
        12'h161: rdata_d = uart_gps_baud_lo_q;
        12'h162: rdata_d = uart_gps_baud_hi_q;
        12'h181: rdata_d = uart_spare_baud_lo_q;
        12'h182: rdata_d = uart_spare_baud_hi_q;
        12'h1A1: rdata_d = uart_host_baud_lo_q;
        12'h1A2: rdata_d = uart_host_baud_hi_q;
        12'h103: rdata_d = uart_fog_sync_lo_q;
        12'h104: rdata_d = uart_fog_sync_hi_q;
        12'h123: rdata_d = uart_incl_sync_lo_q;
        12'h124: rdata_d = uart_incl_sync_hi_q;
        12'h143: rdata_d = uart_compass_sync_lo_q;
        12'h144: rdata_d = uart_compass_sync_hi_q;
        12'h163: rdata_d = uart_gps_sync_lo_q;
        12'h164: rdata_d = uart_gps_sync_hi_q;
        12'h183: rdata_d = uart_spare_sync_lo_q;
        12'h184: rdata_d = uart_spare_sync_hi_q;
        12'h1A3: rdata_d = uart_host_sync_lo_q;
        12'h1A4: rdata_d = uart_host_sync_hi_q;
        12'h105: rdata_d = uart_fog_frame_cfg_q;
        12'h125: rdata_d = uart_incl_frame_cfg_q;
        12'h145: rdata_d = uart_compass_frame_cfg_q;
        12'h165: rdata_d = uart_gps_frame_cfg_q;
        12'h185: rdata_d = uart_spare_frame_cfg_q;
        12'h1A5: rdata_d = uart_host_frame_cfg_q;
        12'h106: rdata_d = uart_fog_checksum_from_q;
        12'h126: rdata_d = uart_incl_checksum_from_q;
        12'h146: rdata_d = uart_compass_checksum_from_q;
        12'h166: rdata_d = uart_gps_checksum_from_q;
        12'h186: rdata_d = uart_spare_checksum_from_q;
        12'h1A6: rdata_d = uart_host_checksum_from_q;
        12'h107: rdata_d = uart_fog_status_hw;
        12'h127: rdata_d = uart_incl_status_hw;
        12'h147: rdata_d = uart_compass_status_hw;
        12'h167: rdata_d = uart_gps_status_hw;
        12'h187: rdata_d = uart_spare_status_hw;
        12'h1A7: rdata_d = uart_host_status_hw;
        12'h109: rdata_d = uart_fog_rx_data_hw;
        12'h129: rdata_d = uart_incl_rx_data_hw;
        12'h149: rdata_d = uart_compass_rx_data_hw;
        12'h169: rdata_d = uart_gps_rx_data_hw;
        12'h189: rdata_d = uart_spare_rx_data_hw;
        12'h1A9: rdata_d = uart_host_rx_data_hw;
        12'h10A: rdata_d = uart_fog_byte_time_lo_w;
        12'h10B: rdata_d = uart_fog_byte_time_hi_q;
        12'h12A: rdata_d = uart_incl_byte_time_lo_w;
        12'h12B: rdata_d = uart_incl_byte_time_hi_q;
        12'h14A: rdata_d = uart_compass_byte_time_lo_w;
        12'h14B: rdata_d = uart_compass_byte_time_hi_q;
        12'h16A: rdata_d = uart_gps_byte_time_lo_w;
        12'h16B: rdata_d = uart_gps_byte_time_hi_q;
        12'h18A: rdata_d = uart_spare_byte_time_lo_w;
        12'h18B: rdata_d = uart_spare_byte_time_hi_q;
        12'h1AA: rdata_d = uart_host_byte_time_lo_w;
        12'h1AB: rdata_d = uart_host_byte_time_hi_q;
        12'h10C: rdata_d = uart_fog_frame_data_hw;
        12'h12C: rdata_d = uart_incl_frame_data_hw;
        12'h14C: rdata_d = uart_compass_frame_data_hw;
        12'h16C: rdata_d = uart_gps_frame_data_hw;
        12'h18C: rdata_d = uart_spare_frame_data_hw;
        12'h1AC: rdata_d = uart_host_frame_data_hw;
        12'h10D: rdata_d = uart_fog_frame_time_lo_w;
        12'h10E: rdata_d = uart_fog_frame_time_hi_q;
        12'h12D: rdata_d = uart_incl_frame_time_lo_w;
        12'h12E: rdata_d = uart_incl_frame_time_hi_q;
        12'h14D: rdata_d = uart_compass_frame_time_lo_w;
        12'h14E: rdata_d = uart_compass_frame_time_hi_q;
        12'h16D: rdata_d = uart_gps_frame_time_lo_w;
        12'h16E: rdata_d = uart_gps_frame_time_hi_q;
        12'h18D: rdata_d = uart_spare_frame_time_lo_w;
        12'h18E: rdata_d = uart_spare_frame_time_hi_q;
        12'h1AD: rdata_d = uart_host_frame_time_lo_w;
        12'h1AE: rdata_d = uart_host_frame_time_hi_q;
        12'h10F: rdata_d = uart_fog_overrun_count_hw;
        12'h12F: rdata_d = uart_incl_overrun_count_hw;
        12'h14F: rdata_d = uart_compass_overrun_count_hw;
        12'h16F: rdata_d = uart_gps_overrun_count_hw;
        12'h18F: rdata_d = uart_spare_overrun_count_hw;
        12'h1AF: rdata_d = uart_host_overrun_count_hw;
        12'h110: rdata_d = uart_fog_cnt_good_lo_w;
        12'h111: rdata_d = uart_fog_cnt_good_hi_q;
        12'h130: rdata_d = uart_incl_cnt_good_lo_w;
        12'h131: rdata_d = uart_incl_cnt_good_hi_q;
        12'h150: rdata_d = uart_compass_cnt_good_lo_w;
        12'h151: rdata_d = uart_compass_cnt_good_hi_q;
        12'h170: rdata_d = uart_gps_cnt_good_lo_w;
        12'h171: rdata_d = uart_gps_cnt_good_hi_q;
        12'h190: rdata_d = uart_spare_cnt_good_lo_w;
        12'h191: rdata_d = uart_spare_cnt_good_hi_q;
        12'h1B0: rdata_d = uart_host_cnt_good_lo_w;
        12'h1B1: rdata_d = uart_host_cnt_good_hi_q;
        12'h112: rdata_d = uart_fog_cnt_checksum_lo_w;
        12'h113: rdata_d = uart_fog_cnt_checksum_hi_q;
        12'h132: rdata_d = uart_incl_cnt_checksum_lo_w;
        12'h133: rdata_d = uart_incl_cnt_checksum_hi_q;
        12'h152: rdata_d = uart_compass_cnt_checksum_lo_w;
        12'h153: rdata_d = uart_compass_cnt_checksum_hi_q;
        12'h172: rdata_d = uart_gps_cnt_checksum_lo_w;
        12'h173: rdata_d = uart_gps_cnt_checksum_hi_q;
        12'h192: rdata_d = uart_spare_cnt_checksum_lo_w;
        12'h193: rdata_d = uart_spare_cnt_checksum_hi_q;
        12'h1B2: rdata_d = uart_host_cnt_checksum_lo_w;
        12'h1B3: rdata_d = uart_host_cnt_checksum_hi_q;
        12'h114: rdata_d = uart_fog_cnt_skipped_lo_w;
        12'h115: rdata_d = uart_fog_cnt_skipped_hi_q;
        12'h134: rdata_d = uart_incl_cnt_skipped_lo_w;
        12'h135: rdata_d = uart_incl_cnt_skipped_hi_q;
        12'h154: rdata_d = uart_compass_cnt_skipped_lo_w;
        12'h155: rdata_d = uart_compass_cnt_skipped_hi_q;
        12'h174: rdata_d = uart_gps_cnt_skipped_lo_w;
        12'h175: rdata_d = uart_gps_cnt_skipped_hi_q;
        12'h194: rdata_d = uart_spare_cnt_skipped_lo_w;
        12'h195: rdata_d = uart_spare_cnt_skipped_hi_q;
        12'h1B4: rdata_d = uart_host_cnt_skipped_lo_w;
        12'h1B5: rdata_d = uart_host_cnt_skipped_hi_q;
        12'h116: rdata_d = uart_fog_cnt_overrun_lo_w;
        12'h117: rdata_d = uart_fog_cnt_overrun_hi_q;
        12'h136: rdata_d = uart_incl_cnt_overrun_lo_w;
        12'h137: rdata_d = uart_incl_cnt_overrun_hi_q;
        12'h156: rdata_d = uart_compass_cnt_overrun_lo_w;
        12'h157: rdata_d = uart_compass_cnt_overrun_hi_q;
        12'h176: rdata_d = uart_gps_cnt_overrun_lo_w;
        12'h177: rdata_d = uart_gps_cnt_overrun_hi_q;
        12'h196: rdata_d = uart_spare_cnt_overrun_lo_w;
        12'h197: rdata_d = uart_spare_cnt_overrun_hi_q;
        12'h1B6: rdata_d = uart_host_cnt_overrun_lo_w;
        12'h1B7: rdata_d = uart_host_cnt_overrun_hi_q;
        12'h118: rdata_d = uart_fog_cnt_line_err_lo_w;
        12'h119: rdata_d = uart_fog_cnt_line_err_hi_q;
        12'h138: rdata_d = uart_incl_cnt_line_err_lo_w;
        12'h139: rdata_d = uart_incl_cnt_line_err_hi_q;
        12'h158: rdata_d = uart_compass_cnt_line_err_lo_w;
        12'h159: rdata_d = uart_compass_cnt_line_err_hi_q;
        12'h178: rdata_d = uart_gps_cnt_line_err_lo_w;
        12'h179: rdata_d = uart_gps_cnt_line_err_hi_q;
        12'h198: rdata_d = uart_spare_cnt_line_err_lo_w;
        12'h199: rdata_d = uart_spare_cnt_line_err_hi_q;
        12'h1B8: rdata_d = uart_host_cnt_line_err_lo_w;
        12'h1B9: rdata_d = uart_host_cnt_line_err_hi_q;
        12'h11A: rdata_d = uart_fog_frame_fifo_count_hw;
        12'h13A: rdata_d = uart_incl_frame_fifo_count_hw;
        12'h15A: rdata_d = uart_compass_frame_fifo_count_hw;
        12'h17A: rdata_d = uart_gps_frame_fifo_count_hw;
        12'h19A: rdata_d = uart_spare_frame_fifo_count_hw;
        12'h1BA: rdata_d = uart_host_frame_fifo_count_hw;
        12'h11B: rdata_d = uart_fog_frame_drop_count_hw;
        12'h13B: rdata_d = uart_incl_frame_drop_count_hw;
        12'h15B: rdata_d = uart_compass_frame_drop_count_hw;
        12'h17B: rdata_d = uart_gps_frame_drop_count_hw;
        12'h19B: rdata_d = uart_spare_frame_drop_count_hw;
        12'h1BB: rdata_d = uart_host_frame_drop_count_hw;
        12'h200: rdata_d = tx_ctrl_q;
        12'h201: rdata_d = tx_baud_lo_q;
        12'h202: rdata_d = tx_baud_hi_q;
        12'h204: rdata_d = tx_status_hw;
        12'h300: rdata_d = enc_ctrl_q;
        12'h302: rdata_d = enc_adc_period_q;
        12'h303: rdata_d = enc_sin_offset_q;
        12'h304: rdata_d = enc_cos_offset_q;
        12'h305: rdata_d = enc_sin_gain_q;
        12'h306: rdata_d = enc_cos_gain_q;
        12'h307: rdata_d = enc_quad_q;
        12'h308: rdata_d = enc_amp_min_q;
        12'h309: rdata_d = enc_amp_max_q;
        12'h30A: rdata_d = enc_position_lo_w;
        12'h30B: rdata_d = enc_position_hi_q;
        12'h30C: rdata_d = enc_phase_hw;
        12'h30D: rdata_d = enc_magnitude_hw;
        12'h30E: rdata_d = enc_index_position_lo_w;
        12'h30F: rdata_d = enc_index_position_hi_q;
        12'h310: rdata_d = enc_status_hw;
        12'h311: rdata_d = enc_stat_sin_min_hw;
        12'h312: rdata_d = enc_stat_sin_max_hw;
        12'h313: rdata_d = enc_stat_cos_min_hw;
        12'h314: rdata_d = enc_stat_cos_max_hw;
        12'h315: rdata_d = enc_stat_sum_min_hw;
        12'h316: rdata_d = enc_stat_sum_max_hw;
        12'h317: rdata_d = enc_stat_diff_min_hw;
        12'h318: rdata_d = enc_stat_diff_max_hw;
        12'h380: rdata_d = pwm_ctrl_q;
        12'h382: rdata_d = pwm_top_q;
        12'h383: rdata_d = pwm_deadtime_q;
        12'h384: rdata_d = pwm_duty_q;
        12'h385: rdata_d = pwm_watchdog_q;
        12'h386: rdata_d = pwm_status_hw;
        12'h387: rdata_d = pwm_period_count_hw;
        default: rdata_d = 16'h0;
      endcase
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      sys_scratch_q <= 16'h0000;
      sys_time_hi_q <= 16'h0;
      sys_irq_status_q <= 16'h0;
      sys_irq_enable_q <= 16'h0000;
      sys_wdog_timeout_q <= 16'h0000;
      sys_wdog_kick_wdata_q <= 16'h0;
      sys_wdog_kick_we_q <= 1'b0;
      sys_wdog_status_q <= 16'h0;
      uart_fog_ctrl_q <= 16'h0000;
      uart_incl_ctrl_q <= 16'h0000;
      uart_compass_ctrl_q <= 16'h0000;
      uart_gps_ctrl_q <= 16'h0000;
      uart_spare_ctrl_q <= 16'h0000;
      uart_host_ctrl_q <= 16'h0000;
      uart_fog_baud_lo_q <= 16'h0000;
      uart_fog_baud_hi_q <= 16'h0000;
      uart_incl_baud_lo_q <= 16'h0000;
      uart_incl_baud_hi_q <= 16'h0000;
      uart_compass_baud_lo_q <= 16'h0000;
      uart_compass_baud_hi_q <= 16'h0000;
      uart_gps_baud_lo_q <= 16'h0000;
      uart_gps_baud_hi_q <= 16'h0000;
      uart_spare_baud_lo_q <= 16'h0000;
      uart_spare_baud_hi_q <= 16'h0000;
      uart_host_baud_lo_q <= 16'h0000;
      uart_host_baud_hi_q <= 16'h0000;
      uart_fog_sync_lo_q <= 16'h0000;
      uart_fog_sync_hi_q <= 16'h0000;
      uart_incl_sync_lo_q <= 16'h0000;
      uart_incl_sync_hi_q <= 16'h0000;
      uart_compass_sync_lo_q <= 16'h0000;
      uart_compass_sync_hi_q <= 16'h0000;
      uart_gps_sync_lo_q <= 16'h0000;
      uart_gps_sync_hi_q <= 16'h0000;
      uart_spare_sync_lo_q <= 16'h0000;
      uart_spare_sync_hi_q <= 16'h0000;
      uart_host_sync_lo_q <= 16'h0000;
      uart_host_sync_hi_q <= 16'h0000;
      uart_fog_frame_cfg_q <= 16'h0000;
      uart_incl_frame_cfg_q <= 16'h0000;
      uart_compass_frame_cfg_q <= 16'h0000;
      uart_gps_frame_cfg_q <= 16'h0000;
      uart_spare_frame_cfg_q <= 16'h0000;
      uart_host_frame_cfg_q <= 16'h0000;
      uart_fog_checksum_from_q <= 16'h0000;
      uart_incl_checksum_from_q <= 16'h0000;
      uart_compass_checksum_from_q <= 16'h0000;
      uart_gps_checksum_from_q <= 16'h0000;
      uart_spare_checksum_from_q <= 16'h0000;
      uart_host_checksum_from_q <= 16'h0000;
      uart_fog_cmd_pulse_q <= 16'h0;
      uart_incl_cmd_pulse_q <= 16'h0;
      uart_compass_cmd_pulse_q <= 16'h0;
      uart_gps_cmd_pulse_q <= 16'h0;
      uart_spare_cmd_pulse_q <= 16'h0;
      uart_host_cmd_pulse_q <= 16'h0;
      uart_fog_byte_time_hi_q <= 16'h0;
      uart_incl_byte_time_hi_q <= 16'h0;
      uart_compass_byte_time_hi_q <= 16'h0;
      uart_gps_byte_time_hi_q <= 16'h0;
      uart_spare_byte_time_hi_q <= 16'h0;
      uart_host_byte_time_hi_q <= 16'h0;
      uart_fog_frame_time_hi_q <= 16'h0;
      uart_incl_frame_time_hi_q <= 16'h0;
      uart_compass_frame_time_hi_q <= 16'h0;
      uart_gps_frame_time_hi_q <= 16'h0;
      uart_spare_frame_time_hi_q <= 16'h0;
      uart_host_frame_time_hi_q <= 16'h0;
      uart_fog_cnt_good_hi_q <= 16'h0;
      uart_incl_cnt_good_hi_q <= 16'h0;
      uart_compass_cnt_good_hi_q <= 16'h0;
      uart_gps_cnt_good_hi_q <= 16'h0;
      uart_spare_cnt_good_hi_q <= 16'h0;
      uart_host_cnt_good_hi_q <= 16'h0;
      uart_fog_cnt_checksum_hi_q <= 16'h0;
      uart_incl_cnt_checksum_hi_q <= 16'h0;
      uart_compass_cnt_checksum_hi_q <= 16'h0;
      uart_gps_cnt_checksum_hi_q <= 16'h0;
      uart_spare_cnt_checksum_hi_q <= 16'h0;
      uart_host_cnt_checksum_hi_q <= 16'h0;
      uart_fog_cnt_skipped_hi_q <= 16'h0;
      uart_incl_cnt_skipped_hi_q <= 16'h0;
      uart_compass_cnt_skipped_hi_q <= 16'h0;
      uart_gps_cnt_skipped_hi_q <= 16'h0;
      uart_spare_cnt_skipped_hi_q <= 16'h0;
      uart_host_cnt_skipped_hi_q <= 16'h0;
      uart_fog_cnt_overrun_hi_q <= 16'h0;
      uart_incl_cnt_overrun_hi_q <= 16'h0;
      uart_compass_cnt_overrun_hi_q <= 16'h0;
      uart_gps_cnt_overrun_hi_q <= 16'h0;
      uart_spare_cnt_overrun_hi_q <= 16'h0;
      uart_host_cnt_overrun_hi_q <= 16'h0;
      uart_fog_cnt_line_err_hi_q <= 16'h0;
      uart_incl_cnt_line_err_hi_q <= 16'h0;
      uart_compass_cnt_line_err_hi_q <= 16'h0;
      uart_gps_cnt_line_err_hi_q <= 16'h0;
      uart_spare_cnt_line_err_hi_q <= 16'h0;
      uart_host_cnt_line_err_hi_q <= 16'h0;
      tx_ctrl_q <= 16'h0000;
      tx_baud_lo_q <= 16'h0000;
      tx_baud_hi_q <= 16'h0000;
      tx_data_wdata_q <= 16'h0;
      tx_data_we_q <= 1'b0;
      tx_cmd_pulse_q <= 16'h0;
      enc_ctrl_q <= 16'h0000;
      enc_cmd_pulse_q <= 16'h0;
      enc_adc_period_q <= 16'h1388;
      enc_sin_offset_q <= 16'h0000;
      enc_cos_offset_q <= 16'h0000;
      enc_sin_gain_q <= 16'h4000;
      enc_cos_gain_q <= 16'h4000;
      enc_quad_q <= 16'h0000;
      enc_amp_min_q <= 16'h0000;
      enc_amp_max_q <= 16'h0000;
      enc_position_hi_q <= 16'h0;
      enc_index_position_hi_q <= 16'h0;
      pwm_ctrl_q <= 16'h0000;
      pwm_cmd_pulse_q <= 16'h0;
      pwm_top_q <= 16'h09C4;
      pwm_deadtime_q <= 16'h0032;
      pwm_duty_q <= 16'h0000;
      pwm_duty_we_q <= 1'b0;
      pwm_watchdog_q <= 16'h0000;
      rdata_q <= 16'h0;
    end else begin
      sys_scratch_q <= sys_scratch_d;
      sys_time_hi_q <= sys_time_hi_d;
      sys_irq_status_q <= sys_irq_status_d;
      sys_irq_enable_q <= sys_irq_enable_d;
      sys_wdog_timeout_q <= sys_wdog_timeout_d;
      sys_wdog_kick_wdata_q <= sys_wdog_kick_wdata_d;
      sys_wdog_kick_we_q <= sys_wdog_kick_we_d;
      sys_wdog_status_q <= sys_wdog_status_d;
      uart_fog_ctrl_q <= uart_fog_ctrl_d;
      uart_incl_ctrl_q <= uart_incl_ctrl_d;
      uart_compass_ctrl_q <= uart_compass_ctrl_d;
      uart_gps_ctrl_q <= uart_gps_ctrl_d;
      uart_spare_ctrl_q <= uart_spare_ctrl_d;
      uart_host_ctrl_q <= uart_host_ctrl_d;
      uart_fog_baud_lo_q <= uart_fog_baud_lo_d;
      uart_fog_baud_hi_q <= uart_fog_baud_hi_d;
      uart_incl_baud_lo_q <= uart_incl_baud_lo_d;
      uart_incl_baud_hi_q <= uart_incl_baud_hi_d;
      uart_compass_baud_lo_q <= uart_compass_baud_lo_d;
      uart_compass_baud_hi_q <= uart_compass_baud_hi_d;
      uart_gps_baud_lo_q <= uart_gps_baud_lo_d;
      uart_gps_baud_hi_q <= uart_gps_baud_hi_d;
      uart_spare_baud_lo_q <= uart_spare_baud_lo_d;
      uart_spare_baud_hi_q <= uart_spare_baud_hi_d;
      uart_host_baud_lo_q <= uart_host_baud_lo_d;
      uart_host_baud_hi_q <= uart_host_baud_hi_d;
      uart_fog_sync_lo_q <= uart_fog_sync_lo_d;
      uart_fog_sync_hi_q <= uart_fog_sync_hi_d;
      uart_incl_sync_lo_q <= uart_incl_sync_lo_d;
      uart_incl_sync_hi_q <= uart_incl_sync_hi_d;
      uart_compass_sync_lo_q <= uart_compass_sync_lo_d;
      uart_compass_sync_hi_q <= uart_compass_sync_hi_d;
      uart_gps_sync_lo_q <= uart_gps_sync_lo_d;
      uart_gps_sync_hi_q <= uart_gps_sync_hi_d;
      uart_spare_sync_lo_q <= uart_spare_sync_lo_d;
      uart_spare_sync_hi_q <= uart_spare_sync_hi_d;
      uart_host_sync_lo_q <= uart_host_sync_lo_d;
      uart_host_sync_hi_q <= uart_host_sync_hi_d;
      uart_fog_frame_cfg_q <= uart_fog_frame_cfg_d;
      uart_incl_frame_cfg_q <= uart_incl_frame_cfg_d;
      uart_compass_frame_cfg_q <= uart_compass_frame_cfg_d;
      uart_gps_frame_cfg_q <= uart_gps_frame_cfg_d;
      uart_spare_frame_cfg_q <= uart_spare_frame_cfg_d;
      uart_host_frame_cfg_q <= uart_host_frame_cfg_d;
      uart_fog_checksum_from_q <= uart_fog_checksum_from_d;
      uart_incl_checksum_from_q <= uart_incl_checksum_from_d;
      uart_compass_checksum_from_q <= uart_compass_checksum_from_d;
      uart_gps_checksum_from_q <= uart_gps_checksum_from_d;
      uart_spare_checksum_from_q <= uart_spare_checksum_from_d;
      uart_host_checksum_from_q <= uart_host_checksum_from_d;
      uart_fog_cmd_pulse_q <= uart_fog_cmd_pulse_d;
      uart_incl_cmd_pulse_q <= uart_incl_cmd_pulse_d;
      uart_compass_cmd_pulse_q <= uart_compass_cmd_pulse_d;
      uart_gps_cmd_pulse_q <= uart_gps_cmd_pulse_d;
      uart_spare_cmd_pulse_q <= uart_spare_cmd_pulse_d;
      uart_host_cmd_pulse_q <= uart_host_cmd_pulse_d;
      uart_fog_byte_time_hi_q <= uart_fog_byte_time_hi_d;
      uart_incl_byte_time_hi_q <= uart_incl_byte_time_hi_d;
      uart_compass_byte_time_hi_q <= uart_compass_byte_time_hi_d;
      uart_gps_byte_time_hi_q <= uart_gps_byte_time_hi_d;
      uart_spare_byte_time_hi_q <= uart_spare_byte_time_hi_d;
      uart_host_byte_time_hi_q <= uart_host_byte_time_hi_d;
      uart_fog_frame_time_hi_q <= uart_fog_frame_time_hi_d;
      uart_incl_frame_time_hi_q <= uart_incl_frame_time_hi_d;
      uart_compass_frame_time_hi_q <= uart_compass_frame_time_hi_d;
      uart_gps_frame_time_hi_q <= uart_gps_frame_time_hi_d;
      uart_spare_frame_time_hi_q <= uart_spare_frame_time_hi_d;
      uart_host_frame_time_hi_q <= uart_host_frame_time_hi_d;
      uart_fog_cnt_good_hi_q <= uart_fog_cnt_good_hi_d;
      uart_incl_cnt_good_hi_q <= uart_incl_cnt_good_hi_d;
      uart_compass_cnt_good_hi_q <= uart_compass_cnt_good_hi_d;
      uart_gps_cnt_good_hi_q <= uart_gps_cnt_good_hi_d;
      uart_spare_cnt_good_hi_q <= uart_spare_cnt_good_hi_d;
      uart_host_cnt_good_hi_q <= uart_host_cnt_good_hi_d;
      uart_fog_cnt_checksum_hi_q <= uart_fog_cnt_checksum_hi_d;
      uart_incl_cnt_checksum_hi_q <= uart_incl_cnt_checksum_hi_d;
      uart_compass_cnt_checksum_hi_q <= uart_compass_cnt_checksum_hi_d;
      uart_gps_cnt_checksum_hi_q <= uart_gps_cnt_checksum_hi_d;
      uart_spare_cnt_checksum_hi_q <= uart_spare_cnt_checksum_hi_d;
      uart_host_cnt_checksum_hi_q <= uart_host_cnt_checksum_hi_d;
      uart_fog_cnt_skipped_hi_q <= uart_fog_cnt_skipped_hi_d;
      uart_incl_cnt_skipped_hi_q <= uart_incl_cnt_skipped_hi_d;
      uart_compass_cnt_skipped_hi_q <= uart_compass_cnt_skipped_hi_d;
      uart_gps_cnt_skipped_hi_q <= uart_gps_cnt_skipped_hi_d;
      uart_spare_cnt_skipped_hi_q <= uart_spare_cnt_skipped_hi_d;
      uart_host_cnt_skipped_hi_q <= uart_host_cnt_skipped_hi_d;
      uart_fog_cnt_overrun_hi_q <= uart_fog_cnt_overrun_hi_d;
      uart_incl_cnt_overrun_hi_q <= uart_incl_cnt_overrun_hi_d;
      uart_compass_cnt_overrun_hi_q <= uart_compass_cnt_overrun_hi_d;
      uart_gps_cnt_overrun_hi_q <= uart_gps_cnt_overrun_hi_d;
      uart_spare_cnt_overrun_hi_q <= uart_spare_cnt_overrun_hi_d;
      uart_host_cnt_overrun_hi_q <= uart_host_cnt_overrun_hi_d;
      uart_fog_cnt_line_err_hi_q <= uart_fog_cnt_line_err_hi_d;
      uart_incl_cnt_line_err_hi_q <= uart_incl_cnt_line_err_hi_d;
      uart_compass_cnt_line_err_hi_q <= uart_compass_cnt_line_err_hi_d;
      uart_gps_cnt_line_err_hi_q <= uart_gps_cnt_line_err_hi_d;
      uart_spare_cnt_line_err_hi_q <= uart_spare_cnt_line_err_hi_d;
      uart_host_cnt_line_err_hi_q <= uart_host_cnt_line_err_hi_d;
      tx_ctrl_q <= tx_ctrl_d;
      tx_baud_lo_q <= tx_baud_lo_d;
      tx_baud_hi_q <= tx_baud_hi_d;
      tx_data_wdata_q <= tx_data_wdata_d;
      tx_data_we_q <= tx_data_we_d;
      tx_cmd_pulse_q <= tx_cmd_pulse_d;
      enc_ctrl_q <= enc_ctrl_d;
      enc_cmd_pulse_q <= enc_cmd_pulse_d;
      enc_adc_period_q <= enc_adc_period_d;
      enc_sin_offset_q <= enc_sin_offset_d;
      enc_cos_offset_q <= enc_cos_offset_d;
      enc_sin_gain_q <= enc_sin_gain_d;
      enc_cos_gain_q <= enc_cos_gain_d;
      enc_quad_q <= enc_quad_d;
      enc_amp_min_q <= enc_amp_min_d;
      enc_amp_max_q <= enc_amp_max_d;
      enc_position_hi_q <= enc_position_hi_d;
      enc_index_position_hi_q <= enc_index_position_hi_d;
      pwm_ctrl_q <= pwm_ctrl_d;
      pwm_cmd_pulse_q <= pwm_cmd_pulse_d;
      pwm_top_q <= pwm_top_d;
      pwm_deadtime_q <= pwm_deadtime_d;
      pwm_duty_q <= pwm_duty_d;
      pwm_duty_we_q <= pwm_duty_we_d;
      pwm_watchdog_q <= pwm_watchdog_d;
      rdata_q <= rdata_d;
    end
  end

  assign sys_scratch_q_o = sys_scratch_q;
  assign {sys_time_hi_w, sys_time_lo_w} = sys_time_hw;
  assign sys_irq_status_q_o = sys_irq_status_q;
  assign sys_irq_enable_q_o = sys_irq_enable_q;
  assign sys_wdog_timeout_q_o = sys_wdog_timeout_q;
  assign sys_wdog_kick_wdata_o = sys_wdog_kick_wdata_q;
  assign sys_wdog_kick_we_o = sys_wdog_kick_we_q;
  assign sys_wdog_status_q_o = sys_wdog_status_q;
  assign uart_ctrl_parity_q_o = {uart_host_ctrl_q[1:0], uart_spare_ctrl_q[1:0], uart_gps_ctrl_q[1:0], uart_compass_ctrl_q[1:0], uart_incl_ctrl_q[1:0], uart_fog_ctrl_q[1:0]};
  assign uart_ctrl_stop2_q_o = {uart_host_ctrl_q[2], uart_spare_ctrl_q[2], uart_gps_ctrl_q[2], uart_compass_ctrl_q[2], uart_incl_ctrl_q[2], uart_fog_ctrl_q[2]};
  assign uart_ctrl_frame_en_q_o = {uart_host_ctrl_q[3], uart_spare_ctrl_q[3], uart_gps_ctrl_q[3], uart_compass_ctrl_q[3], uart_incl_ctrl_q[3], uart_fog_ctrl_q[3]};
  assign uart_baud_q_o = {{uart_host_baud_hi_q[7:0], uart_host_baud_lo_q}, {uart_spare_baud_hi_q[7:0], uart_spare_baud_lo_q}, {uart_gps_baud_hi_q[7:0], uart_gps_baud_lo_q}, {uart_compass_baud_hi_q[7:0], uart_compass_baud_lo_q}, {uart_incl_baud_hi_q[7:0], uart_incl_baud_lo_q}, {uart_fog_baud_hi_q[7:0], uart_fog_baud_lo_q}};
  assign uart_sync_q_o = {{uart_host_sync_hi_q, uart_host_sync_lo_q}, {uart_spare_sync_hi_q, uart_spare_sync_lo_q}, {uart_gps_sync_hi_q, uart_gps_sync_lo_q}, {uart_compass_sync_hi_q, uart_compass_sync_lo_q}, {uart_incl_sync_hi_q, uart_incl_sync_lo_q}, {uart_fog_sync_hi_q, uart_fog_sync_lo_q}};
  assign uart_frame_cfg_sync_len_q_o = {uart_host_frame_cfg_q[2:0], uart_spare_frame_cfg_q[2:0], uart_gps_frame_cfg_q[2:0], uart_compass_frame_cfg_q[2:0], uart_incl_frame_cfg_q[2:0], uart_fog_frame_cfg_q[2:0]};
  assign uart_frame_cfg_frame_len_q_o = {uart_host_frame_cfg_q[9:3], uart_spare_frame_cfg_q[9:3], uart_gps_frame_cfg_q[9:3], uart_compass_frame_cfg_q[9:3], uart_incl_frame_cfg_q[9:3], uart_fog_frame_cfg_q[9:3]};
  assign uart_frame_cfg_checksum_q_o = {uart_host_frame_cfg_q[12:10], uart_spare_frame_cfg_q[12:10], uart_gps_frame_cfg_q[12:10], uart_compass_frame_cfg_q[12:10], uart_incl_frame_cfg_q[12:10], uart_fog_frame_cfg_q[12:10]};
  assign uart_checksum_from_q_o = {uart_host_checksum_from_q[5:0], uart_spare_checksum_from_q[5:0], uart_gps_checksum_from_q[5:0], uart_compass_checksum_from_q[5:0], uart_incl_checksum_from_q[5:0], uart_fog_checksum_from_q[5:0]};
  assign uart_cmd_clear_overrun_pulse_o = {uart_host_cmd_pulse_q[0], uart_spare_cmd_pulse_q[0], uart_gps_cmd_pulse_q[0], uart_compass_cmd_pulse_q[0], uart_incl_cmd_pulse_q[0], uart_fog_cmd_pulse_q[0]};
  assign uart_cmd_clear_frame_overflow_pulse_o = {uart_host_cmd_pulse_q[1], uart_spare_cmd_pulse_q[1], uart_gps_cmd_pulse_q[1], uart_compass_cmd_pulse_q[1], uart_incl_cmd_pulse_q[1], uart_fog_cmd_pulse_q[1]};
  assign uart_fog_rx_data_re = reg_re_i && reg_addr_i == 12'h109;
  assign uart_incl_rx_data_re = reg_re_i && reg_addr_i == 12'h129;
  assign uart_compass_rx_data_re = reg_re_i && reg_addr_i == 12'h149;
  assign uart_gps_rx_data_re = reg_re_i && reg_addr_i == 12'h169;
  assign uart_spare_rx_data_re = reg_re_i && reg_addr_i == 12'h189;
  assign uart_host_rx_data_re = reg_re_i && reg_addr_i == 12'h1A9;
  assign uart_rx_data_re_o = {uart_host_rx_data_re, uart_spare_rx_data_re, uart_gps_rx_data_re, uart_compass_rx_data_re, uart_incl_rx_data_re, uart_fog_rx_data_re};
  assign {uart_fog_byte_time_hi_w, uart_fog_byte_time_lo_w} = uart_fog_byte_time_hw;
  assign {uart_incl_byte_time_hi_w, uart_incl_byte_time_lo_w} = uart_incl_byte_time_hw;
  assign {uart_compass_byte_time_hi_w, uart_compass_byte_time_lo_w} = uart_compass_byte_time_hw;
  assign {uart_gps_byte_time_hi_w, uart_gps_byte_time_lo_w} = uart_gps_byte_time_hw;
  assign {uart_spare_byte_time_hi_w, uart_spare_byte_time_lo_w} = uart_spare_byte_time_hw;
  assign {uart_host_byte_time_hi_w, uart_host_byte_time_lo_w} = uart_host_byte_time_hw;
  assign uart_fog_frame_data_re = reg_re_i && reg_addr_i == 12'h10C;
  assign uart_incl_frame_data_re = reg_re_i && reg_addr_i == 12'h12C;
  assign uart_compass_frame_data_re = reg_re_i && reg_addr_i == 12'h14C;
  assign uart_gps_frame_data_re = reg_re_i && reg_addr_i == 12'h16C;
  assign uart_spare_frame_data_re = reg_re_i && reg_addr_i == 12'h18C;
  assign uart_host_frame_data_re = reg_re_i && reg_addr_i == 12'h1AC;
  assign uart_frame_data_re_o = {uart_host_frame_data_re, uart_spare_frame_data_re, uart_gps_frame_data_re, uart_compass_frame_data_re, uart_incl_frame_data_re, uart_fog_frame_data_re};
  assign {uart_fog_frame_time_hi_w, uart_fog_frame_time_lo_w} = uart_fog_frame_time_hw;
  assign {uart_incl_frame_time_hi_w, uart_incl_frame_time_lo_w} = uart_incl_frame_time_hw;
  assign {uart_compass_frame_time_hi_w, uart_compass_frame_time_lo_w} = uart_compass_frame_time_hw;
  assign {uart_gps_frame_time_hi_w, uart_gps_frame_time_lo_w} = uart_gps_frame_time_hw;
  assign {uart_spare_frame_time_hi_w, uart_spare_frame_time_lo_w} = uart_spare_frame_time_hw;
  assign {uart_host_frame_time_hi_w, uart_host_frame_time_lo_w} = uart_host_frame_time_hw;
  assign {uart_fog_cnt_good_hi_w, uart_fog_cnt_good_lo_w} = uart_fog_cnt_good_hw;
  assign {uart_incl_cnt_good_hi_w, uart_incl_cnt_good_lo_w} = uart_incl_cnt_good_hw;
  assign {uart_compass_cnt_good_hi_w, uart_compass_cnt_good_lo_w} = uart_compass_cnt_good_hw;
  assign {uart_gps_cnt_good_hi_w, uart_gps_cnt_good_lo_w} = uart_gps_cnt_good_hw;
  assign {uart_spare_cnt_good_hi_w, uart_spare_cnt_good_lo_w} = uart_spare_cnt_good_hw;
  assign {uart_host_cnt_good_hi_w, uart_host_cnt_good_lo_w} = uart_host_cnt_good_hw;
  assign {uart_fog_cnt_checksum_hi_w, uart_fog_cnt_checksum_lo_w} = uart_fog_cnt_checksum_hw;
  assign {uart_incl_cnt_checksum_hi_w, uart_incl_cnt_checksum_lo_w} = uart_incl_cnt_checksum_hw;
  assign {uart_compass_cnt_checksum_hi_w, uart_compass_cnt_checksum_lo_w} = uart_compass_cnt_checksum_hw;
  assign {uart_gps_cnt_checksum_hi_w, uart_gps_cnt_checksum_lo_w} = uart_gps_cnt_checksum_hw;
  assign {uart_spare_cnt_checksum_hi_w, uart_spare_cnt_checksum_lo_w} = uart_spare_cnt_checksum_hw;
  assign {uart_host_cnt_checksum_hi_w, uart_host_cnt_checksum_lo_w} = uart_host_cnt_checksum_hw;
  assign {uart_fog_cnt_skipped_hi_w, uart_fog_cnt_skipped_lo_w} = uart_fog_cnt_skipped_hw;
  assign {uart_incl_cnt_skipped_hi_w, uart_incl_cnt_skipped_lo_w} = uart_incl_cnt_skipped_hw;
  assign {uart_compass_cnt_skipped_hi_w, uart_compass_cnt_skipped_lo_w} = uart_compass_cnt_skipped_hw;
  assign {uart_gps_cnt_skipped_hi_w, uart_gps_cnt_skipped_lo_w} = uart_gps_cnt_skipped_hw;
  assign {uart_spare_cnt_skipped_hi_w, uart_spare_cnt_skipped_lo_w} = uart_spare_cnt_skipped_hw;
  assign {uart_host_cnt_skipped_hi_w, uart_host_cnt_skipped_lo_w} = uart_host_cnt_skipped_hw;
  assign {uart_fog_cnt_overrun_hi_w, uart_fog_cnt_overrun_lo_w} = uart_fog_cnt_overrun_hw;
  assign {uart_incl_cnt_overrun_hi_w, uart_incl_cnt_overrun_lo_w} = uart_incl_cnt_overrun_hw;
  assign {uart_compass_cnt_overrun_hi_w, uart_compass_cnt_overrun_lo_w} = uart_compass_cnt_overrun_hw;
  assign {uart_gps_cnt_overrun_hi_w, uart_gps_cnt_overrun_lo_w} = uart_gps_cnt_overrun_hw;
  assign {uart_spare_cnt_overrun_hi_w, uart_spare_cnt_overrun_lo_w} = uart_spare_cnt_overrun_hw;
  assign {uart_host_cnt_overrun_hi_w, uart_host_cnt_overrun_lo_w} = uart_host_cnt_overrun_hw;
  assign {uart_fog_cnt_line_err_hi_w, uart_fog_cnt_line_err_lo_w} = uart_fog_cnt_line_err_hw;
  assign {uart_incl_cnt_line_err_hi_w, uart_incl_cnt_line_err_lo_w} = uart_incl_cnt_line_err_hw;
  assign {uart_compass_cnt_line_err_hi_w, uart_compass_cnt_line_err_lo_w} = uart_compass_cnt_line_err_hw;
  assign {uart_gps_cnt_line_err_hi_w, uart_gps_cnt_line_err_lo_w} = uart_gps_cnt_line_err_hw;
  assign {uart_spare_cnt_line_err_hi_w, uart_spare_cnt_line_err_lo_w} = uart_spare_cnt_line_err_hw;
  assign {uart_host_cnt_line_err_hi_w, uart_host_cnt_line_err_lo_w} = uart_host_cnt_line_err_hw;
  assign tx_ctrl_parity_q_o = tx_ctrl_q[1:0];
  assign tx_ctrl_stop2_q_o = tx_ctrl_q[2];
  assign tx_baud_q_o = {tx_baud_hi_q[7:0], tx_baud_lo_q};
  assign tx_data_wdata_o = tx_data_wdata_q[7:0];
  assign tx_data_we_o = tx_data_we_q;
  assign tx_cmd_clear_dropped_pulse_o = tx_cmd_pulse_q[0];
  assign enc_ctrl_adc_en_q_o = enc_ctrl_q[0];
  assign enc_cmd_clear_pulse_o = enc_cmd_pulse_q[0];
  assign enc_cmd_stat_clear_pulse_o = enc_cmd_pulse_q[1];
  assign enc_cmd_fault_clear_pulse_o = enc_cmd_pulse_q[2];
  assign enc_adc_period_q_o = enc_adc_period_q;
  assign enc_sin_offset_q_o = enc_sin_offset_q;
  assign enc_cos_offset_q_o = enc_cos_offset_q;
  assign enc_sin_gain_q_o = enc_sin_gain_q;
  assign enc_cos_gain_q_o = enc_cos_gain_q;
  assign enc_quad_q_o = enc_quad_q;
  assign enc_amp_min_q_o = enc_amp_min_q;
  assign enc_amp_max_q_o = enc_amp_max_q;
  assign enc_position_re = reg_re_i && reg_addr_i == 12'h30A;
  assign {enc_position_hi_w, enc_position_lo_w} = enc_position_hw;
  assign enc_position_re_o = enc_position_re;
  assign {enc_index_position_hi_w, enc_index_position_lo_w} = enc_index_position_hw;
  assign pwm_ctrl_enable_q_o = pwm_ctrl_q[0];
  assign pwm_cmd_fault_clear_pulse_o = pwm_cmd_pulse_q[0];
  assign pwm_top_q_o = pwm_top_q;
  assign pwm_deadtime_q_o = pwm_deadtime_q[7:0];
  assign pwm_duty_q_o = pwm_duty_q;
  assign pwm_duty_we_o = pwm_duty_we_q;
  assign pwm_watchdog_q_o = pwm_watchdog_q[7:0];
  assign reg_rdata_o = rdata_q;

`ifdef FORMAL
  // Properties (docs/formal.md): proven for all time by formal.regs (Yosys, k-induction; the
  // top is Verilated without them, for the virtual platform's speed). For each w1c register:
  // f_*_q its value in the last clock, f_*_clr the bits written 1 to its address then,
  // f_*_set its set input then (within its mask).
  // NF_SELFCHECK_REGS claims no bit is ever cleared, which must fail.
  logic [15:0] f_sys_irq_status_q, f_sys_irq_status_clr, f_sys_irq_status_set;
  logic [15:0] f_sys_wdog_status_q, f_sys_wdog_status_clr, f_sys_wdog_status_set;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      f_sys_irq_status_q <= 16'h0;
      f_sys_irq_status_clr <= 16'h0;
      f_sys_irq_status_set <= 16'h0;
      f_sys_wdog_status_q <= 16'h0;
      f_sys_wdog_status_clr <= 16'h0;
      f_sys_wdog_status_set <= 16'h0;
    end else begin
      f_sys_irq_status_q <= sys_irq_status_q;
      f_sys_irq_status_clr <= (reg_we_i && reg_addr_i == 12'h005) ? reg_wdata_i : 16'h0;
      f_sys_irq_status_set <= sys_irq_status_set & 16'h01FF;
      f_sys_wdog_status_q <= sys_wdog_status_q;
      f_sys_wdog_status_clr <= (reg_we_i && reg_addr_i == 12'h00A) ? reg_wdata_i : 16'h0;
      f_sys_wdog_status_set <= sys_wdog_status_set & 16'h0001;
    end
  end

  always @(posedge clk_i) begin
    if (rst_ni) begin
      // A pending bit stays until written back with a 1 (a set in that clock wins); a bit
      // rises only with its set input, and always then; bits outside the mask stay 0.
`ifdef NF_SELFCHECK_REGS
      assert ((f_sys_irq_status_q & ~sys_irq_status_q) == 16'h0);
`else
      assert ((f_sys_irq_status_q & ~f_sys_irq_status_clr & ~sys_irq_status_q) == 16'h0);
`endif
      assert ((sys_irq_status_q & ~f_sys_irq_status_q & ~f_sys_irq_status_set) == 16'h0);
      assert ((f_sys_irq_status_set & ~sys_irq_status_q) == 16'h0);
      assert ((sys_irq_status_q & ~16'h01FF) == 16'h0);
`ifdef NF_SELFCHECK_REGS
      assert ((f_sys_wdog_status_q & ~sys_wdog_status_q) == 16'h0);
`else
      assert ((f_sys_wdog_status_q & ~f_sys_wdog_status_clr & ~sys_wdog_status_q) == 16'h0);
`endif
      assert ((sys_wdog_status_q & ~f_sys_wdog_status_q & ~f_sys_wdog_status_set) == 16'h0);
      assert ((f_sys_wdog_status_set & ~sys_wdog_status_q) == 16'h0);
      assert ((sys_wdog_status_q & ~16'h0001) == 16'h0);
    end
  end
`endif

endmodule

`default_nettype wire
