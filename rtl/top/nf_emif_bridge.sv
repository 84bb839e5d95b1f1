`default_nettype none
// Bridge from the DSP's asynchronous external memory interface (C6748-class EMIF, 16-bit, word
// addresses; the protocol is the pin contract of nf_top) to the register file's one-clock bus.
//
// ce_n, oe_n and we_n pass 2-flop synchronizers. An access starts at the first clock where the
// synchronized ce_n and oe_n (read) or we_n (write) are both low; the address and write data are
// taken there (the DSP holds them stable from before its strobe until after it, so they need no
// synchronizer: they are constant for two clocks before they are sampled). Then:
//   - wait_o rises (in the clock after the access starts: 3 clocks after the strobe's fall, well
//     inside the DSP's programmed strobe width of at least 6 clocks before it first samples wait);
//   - read: reg_re_o for one clock; the register file answers one clock later (reg_rdata_i); the
//     data goes into d_o's register and d_oe_o drives it; one clock later wait_o falls (so the
//     data is on the pins a clock before the DSP can see wait low);
//   - write: reg_we_o for one clock with the address and data; wait_o falls;
//   - the bridge then waits for the synchronized strobe (or ce_n) to end before it can start the
//     next access: each access gives exactly one strobe, so a read's side effect (a FIFO pop)
//     happens exactly once however long the DSP holds its strobe.
// d_o holds its value until the next read. d_oe_o is the registered "read data ready" gated by
// the raw oe_n and ce_n pins, so the FPGA stops driving the bus as soon as the DSP ends its
// strobe, not two synchronizer clocks later (the bus turnaround of the next access).
// Model: nf::ref::top::EmifBridge (refmodel/top/emif_bridge.hpp).
module nf_emif_bridge (
  input  logic        clk_i,
  input  logic        rst_ni,
  // EMIF pins (asynchronous).
  input  logic        emif_ce_ni,
  input  logic        emif_oe_ni,
  input  logic        emif_we_ni,
  input  logic [11:0] emif_a_i,
  input  logic [15:0] emif_d_i,
  output logic [15:0] emif_d_o,
  output logic        emif_d_oe_o,
  output logic        emif_wait_o,
  // Register bus.
  output logic        reg_re_o,
  output logic        reg_we_o,
  output logic [11:0] reg_addr_o,
  output logic [15:0] reg_wdata_o,
  input  logic [15:0] reg_rdata_i
);

  typedef enum logic [2:0] {
    StIdle  = 3'd0,
    StRead  = 3'd1,
    StRData = 3'd2,
    StReady = 3'd3,
    StWrite = 3'd4,
    StHold  = 3'd5
  } state_e;

  logic [2:0] strobe_n;
  logic       ce_n, oe_n, we_n;

  nf_sync2 #(.Width(3), .ResetValue(3'b111)) u_sync (
    .clk_i,
    .rst_ni,
    .d_i ({emif_ce_ni, emif_oe_ni, emif_we_ni}),
    .q_o (strobe_n)
  );

  assign ce_n = strobe_n[2];
  assign oe_n = strobe_n[1];
  assign we_n = strobe_n[0];

  state_e      state_q, state_d;
  logic [11:0] addr_q, addr_d;
  logic [15:0] wdata_q, wdata_d, rdata_q, rdata_d;
  logic        wait_q, wait_d, drive_q, drive_d;
  logic        read_start, write_start, strobe_end;

  assign read_start  = !ce_n && !oe_n;
  assign write_start = !ce_n && !we_n && oe_n;
  assign strobe_end  = ce_n || (oe_n && we_n);

  always_comb begin
    state_d = state_q;
    addr_d  = addr_q;
    wdata_d = wdata_q;
    rdata_d = rdata_q;
    wait_d  = wait_q;
    drive_d = drive_q;
    reg_re_o = 1'b0;
    reg_we_o = 1'b0;
`ifdef __ICARUS__
    case (state_q)  // Icarus 11 prints a "sorry" for `unique`; it is for Verilator and synthesis
`else
    unique case (state_q)
`endif
      StIdle: begin
        if (read_start) begin
          state_d = StRead;
          addr_d  = emif_a_i;
          wait_d  = 1'b1;
        end else if (write_start) begin
          state_d = StWrite;
          addr_d  = emif_a_i;
          wdata_d = emif_d_i;
          wait_d  = 1'b1;
        end
      end
      StRead: begin
        reg_re_o = 1'b1;
        state_d  = StRData;
      end
      StRData: begin
        rdata_d = reg_rdata_i;
        drive_d = 1'b1;
        state_d = StReady;
      end
      StReady: begin
        wait_d  = 1'b0;
        state_d = StHold;
      end
      StWrite: begin
        reg_we_o = 1'b1;
        wait_d   = 1'b0;
        state_d  = StHold;
      end
      StHold: begin
        if (strobe_end) begin
          drive_d = 1'b0;
          state_d = StIdle;
        end
      end
      default: state_d = StIdle;
    endcase
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q <= StIdle;
      wait_q  <= 1'b0;
      drive_q <= 1'b0;
    end else begin
      state_q <= state_d;
      wait_q  <= wait_d;
      drive_q <= drive_d;
    end
  end

  // Data registers: no reset (their values are used only after an access loaded them).
  always_ff @(posedge clk_i) begin
    addr_q  <= addr_d;
    wdata_q <= wdata_d;
    rdata_q <= rdata_d;
  end

  assign reg_addr_o  = addr_q;
  assign reg_wdata_o = wdata_q;
  assign emif_d_o    = rdata_q;
  assign emif_d_oe_o = drive_q && !emif_oe_ni && !emif_ce_ni;
  assign emif_wait_o = wait_q;

`ifdef FORMAL
  // Properties that hold whatever the pins do (docs/formal.md): proven for all time by
  // formal.emif_bridge (Yosys, k-induction, with the pin contract's in formal/nf_emif_bridge_fv.sv:
  // exactly one strobe per bus access), and checked every clock by tb_emif_bridge (Verilator
  // --assert). The pins as the bridge sees them are the synchronizer's outputs (two clocks late).
  // f_start_q: in the last clock the bridge was idle and they showed a read (bit 1) or write
  // (bit 0) starting; f_done_q: a strobe was given and the pins have not ended the access since.
  // NF_SELFCHECK_EMIF_PINS claims a read strobe follows a write's start too, which must fail.
  logic [1:0] f_start_q;
  logic       f_done_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      f_start_q <= 2'b00;
      f_done_q <= 1'b0;
    end else begin
      f_start_q <= {state_q == StIdle && read_start, state_q == StIdle && !read_start && write_start};
      f_done_q <= (reg_re_o || reg_we_o) || (f_done_q && !strobe_end);
    end
  end

  always @(posedge clk_i) begin
    if (rst_ni) begin
      // Never a register strobe without an access: a read strobe only in the clock after the pins
      // began a read, a write strobe likewise; never both; never a second one before the pins
      // have ended the access.
      assert (!(reg_re_o && reg_we_o));
`ifdef NF_SELFCHECK_EMIF_PINS
      if (reg_re_o) assert (f_start_q[0]);
`else
      if (reg_re_o) assert (f_start_q[1]);
`endif
      if (reg_we_o) assert (f_start_q[0]);
      if (reg_re_o || reg_we_o) assert (!f_done_q);
      // Induction strengthening: the state is one of the six; wait_o is high from the access's
      // start until its strobe (write) or its data (read) is done; the bus is driven only after
      // a read's data was taken.
      assert (state_q <= StHold);
      if (state_q == StRead || state_q == StRData || state_q == StReady || state_q == StWrite) assert (wait_q);
      if (state_q == StIdle || state_q == StRead || state_q == StRData || state_q == StWrite) assert (!drive_q);
    end
  end
`endif

endmodule
`default_nettype wire
