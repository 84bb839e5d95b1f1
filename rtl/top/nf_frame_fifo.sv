`default_nettype none
// The frame FIFO of one serial port (uart.frame_data): good frames from nf_frame_asm (one word
// per clock for frame_len clocks, no back-pressure) wait here for the DSP, which pops one word
// {last, first, data} per read of frame_data. Frames are kept whole: at a frame's first word the
// FIFO decides whether all cfg_frame_len_i words fit (at least the first one, also with
// cfg_frame_len_i = 0) and its time has a place; if not, the whole
// frame is dropped, frame_drop_count counts it and overflow_o is set (sticky until
// clear_overflow_i). Nothing is lost silently: a word that finds the data FIFO full anyway (the
// profile changed while a frame came in) is counted by nf_fifo and sets overflow_o too.
// The start-bit time of each frame's first byte goes into a second FIFO (one entry per frame);
// when the DSP pops a first word, that time moves to frame_time_o (uart.frame_time).
// rd_word_o is what a read of frame_data returns: {valid, 5'b0, last, first, data}; valid = 0
// means the FIFO was empty and rd_i pops nothing.
// frame_done_o is high for one clock after a kept frame's last word was written (the interrupt).
// Both FIFOs are nf_fifo (a word is readable from the second clock after it was written).
// Model: nf::ref::top::FrameFifo (refmodel/top/frame_fifo.hpp).
module nf_frame_fifo #(
  parameter int Depth     = nf_top_pkg::FrameFifoWords,
  parameter int TimeDepth = nf_top_pkg::FrameFifoFrames
) (
  input  logic                   clk_i,
  input  logic                   rst_ni,
  // Frames in (nf_serial_port m_frame_*).
  input  logic                   s_valid_i,
  input  logic [7:0]             s_data_i,
  input  logic                   s_first_i,
  input  logic                   s_last_i,
  input  logic [31:0]            s_time_i,
  input  logic [6:0]             cfg_frame_len_i,
  // The DSP's side.
  input  logic                   rd_i,
  input  logic                   clear_overflow_i,
  output logic [15:0]            rd_word_o,
  output logic [31:0]            frame_time_o,
  output logic [$clog2(Depth):0] count_o,
  output logic                   overflow_o,
  output logic [15:0]            drop_count_o,
  output logic                   frame_done_o
);

  localparam int CountW = $clog2(Depth) + 1;
  localparam int TimeCountW = $clog2(TimeDepth) + 1;
  localparam logic [CountW-1:0] DepthW = CountW'(Depth);

  logic                  keep_q, keep_d, overflow_q, overflow_d, done_q, done_d;
  logic [15:0]           drops_q, drops_d;
  logic [31:0]           ftime_q, ftime_d;
  logic                  fits, keep_word, push_time, word_lost, push_ok;
  logic [CountW-1:0]     count, free_q, free_d;  // free_q = Depth - count, kept beside nf_fifo's count
  logic [TimeCountW-1:0] time_count;

  // Data FIFO: {last, first, data}, as frame_data's bits 9, 8 and 7:0.
  logic       d_valid, d_gap, d_full, d_overrun, d_pop;
  logic [9:0] d_word;
  logic [15:0] d_overrun_count;

  // Time FIFO.
  logic        t_valid, t_gap, t_full, t_overrun, t_pop;
  logic [31:0] t_word;
  logic [15:0] t_overrun_count;

  // free != 0: the first word itself must fit even when cfg_frame_len_i is 0, or its time would
  // be queued without it and every later frame_time would belong to the frame before. free is a
  // register of its own, not Depth - count: one carry chain from a flop to the decision.
  assign fits      = (free_q >= {{(CountW > 7 ? CountW - 7 : 0){1'b0}}, cfg_frame_len_i})
                     && (free_q != '0) && !t_full;
  // The first word decides for the whole frame; the others follow the decision.
  assign keep_word = s_valid_i && (s_first_i ? fits : keep_q);
  assign push_time = s_valid_i && s_first_i && fits;
  assign d_pop     = rd_i && d_valid;
  assign t_pop     = d_pop && d_word[8];
  // A kept word that finds the data FIFO full (nf_fifo's drop, in the same clock). Not nf_fifo's
  // sticky overrun_o: that is cleared by the same clear_overflow_i only at this edge, so following
  // it (one clock late) kept overflow_q set through a single clear.
  assign word_lost = keep_word && d_full && !d_pop;
  assign push_ok   = keep_word && !word_lost;  // nf_fifo stores it

  nf_fifo #(.Width(10), .Depth(Depth), .CountWidth(16)) u_data (
    .clk_i,
    .rst_ni,
    .wr_valid_i      (keep_word),
    .wr_data_i       ({s_last_i, s_first_i, s_data_i}),
    .rd_ready_i      (d_pop),
    .clear_overrun_i (clear_overflow_i),
    .rd_valid_o      (d_valid),
    .rd_data_o       (d_word),
    .rd_gap_o        (d_gap),
    .full_o          (d_full),
    .count_o         (count),
    .overrun_o       (d_overrun),
    .overrun_count_o (d_overrun_count)
  );

  nf_fifo #(.Width(32), .Depth(TimeDepth), .CountWidth(16)) u_time (
    .clk_i,
    .rst_ni,
    .wr_valid_i      (push_time),
    .wr_data_i       (s_time_i),
    .rd_ready_i      (t_pop),
    .clear_overrun_i (1'b0),
    .rd_valid_o      (t_valid),
    .rd_data_o       (t_word),
    .rd_gap_o        (t_gap),
    .full_o          (t_full),
    .count_o         (time_count),
    .overrun_o       (t_overrun),
    .overrun_count_o (t_overrun_count)
  );

  always_comb begin
    keep_d     = keep_q;
    drops_d    = drops_q;
    overflow_d = (overflow_q && !clear_overflow_i) || word_lost;
    ftime_d    = t_pop ? t_word : ftime_q;
    done_d     = keep_word && s_last_i;
    free_d     = free_q;
    if (push_ok && !d_pop) free_d = free_q - {{(CountW - 1){1'b0}}, 1'b1};
    if (d_pop && !push_ok) free_d = free_q + {{(CountW - 1){1'b0}}, 1'b1};
    if (s_valid_i && s_first_i) begin
      keep_d = fits;
      if (!fits) begin
        drops_d    = drops_q + 16'd1;
        overflow_d = 1'b1;
      end
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      keep_q     <= 1'b0;
      drops_q    <= '0;
      overflow_q <= 1'b0;
      done_q     <= 1'b0;
      ftime_q    <= '0;
      free_q     <= DepthW;
    end else begin
      keep_q     <= keep_d;
      drops_q    <= drops_d;
      overflow_q <= overflow_d;
      done_q     <= done_d;
      ftime_q    <= ftime_d;
      free_q     <= free_d;
    end
  end

  assign rd_word_o    = {d_valid, 5'b0, d_valid ? d_word : 10'd0};
  assign frame_time_o = ftime_q;
  assign count_o      = count;
  assign overflow_o   = overflow_q;
  assign drop_count_o = drops_q;
  assign frame_done_o = done_q;

  // Not needed: the gap bits (a whole-frame drop is counted here, a word lost in nf_fifo sets
  // overflow_o), the time FIFO's count (its full flag says it), the data FIFO's sticky overrun
  // (word_lost is its event), the time FIFO's overrun (it cannot overrun: a frame
  // is kept only with a free time entry), the valid of the time FIFO (a first word has its time)
  // and nf_fifo's own overrun counts (drop_count_o counts frames).
  logic unused;
  assign unused = ^{d_gap, d_overrun, d_overrun_count, t_valid, t_gap, time_count, t_overrun, t_overrun_count};

`ifdef FORMAL
  // Properties (docs/formal.md): proven for all time by formal.frame_fifo (Yosys, k-induction,
  // with nf_fifo's own for both FIFOs: occupancy, no read from empty, losses flagged and counted);
  // checked every clock under Verilator --assert by tb_frame_fifo. f_*_q hold the last clock's
  // ports: f_count_q count_o, f_drops_q drop_count_o, f_overflow_q overflow_o; f_in_q: a word came
  // in, f_first_q: it was a first word, f_read_q: a word was popped, f_clear_q: clear_overflow_i;
  // f_dropping_q: the frame coming in is being dropped whole (its first word did not fit);
  // f_orphan_q: no first word since reset (the rest of a frame cut by a reset is dropped, uncounted).
  logic [CountW-1:0] f_count_q;
  logic [15:0]       f_drops_q;
  logic              f_in_q, f_first_q, f_read_q, f_clear_q, f_overflow_q, f_dropping_q, f_orphan_q, f_stored;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      f_count_q <= '0;
      f_drops_q <= '0;
      f_in_q <= 1'b0;
      f_first_q <= 1'b0;
      f_read_q <= 1'b0;
      f_clear_q <= 1'b0;
      f_overflow_q <= 1'b0;
      f_dropping_q <= 1'b1;
      f_orphan_q <= 1'b1;
    end else begin
      f_count_q <= count_o;
      f_drops_q <= drop_count_o;
      f_in_q <= s_valid_i;
      f_first_q <= s_valid_i && s_first_i;
      f_read_q <= rd_i && rd_word_o[15];
      f_clear_q <= clear_overflow_i;
      f_overflow_q <= overflow_o;
      if (s_valid_i && s_first_i) f_dropping_q <= !fits;
      if (s_valid_i && s_first_i) f_orphan_q <= 1'b0;
    end
  end

  // The word of the last clock went into the data FIFO (count_o moved by it).
  assign f_stored = (count_o == f_count_q + {{(CountW - 1){1'b0}}, 1'b1} - {{(CountW - 1){1'b0}}, f_read_q});

  always @(posedge clk_i) begin
    if (rst_ni) begin
      // No word read from an empty FIFO: rd_word_o says valid only with a word in it, and a read
      // of an empty FIFO moves nothing.
      if (rd_word_o[15]) assert (count_o != '0);
      if (!f_in_q) assert (count_o == f_count_q - {{(CountW - 1){1'b0}}, f_read_q});
      // Nothing lost silently: a word that came in and was not stored is a first word that did
      // not fit (overflow_o raised and drop_count_o counted at that edge), a later word of a frame
      // dropped whole (counted at its first word), or a word of a kept frame lost on a full data
      // FIFO (a frame longer than cfg_frame_len_i: overflow_o raised at that edge, and nf_fifo's
      // overrun count).
      // NF_SELFCHECK_FRAME_FIFO claims every word after the first first word is stored, which
      // must fail.
`ifdef NF_SELFCHECK_FRAME_FIFO
      if (f_in_q && !f_orphan_q) assert (f_stored);
`else
      if (f_in_q && !f_stored && !f_orphan_q && (f_first_q || !f_dropping_q)) assert (overflow_o);
`endif
      if (f_first_q && !f_stored) assert (drop_count_o == f_drops_q + 16'd1 && f_dropping_q);
      if (f_in_q && f_dropping_q) assert (!f_stored);
      // drop_count_o moves only by one dropped frame at its first word.
      if (!(f_first_q && f_dropping_q)) assert (drop_count_o == f_drops_q);
      // overflow_o is sticky: it falls only after clear_overflow_i in a clock with no loss.
      if (f_overflow_q && !overflow_o) assert (f_clear_q);
      if (!f_overflow_q && overflow_o) assert (f_in_q && !f_stored && !f_orphan_q && (f_first_q || !f_dropping_q));
      // The time FIFO never overruns (a frame is kept only with a free time entry).
      assert (!t_overrun);
      // Induction strengthening: the decision register is the monitor's; no frame is kept
      // before a first word.
      assert (keep_q == !f_dropping_q);
      assert (free_q == DepthW - count);
      if (f_orphan_q) assert (f_dropping_q);
    end
  end
`endif

endmodule
`default_nettype wire
