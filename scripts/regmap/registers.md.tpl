# Register map

Generated from `${source}` by `${script}`: do not edit; change the json and run
`cmake --build --preset ci --target registers_doc` (CTest `regmap.docs_current` checks it).

${description}

C++: `dsp/hal/registers.hpp` (namespace `nf::dsp::hal::reg`, e.g. `reg::uart::addr(reg::uart::Port::kIncl, reg::uart::kFrameData)`, `reg::uart::ctrl::kFrameEn`) and the register-file model `sim/register_file.hpp` (namespace `nf::sim::regfile`: what nf_regs keeps, for the FPGA models to plug their blocks into). SystemVerilog: package `nf_regmap_pkg`, the decode module `nf_regs` and the top's wiring `nf_regs_wiring.svh` (generated into the build tree; committed copies in `rtl/top/generated/` for the vendor flow).

## Access kinds

| Kind | Meaning |
|---|---|
${access_kinds}

## Wide registers

${wide_registers}

Unmapped addresses read 0. Bits outside a register's fields read 0 and are not stored; so do the bits above N of a register without fields that has `"bits": "N:0"` (its port is N + 1 bits wide: `nf_regmap_pkg::<BLOCK>_<REGISTER>_BITS`, C++ `k<Register>Mask`).

## Hardware side (`nf_regs`)

The bus side is `reg_we_i` / `reg_re_i` (one-clock strobes in the FPGA clock domain), `reg_addr_i[11:0]` (word address), `reg_wdata_i[15:0]`; `reg_rdata_o[15:0]` is registered: valid the clock after `reg_re_i`, held until the next read. One port per field, or per register without fields, and per block: `<block>_<register>[_<field>]_<kind>`, e.g. `uart_ctrl_parity_q_o`, `pwm_status_fault_latched_i`. A block with instances has them side by side in each port, instance k (`nf_regmap_pkg::<BLOCK>_<INSTANCE>_IDX`) at `[k * W +: W]`, W the field's width (`nf_regmap_pkg::<BLOCK>_<REGISTER>[_<FIELD>]_WIDTH`). `nf_regs_wiring.svh` declares one net per port (the port's name without `_i` / `_o`) and instantiates `nf_regs` on them.

| Kind | Ports | Timing |
|---|---|---|
| rw | `_q_o` per field (32-bit: `[31:0]`; with `bits`: `[N:0]`) | each written word takes effect the clock after its write |
| rws | `_q_o`, `_we_o` | `_we_o` is high for one clock, the first clock `_q_o` holds the new value |
| ro | `_i` per field (32-bit: `[31:0]`) | sampled by the read; a low-word read of a 32-bit one captures `[31:16]` for the high-word read |
| rc | `_i` per field, `_re_o` | `_re_o` (the pop) is high in the clock of `reg_re_i`, while `_i` (the FIFO's head) is captured: one pop per bus read |
| wo | `_wdata_o`, `_we_o` | the clock after the write, for one clock |
| wp | `_pulse_o` per field | the bits written 1, the clock after the write, for one clock |
| w1c | `_set_i[15:0]`, `_q_o[15:0]`, the whole word (fields: `nf_regmap_pkg::<BLOCK>_<REGISTER>_<FIELD>_LSB` and `_MASK`) | sticky; a 1 written clears the bit, a set in the same clock wins |

An ro register with `read_strobe` also has `_re_o`, high in the clock of the read of its (low) word: enc.position's captures phase and magnitude in the top.
${blocks}
