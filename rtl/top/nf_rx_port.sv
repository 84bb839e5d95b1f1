`default_nettype none
// One serial receive port as the register map shows it (block `uart`, one instance per port):
// nf_serial_port (UART, receive FIFO, frame assembler) and nf_frame_fifo, with the register
// fields unpacked and packed here so that nf_top only wires names.
//   - Byte mode (ctrl.frame_en = 0): a read of rx_data pops one byte (rx_data_re_i, in the clock
//     of the bus read, with rx_data_o showing the FIFO's head in that clock); its start-bit time
//     moves to byte_time_o.
//   - Frame mode: good frames go into the frame FIFO; a read of frame_data pops one word.
// The interrupt: irq_event_o is high for one clock when a word became readable (frame mode: a
// kept frame's last word was written; byte mode: rx_data's valid rose); irq_level_o is the
// source now (a word is waiting), for sys.irq_raw. The firmware reads until valid = 0.
module nf_rx_port #(
  parameter int FifoDepth  = 16,
  parameter int FrameDepth = 64
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        rxd_i,
  input  logic [31:0] time_us_i,
  // Configuration registers.
  input  logic [15:0] ctrl_i,
  input  logic [31:0] baud_i,
  input  logic [31:0] sync_i,
  input  logic [15:0] frame_cfg_i,
  input  logic [15:0] checksum_from_i,
  input  logic [15:0] cmd_pulse_i,
  // Read side.
  input  logic        rx_data_re_i,
  input  logic        frame_data_re_i,
  output logic [15:0] status_o,
  output logic [15:0] rx_data_o,
  output logic [31:0] byte_time_o,
  output logic [15:0] frame_data_o,
  output logic [31:0] frame_time_o,
  output logic [15:0] overrun_count_o,
  output logic [31:0] cnt_good_o,
  output logic [31:0] cnt_checksum_o,
  output logic [31:0] cnt_skipped_o,
  output logic [31:0] cnt_overrun_o,
  output logic [31:0] cnt_line_err_o,
  output logic [15:0] frame_fifo_count_o,
  output logic [15:0] frame_drop_count_o,
  // Interrupt source.
  output logic        irq_event_o,
  output logic        irq_level_o
);

  localparam int FifoCountW  = $clog2(FifoDepth) + 1;
  localparam int FrameCountW = $clog2(FrameDepth) + 1;

  // Fields.
  logic [1:0] parity;
  logic       stop2, frame_en, clear_overrun, clear_frame_overflow;
  logic [2:0] sync_len, checksum;
  logic [6:0] frame_len;
  logic [5:0] checksum_from;

  assign parity               = ctrl_i[1:0];
  assign stop2                = ctrl_i[2];
  assign frame_en             = ctrl_i[3];
  assign sync_len             = frame_cfg_i[2:0];
  assign frame_len            = frame_cfg_i[9:3];
  assign checksum             = frame_cfg_i[12:10];
  assign checksum_from        = checksum_from_i[5:0];
  assign clear_overrun        = cmd_pulse_i[0];
  assign clear_frame_overflow = cmd_pulse_i[1];

  logic                  byte_valid, byte_gap;
  logic [7:0]            byte_data;
  logic [3:0]            byte_flags;
  logic [31:0]           byte_time;
  logic                  fr_valid, fr_first, fr_last;
  logic [7:0]            fr_data;
  logic [31:0]           fr_time;
  logic [FifoCountW-1:0] fifo_count;
  logic                  overrun;

  nf_serial_port #(.FifoDepth(FifoDepth)) u_port (
    .clk_i,
    .rst_ni,
    .rxd_i,
    .time_us_i,
    .cfg_baud_inc_i      (baud_i[23:0]),
    .cfg_parity_i        (parity),
    .cfg_stop2_i         (stop2),
    .cfg_frame_en_i      (frame_en),
    .cfg_sync_i          (sync_i),
    .cfg_sync_len_i      (sync_len),
    .cfg_frame_len_i     (frame_len),
    .cfg_checksum_i      (checksum),
    .cfg_checksum_from_i (checksum_from),
    .clear_overrun_i     (clear_overrun),
    .m_byte_valid_o      (byte_valid),
    .m_byte_ready_i      (rx_data_re_i),
    .m_byte_data_o       (byte_data),
    .m_byte_flags_o      (byte_flags),
    .m_byte_gap_o        (byte_gap),
    .m_byte_time_o       (byte_time),
    .m_frame_valid_o     (fr_valid),
    .m_frame_data_o      (fr_data),
    .m_frame_first_o     (fr_first),
    .m_frame_last_o      (fr_last),
    .m_frame_time_o      (fr_time),
    .fifo_count_o        (fifo_count),
    .overrun_o           (overrun),
    .overrun_count_o,
    .cnt_good_o,
    .cnt_checksum_o,
    .cnt_skipped_o,
    .cnt_overrun_o,
    .cnt_line_err_o
  );

  logic [15:0]            frame_word;
  logic [FrameCountW-1:0] frame_count;
  logic                   frame_overflow, frame_done;

  nf_frame_fifo #(.Depth(FrameDepth)) u_frames (
    .clk_i,
    .rst_ni,
    .s_valid_i        (fr_valid),
    .s_data_i         (fr_data),
    .s_first_i        (fr_first),
    .s_last_i         (fr_last),
    .s_time_i         (fr_time),
    .cfg_frame_len_i  (frame_len),
    .rd_i             (frame_data_re_i),
    .clear_overflow_i (clear_frame_overflow),
    .rd_word_o        (frame_word),
    .frame_time_o,
    .count_o          (frame_count),
    .overflow_o       (frame_overflow),
    .drop_count_o     (frame_drop_count_o),
    .frame_done_o     (frame_done)
  );

  // byte_time: the start-bit time of the byte popped last.
  logic [31:0] byte_time_q, byte_time_d;
  logic        byte_valid_q, frame_valid;

  assign byte_time_d = (rx_data_re_i && byte_valid) ? byte_time : byte_time_q;
  assign frame_valid = frame_word[15];

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      byte_time_q  <= '0;
      byte_valid_q <= 1'b0;
    end else begin
      byte_time_q  <= byte_time_d;
      byte_valid_q <= byte_valid;
    end
  end

  assign rx_data_o          = {byte_valid, 2'b00, byte_valid && byte_gap,
                               byte_valid ? {byte_flags, byte_data} : 12'd0};
  assign byte_time_o        = byte_time_q;
  assign frame_data_o       = frame_word;
  assign frame_fifo_count_o = {{(16 - FrameCountW){1'b0}}, frame_count};
  assign status_o           = {4'b0000, frame_overflow, frame_valid, byte_valid, overrun, 2'b00,
                               {{(6 - FifoCountW){1'b0}}, fifo_count}};
  assign irq_event_o        = frame_en ? frame_done : (byte_valid && !byte_valid_q);
  assign irq_level_o        = frame_en ? frame_valid : byte_valid;

  // ctrl, frame_cfg, checksum_from and cmd bits the map leaves reserved.
  logic unused;
  assign unused = ^{ctrl_i[15:4], baud_i[31:24], frame_cfg_i[15:13], checksum_from_i[15:6],
                    cmd_pulse_i[15:2]};

endmodule
`default_nettype wire
