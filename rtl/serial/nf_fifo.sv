`default_nettype none
// Receive FIFO: Depth words (a power of two) of Width bits, a write strobe with no back-pressure
// (a receiver's m_valid_o) and a valid/ready read port. Nothing is dropped silently: a word written
// while full (and not read in the same clock) is an overrun: dropped, overrun_o set (sticky until
// clear_overrun_i; an overrun in the clearing clock sets it again), overrun_count_o counts it
// (wrapping), and the next word stored carries rd_gap_o. The FIFO does not look inside a word, so a
// receiver's error flags (data bits here) cannot raise an overrun.
// The memory is read one clock ahead at the next read address (block RAM with a registered read,
// or distributed RAM): a word written into an empty FIFO is readable from the second clock after
// it was written. Every output comes from registers.
// Model: nf::ref::serial::Fifo (refmodel/serial/fifo.hpp).
module nf_fifo #(
  parameter int Width      = 8,
  parameter int Depth      = 16,
  parameter int CountWidth = 16
) (
  input  logic                    clk_i,
  input  logic                    rst_ni,
  input  logic                    wr_valid_i,
  input  logic [Width-1:0]        wr_data_i,
  input  logic                    rd_ready_i,
  input  logic                    clear_overrun_i,
  output logic                    rd_valid_o,
  output logic [Width-1:0]        rd_data_o,
  output logic                    rd_gap_o,
  output logic                    full_o,
  output logic [$clog2(Depth):0]  count_o,
  output logic                    overrun_o,
  output logic [CountWidth-1:0]   overrun_count_o
);

  localparam int AddrWidth = $clog2(Depth);

  logic [AddrWidth:0]    wr_q, wr_d, rd_q, rd_d, count_q, count_d;
  logic                  gap_q, gap_d, overrun_q, overrun_d, pushed_q, pushed_d, readable;
  logic [CountWidth-1:0] ovr_count_q, ovr_count_d;
  logic                  empty, full, pop, push, drop;
  logic [AddrWidth-1:0]  wr_addr, rd_next_addr;
  logic [Width:0]        wr_word, rd_word_q;

  // The storage: a memory without reset, read at the next clock's read address. Its process is
  // the one that is not the reset / q <= d pattern (as in OpenTitan's prim_ram_1p).
  // A read at the address being written (a push into an empty FIFO, or a push and a pop with one
  // word in it) is never used: the word is not readable in the next clock (pushed_q), whose read
  // fetches it again (the FORMAL block proves it). So the collision is no one's concern:
  // no_rw_check spares synthesis the emulation of a read-first block RAM (a copy of every written
  // word, an address compare and a multiplexer per bit: half of an iCE40 nf_fifo's LUTs).
  (* no_rw_check *) logic [Width:0] mem_q [Depth];

  always_ff @(posedge clk_i) begin
    if (push) mem_q[wr_addr] <= wr_word;
    rd_word_q <= mem_q[rd_next_addr];
  end

  // The occupancy as a register of its own (wr - rd, kept as they move): empty, full and the
  // one-word test are equalities on flops, with no carry chain between the pointers and pop/push.
  assign empty   = (count_q == '0);
  assign full    = (count_q == (AddrWidth + 1)'(Depth));
  assign wr_addr      = wr_q[AddrWidth-1:0];
  assign rd_next_addr = rd_d[AddrWidth-1:0];
  assign wr_word      = {gap_q, wr_data_i};
  // The word written at the last edge into an otherwise empty FIFO is not in rd_word_q yet.
  assign readable     = !empty && !(pushed_q && (count_q == (AddrWidth + 1)'(1)));

  always_comb begin
    pop         = rd_ready_i && readable;
    push        = wr_valid_i && (!full || pop);
    drop        = wr_valid_i && !push;
    wr_d        = push ? wr_q + 1'b1 : wr_q;
    rd_d        = pop ? rd_q + 1'b1 : rd_q;
    gap_d       = drop || (gap_q && !push);
    overrun_d   = drop || (overrun_q && !clear_overrun_i);
    ovr_count_d = drop ? ovr_count_q + 1'b1 : ovr_count_q;
    pushed_d    = push;
    count_d     = count_q;
    if (push && !pop) count_d = count_q + 1'b1;
    if (pop && !push) count_d = count_q - 1'b1;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      wr_q        <= '0;
      rd_q        <= '0;
      gap_q       <= 1'b0;
      overrun_q   <= 1'b0;
      ovr_count_q <= '0;
      pushed_q    <= 1'b0;
      count_q     <= '0;
    end else begin
      wr_q        <= wr_d;
      rd_q        <= rd_d;
      gap_q       <= gap_d;
      overrun_q   <= overrun_d;
      ovr_count_q <= ovr_count_d;
      pushed_q    <= pushed_d;
      count_q     <= count_d;
    end
  end

  assign rd_valid_o      = readable;
  assign rd_data_o       = rd_word_q[Width-1:0];
  assign rd_gap_o        = rd_word_q[Width];
  assign full_o          = full;
  assign count_o         = count_q;
  assign overrun_o       = overrun_q;
  assign overrun_count_o = ovr_count_q;

`ifdef FORMAL
  // Properties (docs/formal.md): proven for all time by formal.fifo and, in the frame FIFO's two
  // instances, by formal.frame_fifo (Yosys, k-induction); checked every clock under Verilator
  // --assert by tb_fifo. The monitor sees the ports only: f_count_q = words accepted - words read,
  // where a read is rd_valid_o && rd_ready_i and a write is accepted unless it comes while the
  // monitor counts Depth words and nothing is read (then the word is lost); f_*_q hold the last
  // clock's loss, clear, acceptance, flag and counter. NF_SELFCHECK_FIFO breaks the monitor.
  localparam logic [AddrWidth:0] FDepth = (AddrWidth + 1)'(Depth);
  logic [AddrWidth:0]    f_count_q, f_count_d;
  logic                  f_read, f_lost, f_accept, f_lost_q, f_clear_q, f_accept_q, f_gap_q, f_overrun_q;
  logic [CountWidth-1:0] f_ovr_count_q;
  logic                  f_collide_q;  // the last clock's read met the write of its own address

  assign f_read = rd_valid_o && rd_ready_i;
`ifdef NF_SELFCHECK_FIFO
  assign f_lost = 1'b0;  // the selfcheck: a monitor that forgets the loss must fail
`else
  assign f_lost = wr_valid_i && (f_count_q == FDepth) && !f_read;
`endif
  assign f_accept = wr_valid_i && !f_lost;
  assign f_count_d = f_count_q + {{AddrWidth{1'b0}}, f_accept} - {{AddrWidth{1'b0}}, f_read};

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      f_count_q <= '0;
      f_lost_q <= 1'b0;
      f_clear_q <= 1'b0;
      f_accept_q <= 1'b0;
      f_gap_q <= 1'b0;
      f_overrun_q <= 1'b0;
      f_ovr_count_q <= '0;
      f_collide_q <= 1'b0;
    end else begin
      f_count_q <= f_count_d;
      f_lost_q <= f_lost;
      f_clear_q <= clear_overrun_i;
      f_accept_q <= f_accept;
      f_gap_q <= f_lost || (f_gap_q && !f_accept);
      f_ovr_count_q <= overrun_count_o;
      f_overrun_q <= overrun_o;
      f_collide_q <= push && (wr_addr == rd_next_addr);
    end
  end

  always @(posedge clk_i) begin
    if (rst_ni) begin
      // Occupancy: count_o = words accepted - words read, never above Depth; full_o says Depth.
      assert (count_o == f_count_q);
      assert (f_count_q <= FDepth);
      assert (full_o == (f_count_q == FDepth));
      // No word is read from an empty FIFO; a word is readable from the second clock after it was
      // written (at once if older words are there).
      if (rd_valid_o) assert (f_count_q != '0);
      assert (rd_valid_o == (f_count_q != '0 && !(f_accept_q && f_count_q == (AddrWidth + 1)'(1))));
      // A word is lost only with overrun_o and overrun_count_o raised at the same edge (seen in the
      // next clock); the count moves only by one lost word; overrun_o falls only after
      // clear_overrun_i in a clock that lost nothing and rises only with a loss; the next word
      // stored carries rd_gap_o.
      if (f_lost_q) assert (overrun_o);
      assert (overrun_count_o == f_ovr_count_q + {{(CountWidth - 1){1'b0}}, f_lost_q});
      if (overrun_o && !f_lost_q) assert (f_overrun_q && !f_clear_q);
      if (!overrun_o) assert (!f_lost_q && (f_clear_q || !f_overrun_q));
      assert (gap_q == f_gap_q);
      // A read that met the write of its own address (no_rw_check: its word is undefined on a
      // block RAM) is never used: nothing is readable in the next clock.
      if (f_collide_q) assert (!rd_valid_o);
      // Induction strengthening: the pointers agree with the occupancy.
      assert (pushed_q == f_accept_q && count_q == wr_q - rd_q);
    end
  end
`endif

endmodule
`default_nettype wire
