// Generated from ${source} by ${script}: do not edit.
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
${ports}
);

${decls}

${inputs}

  always_comb begin
${comb_def}
    if (reg_we_i) begin
${comb_we}
    end
    if (reg_re_i) begin
${comb_re}
    end
${comb_set}
    if (reg_re_i) begin
      case (reg_addr_i)  // distinct constant addresses
${read_items}
        default: rdata_d = 16'h0;
      endcase
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
${ff_reset}
    end else begin
${ff_next}
    end
  end

${assigns}
  assign reg_rdata_o = rdata_q;
${formal}
endmodule

`default_nettype wire
