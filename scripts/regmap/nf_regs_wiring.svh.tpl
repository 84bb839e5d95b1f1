// Generated from ${source} by ${script}: do not edit.
// The register fields in the FPGA top (included in nf_top's body): one net per nf_regs port,
// named as the port without its _i / _o (a block with instances: instance k at [k * W +: W],
// nf_regmap_pkg's <B>_<R>[_<F>]_WIDTH), and nf_regs on the bus nets rst_n, reg_we, reg_re,
// reg_addr, reg_wdata, reg_rdata, which the top declares.

${decls}

  nf_regs u_regs (
${conns}
  );
