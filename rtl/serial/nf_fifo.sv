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

  logic [AddrWidth:0]    wr_q, wr_d, rd_q, rd_d, count;
  logic                  gap_q, gap_d, overrun_q, overrun_d, pushed_q, pushed_d, readable;
  logic [CountWidth-1:0] ovr_count_q, ovr_count_d;
  logic                  empty, full, pop, push, drop;
  logic [AddrWidth-1:0]  wr_addr, rd_next_addr;
  logic [Width:0]        wr_word, rd_word_q;

  // The storage: a memory without reset, read at the next clock's read address. Its process is
  // the one that is not the reset / q <= d pattern (as in OpenTitan's prim_ram_1p).
  logic [Width:0] mem_q [Depth];

  always_ff @(posedge clk_i) begin
    if (push) mem_q[wr_addr] <= wr_word;
    rd_word_q <= mem_q[rd_next_addr];
  end

  assign count   = wr_q - rd_q;
  assign empty   = (count == '0);
  assign full    = (count == (AddrWidth + 1)'(Depth));
  assign wr_addr      = wr_q[AddrWidth-1:0];
  assign rd_next_addr = rd_d[AddrWidth-1:0];
  assign wr_word      = {gap_q, wr_data_i};
  // The word written at the last edge into an otherwise empty FIFO is not in rd_word_q yet.
  assign readable     = !empty && !(pushed_q && (count == (AddrWidth + 1)'(1)));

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
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      wr_q        <= '0;
      rd_q        <= '0;
      gap_q       <= 1'b0;
      overrun_q   <= 1'b0;
      ovr_count_q <= '0;
      pushed_q    <= 1'b0;
    end else begin
      wr_q        <= wr_d;
      rd_q        <= rd_d;
      gap_q       <= gap_d;
      overrun_q   <= overrun_d;
      ovr_count_q <= ovr_count_d;
      pushed_q    <= pushed_d;
    end
  end

  assign rd_valid_o      = readable;
  assign rd_data_o       = rd_word_q[Width-1:0];
  assign rd_gap_o        = rd_word_q[Width];
  assign full_o          = full;
  assign count_o         = count;
  assign overrun_o       = overrun_q;
  assign overrun_count_o = ovr_count_q;

endmodule
`default_nettype wire
