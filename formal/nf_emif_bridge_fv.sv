`default_nettype none
// Formal harness of nf_emif_bridge (formal.emif_bridge, docs/formal.md): the DSP's side of the pin
// contract as assumptions (nf_top's header: a bus master drives a/d, ce_n = 0 and its strobe = 0
// together, holds them at least 6 clocks and then until it sees wait_o low, ends the access with
// strobe and ce_n high, and leaves 3 clocks idle), the register file as free inputs, and the
// bridge's promises as asserts: exactly one register strobe per bus access, of its kind, with its
// address and write data, never one without an access, and a read's data on the pins when the
// master samples them. The bridge's own asserts (rtl/top/nf_emif_bridge.sv) hold with no
// assumption at all. Not synthesizable; read by formal/nf_formal.py and Verilator's lint only.
module nf_emif_bridge_fv (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        emif_ce_ni,
  input  logic        emif_oe_ni,
  input  logic        emif_we_ni,
  input  logic [11:0] emif_a_i,
  input  logic [15:0] emif_d_i,
  input  logic [15:0] reg_rdata_i,
  output logic [15:0] emif_d_o,
  output logic        emif_d_oe_o,
  output logic        emif_wait_o,
  output logic        reg_re_o,
  output logic        reg_we_o,
  output logic [11:0] reg_addr_o,
  output logic [15:0] reg_wdata_o
);

  nf_emif_bridge u_bridge (
    .clk_i,
    .rst_ni,
    .emif_ce_ni,
    .emif_oe_ni,
    .emif_we_ni,
    .emif_a_i,
    .emif_d_i,
    .emif_d_o,
    .emif_d_oe_o,
    .emif_wait_o,
    .reg_re_o,
    .reg_we_o,
    .reg_addr_o,
    .reg_wdata_o,
    .reg_rdata_i
  );

`ifdef FORMAL
  // The master's access on the pins: open while ce_n and a strobe are low. f_len_q: clocks it has
  // been open before this one (saturating); f_idle_q: clocks since the last one ended (saturating);
  // f_read_q, f_addr_q, f_data_q: the open access's kind, address and write data; f_acc_q and
  // f_str_q: accesses begun and register strobes given (wrapping), f_kind_ok_q: every strobe of
  // the open access was of its kind with its address and data; f_rdata_q: reg_rdata_i of the
  // clock after the last reg_re_o (what the read returns).
  // f_wait_q: wait_o in the last clock (what the master saw).
  // NF_SELFCHECK_EMIF_BRIDGE lets the master end its strobe after 2 clocks, which must fail.
  logic        f_access, f_open_q, f_read_q, f_kind_ok_q, f_strobe, f_re_q, f_wait_q;
  logic [7:0]  f_len_q, f_idle_q;
  logic [11:0] f_addr_q;
  logic [15:0] f_data_q, f_rdata_q;
  logic [2:0]  f_acc_q, f_str_q, f_acc;

  assign f_access = !emif_ce_ni && (!emif_oe_ni || !emif_we_ni);
  assign f_strobe = reg_re_o || reg_we_o;
  assign f_acc = (f_access && !f_open_q) ? f_acc_q + 3'd1 : f_acc_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      f_open_q <= 1'b0;
      f_len_q <= 8'd0;
      f_idle_q <= 8'd0;
      f_read_q <= 1'b0;
      f_addr_q <= 12'd0;
      f_data_q <= 16'd0;
      f_acc_q <= 3'd0;
      f_str_q <= 3'd0;
      f_kind_ok_q <= 1'b1;
      f_re_q <= 1'b0;
      f_rdata_q <= 16'd0;
      f_wait_q <= 1'b0;
    end else begin
      f_wait_q <= emif_wait_o;
      f_open_q <= f_access;
      f_len_q <= !f_access ? 8'd0 : (f_len_q == 8'hFF) ? f_len_q : f_len_q + 8'd1;
      f_idle_q <= f_access ? 8'd0 : (f_idle_q == 8'hFF) ? f_idle_q : f_idle_q + 8'd1;
      if (f_access && !f_open_q) begin
        f_read_q <= !emif_oe_ni;
        f_addr_q <= emif_a_i;
        f_data_q <= emif_d_i;
        f_kind_ok_q <= 1'b1;
      end
      f_acc_q <= f_acc;
      if (f_strobe) begin
        f_str_q <= f_str_q + 3'd1;
        if (!(reg_re_o == f_read_q && reg_addr_o == f_addr_q && (f_read_q || reg_wdata_o == f_data_q)))
          f_kind_ok_q <= 1'b0;
      end
      f_re_q <= reg_re_o;
      if (f_re_q) f_rdata_q <= reg_rdata_i;
    end
  end

  // The pin contract.
  always @(posedge clk_i) begin
    if (rst_ni) begin
      assume (emif_oe_ni || emif_we_ni);
      // An access stays as it began (kind, address, data) until it ends, which is no sooner than
      // 6 clocks after it began and once the master has seen wait_o low (in the last clock).
      if (f_open_q && f_access) assume (!emif_oe_ni == f_read_q && emif_a_i == f_addr_q && emif_d_i == f_data_q);
`ifdef NF_SELFCHECK_EMIF_BRIDGE
      if (f_open_q && f_len_q < 8'd2) assume (f_access);
`else
      if (f_open_q && (f_len_q < 8'd6 || f_wait_q)) assume (f_access);
`endif
      // 3 idle clocks between accesses (strobes and ce_n high), and none in the clocks after reset.
      if (!f_open_q && f_idle_q < 8'd3) assume (!f_access);
    end else begin
      assume (!f_access);
    end
  end

  // What the bridge promises.
  always @(posedge clk_i) begin
    if (rst_ni) begin
      // Never a register strobe without an access; at most one per access.
      assert (f_acc_q == f_str_q || f_acc_q == f_str_q + 3'd1);
      if (f_strobe) assert (f_acc_q == f_str_q + 3'd1);
      // Exactly one per access, of its kind, with its address and write data: every access that
      // ends has had its strobe.
      if (f_open_q && !f_access) assert (f_acc_q == f_str_q && f_kind_ok_q);
      // Induction strengthening: between accesses every one has had its strobe; an access has its
      // strobe from its fourth clock on (the synchronizer's two clocks, the decode, the strobe).
      if (!f_open_q) assert (f_acc_q == f_str_q);
      if (f_open_q && f_len_q >= 8'd4) assert (f_acc_q == f_str_q && f_kind_ok_q);
      if (f_open_q && f_len_q >= 8'd1 && f_len_q < 8'd3) assert (f_acc_q == f_str_q + 3'd1);
      // A read's data is on the pins, driven, when the master can first see wait_o low.
      if (f_open_q && f_access && f_read_q && f_len_q >= 8'd6 && !emif_wait_o)
        assert (emif_d_oe_o && emif_d_o == f_rdata_q);
    end
  end
`endif

endmodule
`default_nettype wire
