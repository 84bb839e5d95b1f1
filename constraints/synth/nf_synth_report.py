#!/usr/bin/env python3
"""Synthesis resource report for the RTL blocks registered with nf_rtl_block() (cmake/NfRtl.cmake).

  nf_synth_report.py block --name N --top T --workdir D --out N.json SOURCES...
      Yosys synth_xilinx -family xc7 (cell counts: LUT, FF, CARRY4, DSP48E1, BRAM, SRL, MUXF);
      Yosys synth_ice40 of the block alone (SB_LUT4, SB_DFF*), and synth_ice40 + nextpnr-ice40
      --hx8k of the block inside a measurement shell for an Fmax estimate.
      The xc7 netlist is also walked for its logic depth (logic_depth(): the longest
      register-to-register path in weighted LUT levels, with its start and end flop).
  nf_synth_report.py depth XC7_NETLIST.json [--top T]
      Prints logic_depth() of a `write_json` netlist of synth_xilinx (e.g. a block's
      <workdir>/xc7.json) without running any tool.
  nf_synth_report.py doc --out docs/resources.md N1.json N2.json ...
      Writes the whole report from every block's JSON (regenerated as a whole, never edited).

The measurement shell exists because a block has more ports than an HX8K package has pins: every
non-clock input is fed from a shift register clocked by clk_i (one pin in), every output is captured
into a register that shifts out (one pin out). The block's input paths thus start at flops and its
output paths end at flops, as they do inside the FPGA top.
"""
import argparse
import json
import pathlib
import re
import subprocess
import sys
import textwrap

CLOCK, RESET = "clk_i", "rst_ni"


def run(cmd, log_path, allow_fail=False):
    with open(log_path, "w") as log:
        res = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, text=True)
    if res.returncode != 0 and not allow_fail:
        sys.stderr.write(f"nf_synth_report: {' '.join(cmd[:2])} failed, see {log_path}\n")
        sys.exit(1)
    return res.returncode


# nextpnr's message when the design needs more logic cells (or other BELs) than the part has.
HX8K_CELLS = 7680
HX8K_RAMS = 32  # SB_RAM40_4K block RAMs (4 kbit each)
NO_FIT = re.compile(r"Unable to place cell|no BELs remaining|Design uses more|not enough", re.IGNORECASE)


def source_name(path, root):
    """A source's path relative to the tree; a generated file (in the build tree or elsewhere) by
    its name only."""
    p, r = pathlib.Path(path).resolve(), pathlib.Path(root).resolve()
    try:
        rel = p.relative_to(r)
    except ValueError:
        return f"{p.name} (generated)"
    return f"{p.name} (generated)" if rel.parts[0].startswith("build") else str(rel)


def yosys(script, log_path):
    run(["yosys", "-q", "-p", script], log_path)


def cell_counts(stat_path):
    with open(stat_path) as f:
        return json.load(f)["design"]["num_cells_by_type"]


def sum_cells(cells, pattern):
    return sum(n for c, n in cells.items() if re.fullmatch(pattern, c))


def critical_endpoint(rep):
    """The signal at the end of the worst clk_i-to-clk_i path, as a readable instance path."""
    best = None
    for p in rep.get("critical_paths", []):
        if not p["from"].startswith("posedge") or not p["to"].startswith("posedge") or not p["path"]:
            continue
        total = sum(step["delay"] for step in p["path"])
        if best is None or total > best[0]:
            best = (total, p["path"][-1]["to"]["cell"])
    if best is None:
        return None
    # nextpnr names a cell after a net plus the mapping suffixes: keep the design's part.
    return re.split(r"_SB_|\$", best[1])[0]


# ---------------------------------------------------------------------------------------------
# xc7 logic depth: the longest register-to-register path in cells of the synth_xilinx netlist.
#
# Yosys 0.23's `ltp -noff` walks through FDRE/FDCE/FDPE/FDSE (it only knows Yosys' internal flop
# types), so the walk is done here on the `write_json` netlist. A path starts at a sequential
# cell's output (or a top input port) and ends at a sequential cell's synchronous input (or a top
# output port); every combinational cell on the way adds its weight, in LUT levels. The weights
# follow the Artix-7 cell delays that Yosys itself carries in share/xilinx/cells_sim.v (specify
# blocks, from prjxray-db): a LUT is 0.13..0.64 ns plus a general-routing net; a carry chain is
# entered through S/DI/CYINIT in 0.34..0.64 ns (about one LUT level) and then hops CI->CO[3] in
# 0.11 ns over dedicated routing (a quarter level per further CARRY4); MUXF7 adds 0.22..0.30 ns
# and MUXF8 0.09..0.27 ns after the LUTs they combine, over dedicated wires.
DEPTH_WEIGHTS = {"LUT": 1.0, "CARRY4": 1.0, "CARRY4_CI": 0.25, "MUXF7": 0.5, "MUXF8": 0.25}
# A DSP48E1's own delays (cells_sim.v: setup before its first register, clock to P after its last
# one, or input to P when it has none) in the same units: one level taken as 0.6 ns, a LUT plus a
# short net on Artix-7 -1 (an assumption: cells_sim.v has no net delays), in quarter levels.
DSP_PS_PER_LEVEL = 600

# Blocks that close 100 MHz with wide margin on the iCE40 estimate: their xc7 depth is the report's
# reference for "shallow enough for 100 MHz".
DEPTH_REFERENCE = ("uart_tx", "emif_bridge")

_FF = re.compile(r"FD(RE|SE|CE|PE)(_1)?")
_MEM = re.compile(r"(SRL16E|SRLC16E|SRLC32E|RAM\d+X\d+[SD](_1)?|RAM(32|64)M(16|8)?)")
_BLOCK = re.compile(r"(RAMB18E1|RAMB36E1|FIFO18E1|FIFO36E1|DSP48E1)")
_FREE = {"INV", "BUFG", "BUFGCTRL", "BUFH", "IBUF", "OBUF", "VCC", "GND"}  # weight 0, pass-through
_CLOCK_PINS = re.compile(r"CLK|WCLK|CLKARDCLK|CLKBWRCLK|REGCLKARDRCLK|REGCLKB|RDCLK|WRCLK")  # and a flop's C
_ASYNC_PINS = {"CLR", "PRE"}  # FDCE/FDPE asynchronous reset: a recovery check, not a data path


def _bit_names(module):
    """Net bit -> readable name: among the non-hidden aliases, one that is not a port (_i/_o/_ni:
    the ports a register leaves or enters a module by), then the deepest (where it is declared,
    not the parent's wire), then the shortest."""
    best = {}
    for name, net in module.get("netnames", {}).items():
        if net.get("hide_name"):
            continue
        bits = net["bits"]
        port = re.search(r"_(i|o|ni|no)$", name) is not None
        for k, bit in enumerate(bits):
            if not isinstance(bit, int):
                continue
            label = f"{name}[{k}]" if len(bits) > 1 else name
            key = (port, -name.count("."), len(name), name)
            if bit not in best or key < best[bit][0]:
                best[bit] = (key, label)
    return {bit: label for bit, (key, label) in best.items()}


def _carry4_arcs(conn):
    """CARRY4 input bit -> output bits it reaches, with whether the arc enters via CI."""
    arcs = []
    for i in range(4):
        outs = [conn["CO"][i]] if "CO" in conn else []
        outs += [conn["O"][i]] if "O" in conn else []
        for pin in ("S", "DI"):
            for j in range(i + 1):
                if pin in conn and j < len(conn[pin]):
                    arcs += [(conn[pin][j], o, "CARRY4") for o in outs]
        for pin, kind in (("CYINIT", "CARRY4"), ("CI", "CARRY4_CI")):
            if pin in conn:
                arcs += [(conn[pin][0], o, kind) for o in outs]
    return arcs


def _param(cell, name, default):
    """A cell parameter as Yosys' write_json gives it: an int as a bit string, a string as is."""
    v = cell.get("parameters", {}).get(name)
    if v is None:
        return default
    v = str(v)
    if isinstance(default, int):
        return int(v, 2) if v and set(v) <= {"0", "1"} else default
    return v.rstrip()


def _dsp48e1_timing(cell):
    """The DSP48E1's timing as Yosys' cells_sim.v gives it to abc9 (prjxray-db figures, ps):
    {input: ("setup", ps before its first register) or ("comb", {output: ps})} and
    {output: ps after the clock} for P / PCOUT when any register is used."""
    g = {k: _param(cell, k, 0) for k in ("AREG", "BREG", "CREG", "DREG", "ADREG", "MREG", "PREG")}
    mult = _param(cell, "USE_MULT", "MULTIPLY")
    dport = _param(cell, "USE_DPORT", "FALSE")
    patdet = _param(cell, "USE_PATTERN_DETECT", "NO_PATDET") != "NO_PATDET"
    m, md, nm = (mult == "MULTIPLY" and dport == "FALSE", mult == "MULTIPLY" and dport == "TRUE",
                 mult == "NONE" and dport == "FALSE")
    p_reg = g["PREG"] != 0

    def first(*cases):
        return next((v for c, v in cases if c), 0)

    req = {
        "A": first((g["AREG"], 254), (m and g["MREG"], 1416), (m and p_reg, 3030 if patdet else 2739),
                   (md and g["MREG"], 2400), (md and g["ADREG"], 1283), (md and p_reg, 3723),
                   (nm and p_reg, 1730 if patdet else 1441)),
        "B": first((g["BREG"], 324), (g["MREG"], 1285), ((m or md) and p_reg, 2898 if patdet else 2608),
                   (nm and p_reg, 1718 if patdet else 1428)),
        "C": first((g["CREG"], 168), (p_reg, 1534 if patdet else 1244)),
        "D": first((md and g["DREG"], 248), (md and g["ADREG"], 1195), (md and g["MREG"], 2310),
                   (md and p_reg, 3925 if patdet else 3635)),
        "PCIN": 1315 if patdet else 1025,
    }
    comb = {
        "A": first((m, (2823, 2970)), (md, (3806, 3954)), (nm, (1523, 1671))),
        "B": first((m or md, (2690, 2838)), (nm, (1509, 1658))),
        "C": (1325, 1474),
        "D": first((md, (3717, 3700))),
        "PCIN": (1107, 1255),
    }
    is_comb = {"A": not (p_reg or g["MREG"] or g["AREG"] or g["ADREG"]),
               "B": not (p_reg or g["MREG"] or g["BREG"]),
               "C": not (p_reg or g["CREG"]),
               "D": not (p_reg or g["MREG"] or g["ADREG"] or g["DREG"]),
               "PCIN": not p_reg}
    inputs = {}
    for pin in req:
        if is_comb[pin] and comb[pin]:
            inputs[pin] = ("comb", {"P": comb[pin][0], "PCOUT": comb[pin][1]})
        else:
            inputs[pin] = ("setup", req[pin])
    arrival = {}
    if any(g.values()):
        arrival["P"] = first((p_reg, 329), ((m or md) and g["CREG"], 1687), ((m or md) and g["MREG"], 1671),
                             (m and g["AREG"], 2952), (md and g["AREG"], 3935), (md and g["DREG"], 3908),
                             (md and g["ADREG"], 2958), ((m or md) and g["BREG"], 2813),
                             (nm and g["CREG"], 1687), (nm and g["AREG"], 1632), (nm and g["BREG"], 1616))
        arrival["PCOUT"] = arrival["P"] + (106 if p_reg else 148)
    return inputs, arrival


def _ramb_timing(cell):
    """RAMB18E1 / RAMB36E1 timing from cells_sim.v (prjxray-db, ps): setup per input pin (by
    prefix) and clock to DO: 2.45 ns without the output register (DOx_REG = 0), 0.88 ns with it."""
    setup = (("ADDR", 566), ("WE", 532), ("REGCE", 360), ("RSTREG", 342), ("DI", 737))
    inputs = {p: ("setup", next((ps for pre, ps in setup if p.startswith(pre)), 0))
              for p, d in cell.get("port_directions", {}).items() if d == "input"}
    arrival = {}
    for p, d in cell.get("port_directions", {}).items():
        if d == "output" and p.startswith("DO"):
            port = "B" if p in ("DOBDO", "DOPBDOP") else "A"
            arrival[p] = 882 if _param(cell, f"DO{port}_REG", 0) else 2454
    return inputs, arrival


def logic_depth(netlist, top=None, weights=None):
    """The longest paths of a synth_xilinx `write_json` netlist, in weighted LUT levels.

    Returns {"reg_to_reg", "in_to_reg", "reg_to_out", "in_to_out"}: each None or a dict with depth
    (weighted), lut / carry4 / muxf / dsp / bram (cells of each kind on the path, a DSP48E1 or
    RAMB counted when its own delay is), start, end (design names: a flop by its output net, a port as
    `in:name[k]` / `out:name[k]`), start_cell / end_cell (cell types, None for a port),
    end_pin, cells (the weighted arcs in order, CARRY4_CI = one more CARRY4 on a chain); plus
    "unmodelled"
    (cell types treated as path breaks for lack of a model) and "loops" (net bits on
    combinational loops, left out)."""
    w = dict(DEPTH_WEIGHTS, **(weights or {}))
    mods = netlist["modules"]
    if top is None:
        top = next(n for n, m in mods.items() if int(str(m.get("attributes", {}).get("top", "0")), 2))
    mod = mods[top]
    names = _bit_names(mod)

    arcs = {}        # sink bit -> [(source bit, weight, kind)]
    starts = {}      # bit -> (start label, depth already spent at the start, a DSP48E1's output)
    ends = []        # (bit, end label, pin, depth still to go after the pin, a DSP48E1's input)
    unmodelled = set()

    def add(src, dst, kind, weight=None):
        if isinstance(src, int) and isinstance(dst, int):
            arcs.setdefault(dst, []).append((src, w.get(kind, 0.0) if weight is None else weight, kind))

    def levels(ps):
        return round(ps / DSP_PS_PER_LEVEL * 4) / 4

    for pname, port in mod.get("ports", {}).items():
        bits = port["bits"]
        for k, bit in enumerate(bits):
            label = f"{pname}[{k}]" if len(bits) > 1 else pname
            if not isinstance(bit, int):
                continue
            if port["direction"] in ("input", "inout"):
                starts[bit] = ("in:" + label, 0.0, None)
            if port["direction"] in ("output", "inout"):
                ends.append((bit, "out:" + label, None, 0.0, None))

    for cname, cell in mod.get("cells", {}).items():
        ctype, conn = cell["type"], cell["connections"]
        dirs = cell.get("port_directions", {})
        ins = [p for p in conn if dirs.get(p) == "input"]
        out_pins = [p for p in conn if dirs.get(p) == "output"]
        outs = [b for p in out_pins for b in conn[p]]
        if re.fullmatch(r"LUT[1-6]", ctype) or ctype in ("MUXF7", "MUXF8") or ctype in _FREE:
            kind = "LUT" if ctype.startswith("LUT") else ctype
            for p in ins:
                for b in conn[p]:
                    for o in outs:
                        add(b, o, kind)
            continue
        if ctype == "CARRY4":
            for src, dst, kind in _carry4_arcs(conn):
                add(src, dst, kind)
            continue
        mem = _MEM.fullmatch(ctype) is not None
        dsp = ctype == "DSP48E1"
        ramb = ctype in ("RAMB18E1", "RAMB36E1")
        if not (_FF.fullmatch(ctype) or mem or _BLOCK.fullmatch(ctype)):
            unmodelled.add(ctype)
        # A sequential cell: named by its (first named) output net, as the design declares it.
        label = next((names[b] for b in outs if b in names), None)
        if label is None:
            label = cname if not cell.get("hide_name") else f"{ctype} {cname}"
        dsp_in, dsp_out = _dsp48e1_timing(cell) if dsp else _ramb_timing(cell) if ramb else ({}, {})
        for p in out_pins:
            if dsp and p in ("P", "PCOUT") and p not in dsp_out:
                continue  # a DSP48E1 without registers: P only through its input arcs
            init = levels(dsp_out[p]) if p in dsp_out else 0.0
            for b in conn[p]:
                if isinstance(b, int):
                    starts[b] = (label if mem else names.get(b, label), init, ctype)
        for p in ins:
            if _CLOCK_PINS.fullmatch(p) or (p == "C" and _FF.fullmatch(ctype)) or p in _ASYNC_PINS:
                continue
            model = dsp_in.get({"ACIN": "A", "BCIN": "B"}.get(p, p) if dsp else p)
            if model and model[0] == "comb":
                for b in conn[p]:
                    for q, ps in model[1].items():
                        for o in conn.get(q, []):
                            add(b, o, "DSP48E1", levels(ps))
                continue
            extra = levels(model[1]) if model else 0.0
            for b in conn[p]:
                if isinstance(b, int):
                    ends.append((b, label, p, extra, ctype))
            # LUTRAM / SRL: the read address reaches the data outputs through the LUT.
            if mem and re.match(r"A|DPRA", p):
                for b in conn[p]:
                    for o in outs:
                        add(b, o, "LUT")

    # Longest path over the combinational graph, separately for paths from flops and from ports:
    # best[origin][bit] = (depth, predecessor bit, kind of the arc into bit)
    fanout, indeg = {}, {}
    for dst, lst in arcs.items():
        for src, _, _ in lst:
            fanout.setdefault(src, []).append(dst)
            indeg[dst] = indeg.get(dst, 0) + 1
    nodes = set(arcs) | set(fanout)
    best = {"reg": {}, "in": {}}
    for bit, (label, init, _) in starts.items():
        best["in" if label.startswith("in:") else "reg"][bit] = (init, None, None)
    ready = [b for b in nodes | set(starts) if indeg.get(b, 0) == 0]
    while ready:
        bit = ready.pop()
        for dst in fanout.get(bit, []):
            indeg[dst] -= 1
            if indeg[dst] == 0:
                # A LUTRAM / SRL (or registered DSP48E1) output is a start and the end of its
                # read address (or unregistered input) path: it keeps whichever is longer.
                for origin in best:
                    cand = best[origin].get(dst)
                    for src, wt, kind in arcs[dst]:
                        if src in best[origin] and (cand is None or best[origin][src][0] + wt > cand[0]):
                            cand = (best[origin][src][0] + wt, src, kind)
                    if cand is not None:
                        best[origin][dst] = cand
                ready.append(dst)
    loops = sum(1 for b in nodes if indeg.get(b, 0) > 0)

    def trace(origin, bit):
        counts = {"lut": 0, "carry4": 0, "muxf": 0, "dsp": 0, "bram": 0}
        table, kinds = best[origin], []
        while table[bit][1] is not None:
            kind = table[bit][2]
            kinds.append(kind)
            if kind == "LUT":
                counts["lut"] += 1
            elif kind.startswith("CARRY4"):
                counts["carry4"] += 1
            elif kind.startswith("MUXF"):
                counts["muxf"] += 1
            elif kind == "DSP48E1":
                counts["dsp"] += 1
            bit = table[bit][1]
        return bit, counts, [k for k in reversed(kinds) if w.get(k, 0.0) != 0 or k == "DSP48E1"]

    result = {}
    for key, origin, to_port in (("reg_to_reg", "reg", False), ("in_to_reg", "in", False),
                                 ("reg_to_out", "reg", True), ("in_to_out", "in", True)):
        worst = None
        for bit, label, pin, extra, ctype in ends:
            if label.startswith("out:") != to_port or bit not in best[origin]:
                continue
            d = best[origin][bit][0] + extra
            if worst is None or d > worst[0]:
                worst = (d, bit, label, pin, extra, ctype)
        if worst is None:
            result[key] = None
            continue
        first, counts, kinds = trace(origin, worst[1])
        # A DSP48E1 / RAMB at either end counts when its own delay does.
        label, init, ctype = starts[first]
        for t, spent in ((ctype, init), (worst[5], worst[4])):
            if spent > 0:
                counts["dsp" if t == "DSP48E1" else "bram"] += 1
        kinds = [ctype] * (init > 0) + kinds + [worst[5]] * (worst[4] > 0)
        result[key] = dict(depth=worst[0], **counts, start=label, start_cell=ctype, end=worst[2],
                           end_pin=worst[3], end_cell=worst[5], cells=" ".join(kinds))
    result["unmodelled"] = sorted(unmodelled)
    result["loops"] = loops
    return result


def shell_source(top, ports):
    ins = [(n, len(p["bits"])) for n, p in ports.items() if p["direction"] == "input" and n not in (CLOCK, RESET)]
    outs = [(n, len(p["bits"])) for n, p in ports.items() if p["direction"] == "output"]
    n_in = max(1, sum(w for _, w in ins))
    n_out = max(1, sum(w for _, w in outs))
    lines = ["`default_nettype none",
             "// Generated by nf_synth_report.py: Fmax measurement shell, not part of the design.",
             "module nf_fmax_shell (input wire clk_i, input wire rst_ni, input wire sin_i,",
             "                      input wire load_i, output wire sout_o);",
             f"  reg [{n_in}:0] in_q;",
             f"  reg [{n_out - 1}:0] out_q;",
             f"  wire [{n_out - 1}:0] out_w;",
             "  always @(posedge clk_i) begin",
             f"    in_q <= {{in_q[{n_in - 1}:0], sin_i}};",
             f"    out_q <= load_i ? out_w : {{out_q[{max(n_out - 2, 0)}:0], 1'b0}};" if n_out > 1 else
             "    out_q <= load_i ? out_w : 1'b0;",
             "  end",
             f"  assign sout_o = out_q[{n_out - 1}];",
             f"  {top} dut ("]
    conns, pos = [], 0
    for name, width in ins:
        conns.append(f"    .{name}(in_q[{pos + width - 1}:{pos}])")
        pos += width
    pos = 0
    for name, width in outs:
        conns.append(f"    .{name}(out_w[{pos + width - 1}:{pos}])")
        pos += width
    if CLOCK in ports:
        conns.insert(0, f"    .{CLOCK}(clk_i)")
    if RESET in ports:
        conns.insert(1 if CLOCK in ports else 0, f"    .{RESET}(rst_ni)")
    lines.append(",\n".join(conns))
    lines += ["  );", "endmodule", "`default_nettype wire", ""]
    return "\n".join(lines)


def block(args):
    work = pathlib.Path(args.workdir)
    work.mkdir(parents=True, exist_ok=True)
    files = " ".join([f"-I{pathlib.Path(d).resolve()}" for d in args.include] +
                     [str(pathlib.Path(s).resolve()) for s in args.sources])

    yosys(f"read_verilog -sv {files}; synth_xilinx -family xc7 -flatten -noiopad -top {args.top}; "
          f"tee -q -o {work}/xc7_stat.json stat -json; write_json {work}/xc7.json", work / "xc7.log")
    xc7 = cell_counts(work / "xc7_stat.json")
    with open(work / "xc7.json") as f:
        depth = logic_depth(json.load(f), args.top)

    yosys(f"read_verilog -sv {files}; synth_ice40 -top {args.top}; "
          f"tee -q -o {work}/ice40_stat.json stat -json", work / "ice40_block.log")
    ice = cell_counts(work / "ice40_stat.json")

    # HX8K: 7680 logic cells, each one LUT4 and one DFF, and 32 block RAMs. A block with more of
    # any cannot be placed: no Fmax figure (the report says so), and the shell run is skipped.
    if (sum_cells(ice, r"SB_LUT4") > HX8K_CELLS or sum_cells(ice, r"SB_DFF\w*") > HX8K_CELLS
            or sum_cells(ice, r"SB_RAM40_4K\w*") > HX8K_RAMS):
        return write_result(args, xc7, depth, ice, False, None, None)

    yosys(f"read_verilog -sv {files}; hierarchy -top {args.top}; proc; write_json {work}/ports.json",
          work / "ports.log")
    with open(work / "ports.json") as f:
        ports = json.load(f)["modules"][args.top]["ports"]
    (work / "nf_fmax_shell.v").write_text(shell_source(args.top, ports))
    yosys(f"read_verilog -sv {files} {work}/nf_fmax_shell.v; synth_ice40 -top nf_fmax_shell "
          f"-json {work}/ice40.json", work / "ice40_shell.log")
    rc = run(["nextpnr-ice40", "--hx8k", "--package", "ct256", "--json", str(work / "ice40.json"),
              "--freq", "100", "--pcf-allow-unconstrained", "--seed", "1", "--timing-allow-fail",
              "--report", str(work / "nextpnr_report.json")], work / "nextpnr.log", allow_fail=True)
    fits = True
    if rc != 0:
        # A block larger than the HX8K gets no Fmax figure (the report says so); any other
        # failure of nextpnr is an error.
        log = (work / "nextpnr.log").read_text()
        if not NO_FIT.search(log):
            sys.stderr.write(f"nf_synth_report: nextpnr-ice40 failed, see {work / 'nextpnr.log'}\n")
            sys.exit(1)
        fits, fmax, critical = False, None, None
    else:
        with open(work / "nextpnr_report.json") as f:
            rep = json.load(f)
        fmax = min(v["achieved"] for v in rep["fmax"].values()) if rep["fmax"] else None
        critical = critical_endpoint(rep)

    write_result(args, xc7, depth, ice, fits, fmax, critical)


def write_result(args, xc7, depth, ice, fits, fmax, critical):
    result = {
        "name": args.name,
        "top": args.top,
        "sources": [source_name(s, args.root) for s in args.sources],
        "xc7": {
            "LUT": sum_cells(xc7, r"LUT[1-6]"),
            "FF": sum_cells(xc7, r"FD[RSCP]E"),
            "CARRY4": sum_cells(xc7, r"CARRY4"),
            "DSP48E1": sum_cells(xc7, r"DSP48E1"),
            "BRAM18": sum_cells(xc7, r"RAMB18E1") + 2 * sum_cells(xc7, r"RAMB36E1"),
            "SRL": sum_cells(xc7, r"SRL(16E|C32E)"),
            "LUTRAM": sum_cells(xc7, r"RAM(32|64|128|256)[MX0-9A-Z]*"),
            "MUXF": sum_cells(xc7, r"MUXF[78]"),
            "INV": sum_cells(xc7, r"INV"),
            "depth": depth,
        },
        "ice40": {
            "LUT4": sum_cells(ice, r"SB_LUT4"),
            "DFF": sum_cells(ice, r"SB_DFF\w*"),
            "CARRY": sum_cells(ice, r"SB_CARRY"),
            "RAM": sum_cells(ice, r"SB_RAM40_4K\w*"),
            "fmax_mhz": round(fmax, 1) if fmax is not None else None,
            "fits_hx8k": fits,
            "critical_path_to": critical,
        },
    }
    with open(args.out, "w") as f:
        json.dump(result, f, indent=2)
        f.write("\n")


def tool_version(cmd):
    try:
        out = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True).stdout
        return out.strip().splitlines()[0]
    except OSError:
        return "unknown"


def depth_text():
    """The "How to read" bullet on the xc7 logic depth: what is walked and how it is weighted."""
    w = DEPTH_WEIGHTS
    text = ("xc7 logic depth (there is no 7-series place-and-route, so no xc7 Fmax): the longest path "
            "between two registers in the `synth_xilinx -family xc7 -flatten -noiopad` netlist (the one "
            "counted above), found by walking its `write_json` netlist (Yosys `ltp` does not stop at "
            "FDRE/FDCE/FDPE/FDSE). Paths start at a flop's Q, a LUTRAM/SRL output or a DSP48E1/RAMB "
            "output, and end at a flop's D, CE, R or S input or at any data, address or enable input of "
            "the others (asynchronous CLR/PRE are not data paths). Depth is in LUT levels, weighted by "
            "the Artix-7 cell delays that "
            "Yosys carries in `share/yosys/xilinx/cells_sim.v` (specify blocks from prjxray-db): "
            f"LUT (and a LUTRAM/SRL read, address to output) = {w['LUT']:g}, CARRY4 entered at "
            f"S/DI/CYINIT = {w['CARRY4']:g}, each further CARRY4 on the chain (through CI) = "
            f"{w['CARRY4_CI']:g}, MUXF7 = {w['MUXF7']:g}, MUXF8 = {w['MUXF8']:g}, INV = 0 (Vivado folds "
            "it into the flop or LUT). A LUT is 0.13-0.64 ns plus its general-routing net; entering a "
            "carry chain (S/DI->CO) is 0.34-0.64 ns, about a LUT level, one more CARRY4 (CI->CO[3]) "
            "0.11 ns on dedicated routing; MUXF7/F8 follow their LUTs on dedicated wires (0.22-0.30 / "
            "0.09-0.27 ns). A DSP48E1 adds its own delay from the same file: setup before its first "
            "register, clock to P after its last one (1.67 ns from the M register when P is not "
            "registered), or input to P when it has none, at "
            f"{DSP_PS_PER_LEVEL / 1000:g} ns per level (a LUT plus a short net: an assumption, the file "
            "has no net delays); a RAMB18E1/36E1 likewise (setup 0.34-0.74 ns, clock to DO 2.45 ns "
            "without its output register, 0.88 ns with it). The LUT, CARRY4, MUXF7/8, DSP48E1 and "
            "RAMB columns count the cells of each kind on the path with the largest "
            "weighted depth; a start or end that is not a flop names its cell (and the end its pin if "
            "not D). Ports: a top input starts and a top output ends a "
            "path, but such paths are not in the depth column; the last column gives the worst "
            "input-to-register and register-to-output depths, which inside the FPGA top continue in "
            "the neighbouring block (in the top's row those are register-to-register paths, counted "
            "whole; its I/O column is pin to register and register to pin). The iCE40 figures below "
            "come from a shell that registers every input and output, so an iCE40 critical path may "
            "be one of these I/O paths: compare it with the largest of the three xc7 depths.")
    return textwrap.fill(text, width=96, initial_indent="- ", subsequent_indent="  ", break_on_hyphens=False)


def ref_text(blocks, ref, ref_depth):
    """The "How to read" bullet on the depth calibration, from the reference blocks' rows."""
    if ref_depth is None:
        return "- Reference depth: no reference block (" + ", ".join(DEPTH_REFERENCE) + ") in this report."
    deeper = [f"{b['name']} {b['xc7']['depth']['reg_to_reg']['depth']:g}" for b in blocks
              if (b["xc7"].get("depth") or {}).get("reg_to_reg")
              and b["xc7"]["depth"]["reg_to_reg"]["depth"] > ref_depth]
    text = ("Reference for 100 MHz: " +
            " and ".join(f"{b['name']} (iCE40 estimate {b['ice40']['fmax_mhz']:.1f} MHz, xc7 depth "
                         f"{b['xc7']['depth']['reg_to_reg']['depth']:g})" for b in ref) +
            " close 100 MHz with wide margin even on the slower iCE40 fabric, so the larger of their "
            f"depths, {ref_depth:g}, is the calibration: a block at or below it is comfortably within "
            "100 MHz on xc7a35t (a conservative bound, not a limit), one above it is where to look "
            "first (deeper here: " + (", ".join(deeper) or "none") + "). Depth counts cells, not routing "
            "or fanout: it ranks paths, it does not time them.")
    return textwrap.fill(text, width=96, initial_indent="- ", subsequent_indent="  ", break_on_hyphens=False)


def doc(args):
    blocks = []
    for p in args.inputs:
        with open(p) as f:
            blocks.append(json.load(f))
    blocks.sort(key=lambda b: b["name"])
    out = ["# FPGA resources",
           "",
           "Generated by `cmake --build --preset ci --target resources` (constraints/synth/nf_synth_report.py)",
           "from every block registered with `nf_rtl_block()` or `nf_rtl_resources()`; regenerated as a whole,",
           "do not edit.",
           "",
           "## Xilinx 7-series (xc7a35t): Yosys `synth_xilinx -family xc7 -flatten` cell counts",
           "",
           "| block | top | LUT | FF | CARRY4 | DSP48E1 | BRAM18 | SRL | LUTRAM | MUXF7/8 |",
           "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for b in blocks:
        x = b["xc7"]
        out.append(f"| {b['name']} | `{b['top']}` | {x['LUT']} | {x['FF']} | {x['CARRY4']} | {x['DSP48E1']} | "
                   f"{x['BRAM18']} | {x['SRL']} | {x['LUTRAM']} | {x['MUXF']} |")
    ref = [b for b in blocks if b["name"] in DEPTH_REFERENCE and b["xc7"].get("depth", {}).get("reg_to_reg")]
    ref_depth = max((b["xc7"]["depth"]["reg_to_reg"]["depth"] for b in ref), default=None)
    out += ["",
            "### xc7 logic depth: longest register-to-register path after `synth_xilinx -flatten`",
            "",
            "| block | depth | LUT | CARRY4 | MUXF7/8 | DSP48E1 | RAMB | critical path (xc7): from | to | I/O: in->reg / reg->out |",
            "|---|---:|---:|---:|---:|---:|---:|---|---|---:|"]
    for b in blocks:
        d = b["xc7"].get("depth")
        if not d:
            out.append(f"| {b['name']} | n/a | | | | | | | | |")
            continue
        r = d["reg_to_reg"]
        io = " / ".join(f"{d[k]['depth']:g}" if d.get(k) else "-" for k in ("in_to_reg", "reg_to_out"))
        if r is None:
            out.append(f"| {b['name']} | - | | | | | | (no register-to-register path) | | {io} |")
            continue
        src = "" if not r.get("start_cell") or _FF.fullmatch(r["start_cell"]) else f" ({r['start_cell']})"
        cell = "" if not r.get("end_cell") or _FF.fullmatch(r["end_cell"]) else f"{r['end_cell']} "
        pin = f" ({cell}{r['end_pin']})" if cell or r.get("end_pin") not in (None, "D") else ""
        out.append(f"| {b['name']} | {r['depth']:g} | {r['lut']} | {r['carry4']} | {r['muxf']} | "
                   f"{r.get('dsp', 0)} | {r.get('bram', 0)} | `{r['start']}`{src} | `{r['end']}`{pin} | {io} |")
    out += ["",
            "## Lattice iCE40 HX8K (ct256): Yosys `synth_ice40`, nextpnr-ice40 `--freq 100 --seed 1`",
            "",
            "| block | SB_LUT4 | SB_DFF | SB_CARRY | SB_RAM40_4K | Fmax estimate (MHz) | critical path ends at |",
            "|---|---:|---:|---:|---:|---:|---|"]
    for b in blocks:
        i = b["ice40"]
        if not i.get("fits_hx8k", True):
            fmax = f"n/a: does not fit HX8K ({HX8K_CELLS} logic cells, {HX8K_RAMS} SB_RAM40_4K)"
        else:
            fmax = f"{i['fmax_mhz']:.1f}" if i["fmax_mhz"] is not None else "n/a (no clocked path)"
        end = f"`{i['critical_path_to']}`" if i.get("critical_path_to") else ""
        out.append(f"| {b['name']} | {i['LUT4']} | {i['DFF']} | {i['CARRY']} | {i['RAM']} | {fmax} | {end} |")
    out += ["",
            "## How to read these figures",
            "",
            "- No open place-and-route exists for 7-series: the xc7 columns are Yosys cell counts after",
            "  technology mapping (LUT = LUT1..LUT6, FF = FDRE/FDSE/FDCE/FDPE). Vivado usually lands a",
            "  little lower (better LUT packing, retiming). Yosys also leaves `INV` cells, mostly one",
            "  per asynchronously reset flop for the active-low `rst_ni`, which Vivado folds into the",
            "  flop (IS_CLR_INVERTED) or into a LUT: INV cells are not counted as LUTs (per block: " +
            ", ".join(f"{b['name']} {b['xc7']['INV']}" for b in blocks) + ").",
            depth_text(),
            ref_text(blocks, ref, ref_depth),
            "- Fmax comes from the iCE40 flow only, as a relative estimate (iCE40 fabric is slower",
            "  than Artix-7: a design that closes about 100 MHz on HX8K has ample margin at 100 MHz on",
            "  xc7a35t). HX8K has no multiplier blocks: a block's multipliers become LUT arrays there",
            "  and usually set its iCE40 Fmax, while on xc7 they map to DSP48E1 with their product",
            "  register inside (the DSP48E1 column); the last column names where the worst iCE40 path",
            "  ends. The block is placed inside a measurement shell (every input from a shift",
            "  register, every output captured into a shift register) because its ports outnumber the",
            "  package pins; the LUT4/DFF columns are for the block alone, without the shell.",
            "- \"does not fit HX8K\": the block needs more SB_LUT4 or SB_DFF than the HX8K's 7680 logic",
            "  cells or more than its 32 SB_RAM40_4K (no iCE40 part is larger), so it has no Fmax figure",
            "  of its own; its timing estimate is that of the blocks it is made of, each in its own row",
            "  (the FPGA top: rx_port, frame_engine, enc_port, pwm, uart_tx, emif_bridge, frame_fifo).",
            "  The xc7 columns say whether it fits the xc7a35t (20800 LUT, 41600 FF, 50 BRAM36, 90",
            "  DSP48E1).",
            "",
            "## Tools",
            "",
            f"- {tool_version(['yosys', '-V'])}",
            f"- {tool_version(['nextpnr-ice40', '--version'])}",
            "",
            "## Sources per block",
            ""]
    for b in blocks:
        out.append(f"- {b['name']}: " + ", ".join(f"`{s}`" for s in b["sources"]))
    out.append("")
    pathlib.Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    pathlib.Path(args.out).write_text("\n".join(out))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    b = sub.add_parser("block")
    b.add_argument("--name", required=True)
    b.add_argument("--top", required=True)
    b.add_argument("--workdir", required=True)
    b.add_argument("--out", required=True)
    b.add_argument("--root", required=True, help="source tree root (paths in the report are relative to it)")
    b.add_argument("--include", action="append", default=[], help="a folder of `included files (-I)")
    b.add_argument("sources", nargs="+")
    d = sub.add_parser("doc")
    d.add_argument("--out", required=True)
    d.add_argument("inputs", nargs="+")
    t = sub.add_parser("depth")
    t.add_argument("netlist")
    t.add_argument("--top")
    args = ap.parse_args()
    if args.cmd == "depth":
        with open(args.netlist) as f:
            json.dump(logic_depth(json.load(f), args.top), sys.stdout, indent=2)
        sys.stdout.write("\n")
        return
    block(args) if args.cmd == "block" else doc(args)


if __name__ == "__main__":
    main()
