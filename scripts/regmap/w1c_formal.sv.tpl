
`ifdef FORMAL
  // Properties (docs/formal.md): proven for all time by formal.regs (Yosys, k-induction; the
  // top is Verilated without them, for the virtual platform's speed). For each w1c register:
  // f_*_q its value in the last clock, f_*_clr the bits written 1 to its address then,
  // f_*_set its set input then (within its mask).
  // NF_SELFCHECK_REGS claims no bit is ever cleared, which must fail.
${decls}

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
${resets}
    end else begin
${nexts}
    end
  end

  always @(posedge clk_i) begin
    if (rst_ni) begin
      // A pending bit stays until written back with a 1 (a set in that clock wins); a bit
      // rises only with its set input, and always then; bits outside the mask stay 0.
${asserts}
    end
  end
`endif
