`default_nettype none
// One serial receive port as the register map shows it (block `uart`, one instance per port):
// nf_serial_rx (UART and receive FIFO) and nf_frame_fifo, one port per register field (nf_regs'
// ports of the field, this instance's slice), so that nf_top only wires names. The frame
// assembler is not here: the ports share one nf_frame_engine (in nf_top), which reads this port's
// FIFO through asm_* in its slot and writes its good frames into fr_*.
//   - Byte mode (ctrl.frame_en = 0): a read of rx_data pops one byte (rx_data_re_i, in the clock
//     of the bus read, with rx_data_o showing the FIFO's head in that clock); its start-bit time
//     moves to byte_time_o.
//   - Frame mode: the engine takes the bytes; good frames go into the frame FIFO; a read of
//     frame_data pops one word.
// The interrupt: irq_event_o is high for one clock when a word became readable (frame mode: a
// kept frame's last word was written; byte mode: rx_data's valid rose); irq_level_o is the
// source now (a word is waiting), for sys.irq_raw. The firmware reads until valid = 0.
module nf_rx_port #(
  parameter int FifoDepth  = 2 ** nf_serial_pkg::PortFifoDepthLog2,
  parameter int FrameDepth = nf_top_pkg::FrameFifoWords
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        rxd_i,
  input  logic [31:0] time_us_i,
  // Configuration: the fields of ctrl, frame_cfg and cmd, and the registers without fields.
  input  logic [1:0]  ctrl_parity_i,
  input  logic        ctrl_stop2_i,
  input  logic        ctrl_frame_en_i,
  input  logic [nf_regmap_pkg::UART_BAUD_BITS-1:0] baud_i,
  input  logic [6:0]  frame_cfg_frame_len_i,
  input  logic        cmd_clear_overrun_i,
  input  logic        cmd_clear_frame_overflow_i,
  // Read side: the fields of status, rx_data and frame_data, and the registers without fields.
  input  logic        rx_data_re_i,
  input  logic        frame_data_re_i,
  output logic [5:0]  status_fifo_count_o,
  output logic        status_overrun_o,
  output logic        status_byte_valid_o,
  output logic        status_frame_valid_o,
  output logic        status_frame_overflow_o,
  output logic [7:0]  rx_data_data_o,
  output logic [3:0]  rx_data_flags_o,
  output logic        rx_data_gap_o,
  output logic        rx_data_valid_o,
  output logic [31:0] byte_time_o,
  output logic [7:0]  frame_data_data_o,
  output logic        frame_data_first_o,
  output logic        frame_data_last_o,
  output logic        frame_data_valid_o,
  output logic [31:0] frame_time_o,
  output logic [15:0] overrun_count_o,
  output logic [15:0] frame_fifo_count_o,
  output logic [15:0] frame_drop_count_o,
  // The frame engine's slot of this port: the FIFO's bytes (frame mode only), its good frames.
  output logic        asm_valid_o,
  input  logic        asm_ready_i,
  output logic [7:0]  asm_data_o,
  output logic [31:0] asm_time_o,
  output logic        asm_err_o,
  output logic        asm_gap_o,
  input  logic        fr_valid_i,
  input  logic [7:0]  fr_data_i,
  input  logic        fr_first_i,
  input  logic        fr_last_i,
  input  logic [31:0] fr_time_i,
  // Interrupt source.
  output logic        irq_event_o,
  output logic        irq_level_o
);

  localparam int FifoCountW  = $clog2(FifoDepth) + 1;
  localparam int FrameCountW = $clog2(FrameDepth) + 1;

  logic                  byte_valid, byte_gap, byte_err, fifo_ready;
  logic [7:0]            byte_data;
  logic [3:0]            byte_flags;
  logic [31:0]           byte_time;
  logic [FifoCountW-1:0] fifo_count;
  logic                  overrun, fifo_valid;

  nf_serial_rx #(.FifoDepth(FifoDepth)) u_rx (
    .clk_i,
    .rst_ni,
    .rxd_i,
    .time_us_i,
    .cfg_baud_inc_i  (baud_i),
    .cfg_parity_i    (ctrl_parity_i),
    .cfg_stop2_i     (ctrl_stop2_i),
    .clear_overrun_i (cmd_clear_overrun_i),
    .m_valid_o       (fifo_valid),
    .m_ready_i       (fifo_ready),
    .m_data_o        (byte_data),
    .m_flags_o       (byte_flags),
    .m_err_o         (byte_err),
    .m_gap_o         (byte_gap),
    .m_time_o        (byte_time),
    .fifo_count_o    (fifo_count),
    .overrun_o       (overrun),
    .overrun_count_o
  );

  assign fifo_ready  = ctrl_frame_en_i ? asm_ready_i : rx_data_re_i;
  assign byte_valid  = fifo_valid && !ctrl_frame_en_i;
  assign asm_valid_o = fifo_valid && ctrl_frame_en_i;
  assign asm_data_o  = byte_data;
  assign asm_time_o  = byte_time;
  assign asm_err_o   = byte_err;
  assign asm_gap_o   = byte_gap;

  logic [15:0]            frame_word;
  logic [FrameCountW-1:0] frame_count;
  logic                   frame_overflow, frame_done;

  nf_frame_fifo #(.Depth(FrameDepth)) u_frames (
    .clk_i,
    .rst_ni,
    .s_valid_i        (fr_valid_i),
    .s_data_i         (fr_data_i),
    .s_first_i        (fr_first_i),
    .s_last_i         (fr_last_i),
    .s_time_i         (fr_time_i),
    .cfg_frame_len_i  (frame_cfg_frame_len_i),
    .rd_i             (frame_data_re_i),
    .clear_overflow_i (cmd_clear_frame_overflow_i),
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
  assign frame_valid = frame_word[nf_regmap_pkg::UART_FRAME_DATA_VALID_LSB];

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      byte_time_q  <= '0;
      byte_valid_q <= 1'b0;
    end else begin
      byte_time_q  <= byte_time_d;
      byte_valid_q <= byte_valid;
    end
  end

  // rx_data: the FIFO's head while there is one, else all 0.
  assign rx_data_valid_o    = byte_valid;
  assign rx_data_gap_o      = byte_valid && byte_gap;
  assign rx_data_flags_o    = byte_valid ? byte_flags : 4'd0;
  assign rx_data_data_o     = byte_valid ? byte_data : 8'd0;
  assign byte_time_o        = byte_time_q;
  // frame_data: nf_frame_fifo's word is the register's layout; its fields by name.
  assign frame_data_data_o  = frame_word[nf_regmap_pkg::UART_FRAME_DATA_DATA_LSB +:
                                         nf_regmap_pkg::UART_FRAME_DATA_DATA_WIDTH];
  assign frame_data_first_o = frame_word[nf_regmap_pkg::UART_FRAME_DATA_FIRST_LSB];
  assign frame_data_last_o  = frame_word[nf_regmap_pkg::UART_FRAME_DATA_LAST_LSB];
  assign frame_data_valid_o = frame_valid;
  assign frame_fifo_count_o = {{(16 - FrameCountW){1'b0}}, frame_count};
  assign status_fifo_count_o     = {{(6 - FifoCountW){1'b0}}, fifo_count};
  assign status_overrun_o        = overrun;
  assign status_byte_valid_o     = byte_valid;
  assign status_frame_valid_o    = frame_valid;
  assign status_frame_overflow_o = frame_overflow;
  assign irq_event_o        = ctrl_frame_en_i ? frame_done : (byte_valid && !byte_valid_q);
  assign irq_level_o        = ctrl_frame_en_i ? frame_valid : byte_valid;

  // The frame word's bits between its fields.
  logic unused;
  assign unused = ^frame_word;

endmodule
`default_nettype wire
