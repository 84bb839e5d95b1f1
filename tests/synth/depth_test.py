#!/usr/bin/env python3
"""synth.depth_walker: nf_synth_report.py's xc7 logic-depth walker (logic_depth()) on small
hand-made `write_json` netlists with known answers.

    depth_test.py --script constraints/synth/nf_synth_report.py

Each case builds a netlist of xc7 primitives (FDRE/FDCE, LUTn, CARRY4, MUXF7, INV, RAM32X1D,
DSP48E1, RAMB18E1) the way synth_xilinx writes them and checks the worst register-to-register path (weighted
depth, the LUT / CARRY4 / MUXF / DSP cells on it, start and end names), and that flops break paths,
ports and asynchronous resets are not register-to-register paths, LUTRAM reads are timed through, and a
DSP48E1 or RAMB18E1 adds its own delay before / after its registers (a DSP48E1 through it when
it has none)."""

import argparse
import importlib.util
import sys


class Net:
    """A netlist under construction: cells and named nets of one top module `t`."""

    def __init__(self):
        self.next_bit = 2
        self.cells, self.netnames = {}, {}
        self.ports = {"clk_i": {"direction": "input", "bits": [self.bit()]}}
        self.clk = self.ports["clk_i"]["bits"][0]

    def bit(self):
        self.next_bit += 1
        return self.next_bit

    def cell(self, ctype, dirs, conn):
        self.cells[f"$abc${len(self.cells)}"] = {"hide_name": 1, "type": ctype, "port_directions": dirs,
                                                  "connections": conn, "parameters": {}, "attributes": {}}

    def name(self, bit, *names):
        for n in names:
            self.netnames[n] = {"hide_name": 0, "bits": [bit], "attributes": {}}

    def ff(self, d, name, pin="D", ctype="FDRE"):
        """A flop whose `pin` (D, CE, R, CLR) is driven by d; returns its Q bit, named `name`."""
        q = self.bit()
        conn = {"C": [self.clk], "D": ["0"], "CE": ["1"], "R" if ctype == "FDRE" else "CLR": ["0"], "Q": [q]}
        conn[pin] = [d]
        self.cell(ctype, {p: "output" if p == "Q" else "input" for p in conn}, conn)
        self.name(q, name)
        return q

    def lut(self, *ins):
        o = self.bit()
        conn = {f"I{k}": [b] for k, b in enumerate(ins)}
        conn["O"] = [o]
        self.cell(f"LUT{len(ins)}", {p: "output" if p == "O" else "input" for p in conn}, conn)
        return o

    def luts(self, src, n):
        for _ in range(n):
            src = self.lut(src, "0")
        return src

    def carry4(self, ci=None, s0=None):
        """A CARRY4 entered through CI or S[0]; returns (CO[3], O[1])."""
        co, o = [self.bit() for _ in range(4)], [self.bit() for _ in range(4)]
        conn = {"CI": [ci if ci is not None else "0"], "CYINIT": ["0"], "DI": ["0"] * 4,
                "S": [s0 if s0 is not None else "0", "0", "0", "0"], "CO": co, "O": o}
        self.cell("CARRY4", {p: "output" if p in ("CO", "O") else "input" for p in conn}, conn)
        return co[3], o[1]

    def muxf7(self, i0):
        o = self.bit()
        conn = {"I0": [i0], "I1": ["0"], "S": ["0"], "O": [o]}
        self.cell("MUXF7", {"I0": "input", "I1": "input", "S": "input", "O": "output"}, conn)
        return o

    def inv(self, i):
        o = self.bit()
        self.cell("INV", {"I": "input", "O": "output"}, {"I": [i], "O": [o]})
        return o

    def lutram(self, addr, d):
        """RAM32X1D written with d, read (DPO) at address bit 0 = addr; returns DPO."""
        dpo, spo = self.bit(), self.bit()
        conn = {"WCLK": [self.clk], "WE": ["1"], "D": [d], "A0": ["0"], "A1": ["0"], "A2": ["0"], "A3": ["0"],
                "A4": ["0"], "DPRA0": [addr], "DPRA1": ["0"], "DPRA2": ["0"], "DPRA3": ["0"], "DPRA4": ["0"],
                "DPO": [dpo], "SPO": [spo]}
        self.cell("RAM32X1D", {p: "output" if p in ("DPO", "SPO") else "input" for p in conn}, conn)
        return dpo

    def dsp(self, a, mreg, c="0"):
        """DSP48E1 multiplying A (bit 0 = a) by B and adding C (bit 0 = c), its M register on or off
        (A/B/C/P registers off); returns P[0]."""
        p = [self.bit() for _ in range(48)]
        conn = {"CLK": [self.clk], "A": [a] + ["0"] * 29, "B": ["0"] * 18, "C": [c] + ["0"] * 47,
                "CEM": ["1"], "RSTM": ["0"], "OPMODE": ["1", "0", "1", "0", "0", "0", "0"], "P": p}
        self.cell("DSP48E1", {q: "output" if q == "P" else "input" for q in conn}, conn)
        zero = "0" * 32
        self.cells[list(self.cells)[-1]]["parameters"] = {
            "AREG": zero, "BREG": zero, "CREG": zero, "DREG": zero, "ADREG": zero, "PREG": zero,
            "MREG": "1" if mreg else zero, "USE_MULT": "MULTIPLY", "USE_DPORT": "FALSE"}
        self.netnames["u_m.prod"] = {"hide_name": 0, "bits": p, "attributes": {}}
        return p[0]

    def ramb(self, addr, doa_reg):
        """RAMB18E1 read at ADDRARDADDR bit 0 = addr; returns DOADO[0]."""
        do = [self.bit() for _ in range(16)]
        conn = {"CLKARDCLK": [self.clk], "CLKBWRCLK": [self.clk], "ENARDEN": ["1"], "WEA": ["0", "0"],
                "ADDRARDADDR": [addr] + ["0"] * 13, "DIADI": ["0"] * 16, "DOADO": do}
        self.cell("RAMB18E1", {q: "output" if q == "DOADO" else "input" for q in conn}, conn)
        self.cells[list(self.cells)[-1]]["parameters"] = {"DOA_REG": "1" if doa_reg else "0" * 32}
        self.netnames["u_ram.rdata"] = {"hide_name": 0, "bits": do, "attributes": {}}
        return do[0]

    def port(self, name, direction, bit=None):
        bit = self.bit() if bit is None else bit
        self.ports[name] = {"direction": direction, "bits": [bit]}
        return bit

    def json(self):
        return {"creator": "depth_test", "modules": {
            "FDRE": {"attributes": {"blackbox": "00000000000000000000000000000001"}, "ports": {}, "cells": {}},
            "t": {"attributes": {"top": "00000000000000000000000000000001"}, "ports": self.ports,
                  "cells": self.cells, "netnames": self.netnames}}}


def base():
    """Paths whose answers the cases below rely on:
    A  r0 -> LUT -> LUT -> CARRY4 (S) -> CARRY4 (CI) -> MUXF7 -> r2.D   weighted 1+1+1+0.25+0.5 = 3.75,
                                                                         5 cells
    B  r1 -> 4 LUT -> r3.CE                                              weighted 4, 4 cells
    C  r0 -> 3 LUT -> ra.D, ra -> 3 LUT -> rb.D                          3 each: 6 if flops did not break
    D  in:a_i -> 6 LUT -> r4.D                                           6, but from a port
    E  r0 -> 7 LUT -> INV -> FDCE.CLR                                    7, but asynchronous
    F  r3 -> 5 LUT -> out:y_o                                            5, but to a port"""
    n = Net()
    r0 = n.ff("0", "u_a.r0_q")
    r1 = n.ff("0", "u_b.cnt_q")
    n.name(r1, "cnt_o", "u_b.cnt_o", "cnt_b", "u_c.u_d.cnt_i")  # the deepest non-port alias wins
    co, _ = n.carry4(s0=n.luts(r0, 2))
    _, o1 = n.carry4(ci=co)
    n.ff(n.muxf7(o1), "r2_q")
    r3 = n.ff(n.luts(r1, 4), "u_b.r3_q", pin="CE")
    ra = n.ff(n.luts(r0, 3), "ra_q")
    n.ff(n.luts(ra, 3), "rb_q")
    n.ff(n.luts(n.port("a_i", "input"), 6), "r4_q")
    n.ff(n.inv(n.luts(r0, 7)), "r5_q", pin="CLR", ctype="FDCE")
    n.port("y_o", "output", n.luts(r3, 5))
    return n


def check(name, got, want, failures):
    if got != want:
        failures.append(f"{name}: got {got!r}, want {want!r}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--script", required=True)
    args = ap.parse_args()
    spec = importlib.util.spec_from_file_location("nf_synth_report", args.script)
    rep = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(rep)
    failures = []

    # 1: B is the worst register-to-register path: flops break C, ports and CLR are not reg-to-reg.
    d = rep.logic_depth(base().json())
    r = d["reg_to_reg"]
    check("base depth", (r["depth"], r["lut"], r["carry4"], r["muxf"]), (4.0, 4, 0, 0), failures)
    check("base start/end", (r["start"], r["end"], r["end_pin"]), ("u_b.cnt_q", "u_b.r3_q", "CE"), failures)
    check("base in_to_reg", (d["in_to_reg"]["depth"], d["in_to_reg"]["start"], d["in_to_reg"]["end"]),
          (6.0, "in:a_i", "r4_q"), failures)
    check("base reg_to_out", (d["reg_to_out"]["depth"], d["reg_to_out"]["start"], d["reg_to_out"]["end"]),
          (5.0, "u_b.r3_q", "out:y_o"), failures)
    check("base in_to_out", d["in_to_out"], None, failures)
    check("base unmodelled/loops", (d["unmodelled"], d["loops"]), ([], 0), failures)

    # 2: with one unit per cell (weights that ignore the fast carry chain) A wins instead.
    unit = {"CARRY4_CI": 1.0, "MUXF7": 1.0, "MUXF8": 1.0}
    r = rep.logic_depth(base().json(), "t", weights=unit)["reg_to_reg"]
    check("unit weights", (r["depth"], r["lut"], r["carry4"], r["muxf"], r["start"], r["end"]),
          (5.0, 2, 2, 1, "u_a.r0_q", "r2_q"), failures)
    check("unit weights cells", r["cells"], "LUT LUT CARRY4 CARRY4_CI MUXF7", failures)

    # 3: a LUTRAM read address path: r7 -> 2 LUT -> DPRA0 -> DPO (a LUT level) -> 2 LUT -> r8.D = 5;
    #    its write data (r7 -> 1 LUT -> D) ends at the RAM like a flop's D.
    n = base()
    r7 = n.ff("0", "r7_q")
    dpo = n.lutram(n.luts(r7, 2), n.luts(r7, 1))
    n.name(dpo, "u_mem.rd_w")
    n.ff(n.luts(dpo, 2), "r8_q")
    r = rep.logic_depth(n.json())["reg_to_reg"]
    check("lutram read", (r["depth"], r["lut"], r["start"], r["end"]), (5.0, 5, "r7_q", "r8_q"), failures)

    # 4: a combinational loop is reported, not walked forever; an unknown cell breaks paths.
    n = base()
    a = n.bit()
    b = n.lut(a, "0")
    n.cell("LUT1", {"I0": "input", "O": "output"}, {"I0": [b], "O": [a]})
    n.cell("FOO", {"I": "input", "O": "output"}, {"I": [n.luts(n.ff("0", "r9_q"), 9)], "O": [n.bit()]})
    d = rep.logic_depth(n.json())
    check("loop", d["loops"] > 0, True, failures)
    check("unknown cell", (d["unmodelled"], d["reg_to_reg"]["depth"], d["reg_to_reg"]["end"]),
          (["FOO"], 9.0, "FOO $abc$" + str(len(n.cells) - 1)), failures)

    # 5: DSP48E1 with its M register: r10 -> LUT -> A then 1.416 ns to M (2.25 levels at 0.6 ns,
    #    quarter-rounded) = 3.25 < 4; M -> P 1.671 ns (2.75) -> 2 LUT -> r11.D = 4.75 > 4 (B).
    n = base()
    n.ff(n.luts(n.dsp(n.luts(n.ff("0", "r10_q"), 1), mreg=True), 2), "r11_q")
    r = rep.logic_depth(n.json())["reg_to_reg"]
    check("dsp mreg", (r["depth"], r["lut"], r["dsp"], r["start"], r["start_cell"], r["end"]),
          (4.75, 2, 1, "u_m.prod[0]", "DSP48E1", "r11_q"), failures)
    check("dsp mreg cells", r["cells"], "DSP48E1 LUT LUT", failures)
    n = base()
    n.dsp(n.luts(n.ff("0", "r10_q"), 2), mreg=True)      # 2 + 2.25 = 4.25: ends at A
    r = rep.logic_depth(n.json())["reg_to_reg"]
    check("dsp input", (r["depth"], r["lut"], r["dsp"], r["end"], r["end_pin"], r["end_cell"]),
          (4.25, 2, 1, "u_m.prod[0]", "A", "DSP48E1"), failures)

    # 6: DSP48E1 without registers is combinational: r10 -> A -> P (2.823 ns, 4.75) -> LUT -> r11.
    n = base()
    n.ff(n.luts(n.dsp(n.ff("0", "r10_q"), mreg=False), 1), "r11_q")
    r = rep.logic_depth(n.json())["reg_to_reg"]
    check("dsp comb", (r["depth"], r["lut"], r["dsp"], r["start"], r["end"]),
          (5.75, 1, 1, "r10_q", "r11_q"), failures)

    # 7: the same through C (C -> P 1.325 ns, 2.25): r14 -> 3 LUT -> C -> P -> LUT -> r15 = 6.25;
    #    the DSP48E1's C is data, not a clock (a flop's C is).
    n = base()
    n.ff(n.luts(n.dsp("0", mreg=False, c=n.luts(n.ff("0", "r14_q"), 3)), 1), "r15_q")
    r = rep.logic_depth(n.json())["reg_to_reg"]
    check("dsp C", (r["depth"], r["lut"], r["dsp"], r["start"], r["end"]), (6.25, 4, 1, "r14_q", "r15_q"),
          failures)

    # 8: RAMB18E1 without its output register: clock to DO 2.454 ns (4 levels) -> LUT -> r13 = 5;
    #    with it 0.882 ns (1.5) -> 2.5 < 4 (B); r12 -> LUT -> ADDR (0.566 ns, 1) = 2 either way.
    for doa_reg, want in ((False, (5.0, 1, 1, "u_ram.rdata[0]", "RAMB18E1", "RAMB18E1 LUT")),
                          (True, (4.0, 4, 0, "u_b.cnt_q", "FDRE", "LUT LUT LUT LUT"))):
        n = base()
        n.ff(n.lut(n.ramb(n.lut(n.ff("0", "r12_q"), "0"), doa_reg), "0"), "r13_q")
        r = rep.logic_depth(n.json())["reg_to_reg"]
        check(f"ramb DOA_REG={int(doa_reg)}", (r["depth"], r["lut"], r["bram"], r["start"], r["start_cell"],
                                               r["cells"]), want, failures)

    for f in failures:
        print("FAIL", f)
    print(f"depth_test: 8 cases, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
