`default_nettype none
// Interrupts (sys.irq_*): each source gives an event (one clock: what sets its sticky bit of
// sys.irq_status, a w1c register in nf_regs) and a level (sys.irq_raw, the source now). irq_o,
// to the DSP's external interrupt pin, is registered: high while (irq_status & irq_enable) != 0.
// Sources that are levels only (faults, the FIFO empty) give their event at the rising edge, so
// a clear by the firmware is not undone while the level stays (it is raised again by the next
// rising edge). A level already high when reset ends is no event (the edge register resets to
// ones): the firmware reads irq_raw when it starts.
// Model: nf::ref::top::Irq (refmodel/top/irq.hpp).
module nf_irq #(
  parameter int N = 9
) (
  input  logic         clk_i,
  input  logic         rst_ni,
  input  logic [N-1:0] event_i,      // one-clock events
  input  logic [N-1:0] edge_i,       // levels whose rising edge is an event
  input  logic [N-1:0] level_i,      // for irq_raw
  input  logic [15:0]  status_q_i,   // nf_regs sys_irq_status_q_o
  input  logic [15:0]  enable_q_i,   // nf_regs sys_irq_enable_q_o
  output logic [15:0]  status_set_o, // nf_regs sys_irq_status_set_i
  output logic [15:0]  raw_o,        // nf_regs sys_irq_raw_i
  output logic         irq_o
);

  logic [N-1:0] edge_q, edge_d;
  logic         irq_q, irq_d;

  assign edge_d = edge_i;
  assign irq_d  = |(status_q_i & enable_q_i);

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      edge_q <= '1;
      irq_q  <= 1'b0;
    end else begin
      edge_q <= edge_d;
      irq_q  <= irq_d;
    end
  end

  assign status_set_o = {{(16 - N){1'b0}}, event_i | (edge_i & ~edge_q)};
  assign raw_o        = {{(16 - N){1'b0}}, level_i};
  assign irq_o        = irq_q;

`ifdef FORMAL
  // Properties (docs/formal.md): proven for all time by formal.irq (Yosys, k-induction; the
  // pending bits themselves, w1c in nf_regs, by formal.regs), and checked every clock by tb_irq
  // (Verilator --assert). f_level_q: edge_i of the last clock (all ones after reset), f_pending_q:
  // status_q_i & enable_q_i was non-zero in the last clock.
  // NF_SELFCHECK_IRQ claims a level source sets its bit every clock it is high, which must fail.
  logic [N-1:0] f_level_q;
  logic         f_pending_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      f_level_q <= '1;
      f_pending_q <= 1'b0;
    end else begin
      f_level_q <= edge_i;
      f_pending_q <= (status_q_i & enable_q_i) != 16'h0;
    end
  end

  always @(posedge clk_i) begin
    if (rst_ni) begin
      // A status bit is set by its source's event, or by a rising edge of its level (a level high
      // since before reset ended sets nothing); no other bit is ever set.
`ifdef NF_SELFCHECK_IRQ
      assert (status_set_o == {{(16 - N){1'b0}}, event_i | edge_i});
`else
      assert (status_set_o == {{(16 - N){1'b0}}, event_i | (edge_i & ~f_level_q)});
`endif
      // irq_o is high exactly in the clock after one with an enabled pending bit.
      assert (irq_o == f_pending_q);
      assert (raw_o == {{(16 - N){1'b0}}, level_i});
    end
  end
`endif

endmodule
`default_nettype wire
