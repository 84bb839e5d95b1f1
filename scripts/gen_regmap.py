#!/usr/bin/env python3
"""Register-map generator: rtl/top/regmap.json -> C++ header, SystemVerilog package and decode logic,
and docs/registers.md. Python 3 standard library only.

    gen_regmap.py --json rtl/top/regmap.json [--header H] [--pkg P] [--regs R] [--doc D]

With no output given it only validates. A broken map exits 2 with one line per problem, each naming
the block, register and field and saying what was expected.
"""

import argparse
import json
import os
import re
import sys

SCRIPT = "scripts/gen_regmap.py"
SOURCE = "rtl/top/regmap.json"
KNOWN_ACCESS = ("rw", "rws", "ro", "rc", "wo", "wp", "w1c")
# 32-bit registers hold a value (configuration or status); FIFO and strobe kinds are one word.
WIDE_ACCESS = ("rw", "ro")
IDENT = re.compile(r"^[a-z][a-z0-9_]*$")


class MapError(Exception):
    pass


def camel(name):
    return "".join(part.capitalize() for part in name.split("_"))


def parse_int(text, where, what):
    try:
        if isinstance(text, int):
            return text
        return int(text, 0)
    except (TypeError, ValueError):
        raise MapError(f"{where}: {what} '{text}' is not a number (expected e.g. \"0x1F\")")


def parse_bits(text, where):
    m = re.fullmatch(r"\s*(\d+)\s*(?::\s*(\d+)\s*)?", str(text))
    if not m:
        raise MapError(f"{where}: bits '{text}' malformed (expected \"msb:lsb\" or \"bit\")")
    msb = int(m.group(1))
    lsb = int(m.group(2)) if m.group(2) is not None else msb
    if msb < lsb:
        raise MapError(f"{where}: bits '{text}' has msb < lsb (expected \"msb:lsb\" with msb >= lsb)")
    return msb, lsb


def where_of(block, reg=None, field=None):
    s = f"block '{block}'"
    if reg is not None:
        s += f", register '{reg}'"
    if field is not None:
        s += f", field '{field}'"
    return s


def validate(doc):
    """Returns the normalized map (ints, masks, words) or raises MapError listing every problem."""
    errors = []
    dw = doc.get("data_width", 16)
    aw = doc.get("address_width", 12)
    if dw != 16:
        errors.append(f"map: data_width {dw} (expected 16)")
    kinds = doc.get("access_kinds")
    if not isinstance(kinds, dict):
        raise MapError("map: 'access_kinds' missing (expected an object kind -> description)")
    for k in kinds:
        if k not in KNOWN_ACCESS:
            errors.append(f"map: access kind '{k}' has no generator (expected one of {', '.join(KNOWN_ACCESS)})")
    blocks = []
    block_names = set()
    spans = []  # (first, last, block name)
    for b in doc.get("blocks", []):
        bname = b.get("name", "?")
        bw = where_of(bname)
        try:
            if not IDENT.match(bname):
                raise MapError(f"{bw}: name not lower_snake_case")
            if bname in block_names:
                raise MapError(f"{bw}: duplicate block name")
            block_names.add(bname)
            base = parse_int(b.get("base"), bw, "base")
            count = b.get("count", 1)
            instances = b.get("instances", [])
            if count > 1:
                if "stride" not in b:
                    raise MapError(f"{bw}: count {count} without 'stride' (expected a stride)")
                stride = parse_int(b["stride"], bw, "stride")
                if len(instances) != count:
                    raise MapError(f"{bw}: {len(instances)} instances named for count {count} "
                                   f"(expected {count} names in 'instances')")
                for inst in instances:
                    if not IDENT.match(inst):
                        raise MapError(f"{bw}: instance name '{inst}' not lower_snake_case")
                if len(set(instances)) != len(instances):
                    raise MapError(f"{bw}: duplicate instance names")
            else:
                if instances:
                    raise MapError(f"{bw}: 'instances' given for count 1 (expected no instances)")
                stride = 0
        except MapError as e:
            errors.append(str(e))
            continue
        regs = []
        used = {}  # word offset -> register name
        names = set()
        for r in b.get("registers", []):
            rname = r.get("name", "?")
            rw = where_of(bname, rname)
            try:
                if not IDENT.match(rname):
                    raise MapError(f"{rw}: name not lower_snake_case")
                if rname in names:
                    raise MapError(f"{rw}: duplicate register name")
                if rname == "addr":
                    raise MapError(f"{rw}: name 'addr' clashes with the C++ addr() helper")
                names.add(rname)
                off = parse_int(r.get("offset"), rw, "offset")
                acc = r.get("access")
                if acc not in kinds or acc not in KNOWN_ACCESS:
                    raise MapError(f"{rw}: unknown access kind '{acc}' (expected one of "
                                   f"{', '.join(k for k in KNOWN_ACCESS if k in kinds)})")
                width = r.get("width", 16)
                if width not in (16, 32):
                    raise MapError(f"{rw}: width {width} (expected 16 or 32)")
                if width == 32 and acc not in WIDE_ACCESS:
                    raise MapError(f"{rw}: width 32 with access '{acc}' (expected 16; 32-bit registers "
                                   f"are {' or '.join(WIDE_ACCESS)})")
                words = width // 16
                for w in range(words):
                    o = off + w
                    if o in used:
                        what = "its second word (bits 31:16)" if w else "its offset"
                        raise MapError(f"{rw}: {what} 0x{o:02X} collides with register '{used[o]}' "
                                       f"(expected a free word)")
                    if count > 1 and o >= stride:
                        raise MapError(f"{rw}: word 0x{o:02X} outside the stride 0x{stride:02X} "
                                       f"(expected offset + words <= stride)")
                for w in range(words):
                    used[off + w] = rname if not w else f"{rname} (bits 31:16)"
                fields = []
                fmask = 0
                fnames = set()
                for f in r.get("fields", []):
                    fname = f.get("name", "?")
                    fw = where_of(bname, rname, fname)
                    if width != 16:
                        raise MapError(f"{fw}: fields on a 32-bit register (expected none)")
                    if not IDENT.match(fname):
                        raise MapError(f"{fw}: name not lower_snake_case")
                    if fname in fnames:
                        raise MapError(f"{fw}: duplicate field name")
                    fnames.add(fname)
                    msb, lsb = parse_bits(f.get("bits"), fw)
                    if msb > 15:
                        raise MapError(f"{fw}: bits {msb}:{lsb} outside the 16-bit word (expected msb <= 15)")
                    m = ((1 << (msb - lsb + 1)) - 1) << lsb
                    if m & fmask:
                        other = next(x["name"] for x in fields if x["mask"] & m)
                        raise MapError(f"{fw}: bits {msb}:{lsb} overlap field '{other}' "
                                       f"(expected disjoint fields)")
                    fmask |= m
                    fields.append({"name": fname, "msb": msb, "lsb": lsb, "width": msb - lsb + 1,
                                   "mask": m, "description": f.get("description", "")})
                # C++ names inside the field namespace must not clash (kXShift vs a bit named x_shift).
                cxx = set()
                for fd in fields:
                    ids = [f"k{camel(fd['name'])}Shift", f"k{camel(fd['name'])}Mask"]
                    if fd["width"] == 1:
                        ids.append(f"k{camel(fd['name'])}")
                    for i in ids:
                        if i in cxx:
                            raise MapError(f"{where_of(bname, rname, fd['name'])}: C++ name {i} "
                                           f"generated twice (expected distinct field names)")
                        cxx.add(i)
                mask = fmask if fields else (1 << width) - 1
                reset = None
                if "reset" in r:
                    reset = parse_int(r["reset"], rw, "reset")
                    if reset < 0 or reset >> width:
                        raise MapError(f"{rw}: reset 0x{reset:X} wider than {width} bits")
                    if reset & ~mask:
                        raise MapError(f"{rw}: reset 0x{reset:X} sets bits outside the fields "
                                       f"(expected reset & 0x{mask:04X} == reset)")
                # "constant": an ro register nf_regs answers itself with its reset value (no port);
                # "read_strobe": an ro register whose (low-word) read the hardware sees (a capture).
                constant = r.get("constant", False)
                read_strobe = r.get("read_strobe", False)
                if not isinstance(constant, bool) or not isinstance(read_strobe, bool):
                    raise MapError(f"{rw}: 'constant' and 'read_strobe' take true or false")
                if (constant or read_strobe) and acc != "ro":
                    raise MapError(f"{rw}: 'constant' or 'read_strobe' with access '{acc}' (expected ro)")
                if constant and (reset is None or width != 16 or read_strobe):
                    raise MapError(f"{rw}: 'constant' needs a 16-bit register with a reset value and no read_strobe")
                regs.append({"name": rname, "offset": off, "access": acc, "width": width,
                             "words": words, "fields": fields, "mask": mask, "reset": reset,
                             "constant": constant, "read_strobe": read_strobe,
                             "description": r.get("description", "")})
            except MapError as e:
                errors.append(str(e))
        size = max([stride * count] + [r["offset"] + r["words"] for r in regs]) if regs else stride * count
        first, last = base, base + max(size, 1) - 1
        if last >> aw:
            errors.append(f"{bw}: words 0x{first:03X}..0x{last:03X} outside the {aw}-bit address space")
        for (f0, l0, other) in spans:
            if first <= l0 and f0 <= last:
                errors.append(f"{bw}: words 0x{first:03X}..0x{last:03X} overlap block '{other}' "
                              f"(0x{f0:03X}..0x{l0:03X}; expected disjoint blocks)")
        spans.append((first, last, bname))
        blocks.append({"name": bname, "base": base, "count": count, "stride": stride,
                       "instances": instances, "description": b.get("description", ""), "registers": regs})
    if errors:
        raise MapError("\n".join(errors))
    return {"name": doc.get("name", "nf_regmap"), "description": doc.get("description", ""),
            "address_width": aw, "access_kinds": kinds,
            "wide_registers": doc.get("wide_registers", ""), "blocks": blocks}


# ---------------------------------------------------------------------------------------------- C++

def gen_header(m):
    o = []
    o.append("#pragma once")
    o.append(f"// Generated from {SOURCE} by {SCRIPT}: do not edit (change the json and rebuild).")
    o.append("// Word addresses of the FPGA registers on the DSP's external memory interface, their reset")
    o.append("// values and field shifts/masks (masks already shifted into place). docs/registers.md")
    o.append("// describes each register; a 32-bit register is two words, kXLo (bits 15:0) and kXHi")
    o.append("// (bits 31:16): read Lo first, it captures Hi.")
    o.append("")
    o.append("#include <cstdint>")
    o.append("")
    o.append("namespace nf::dsp::hal::reg {")
    for b in m["blocks"]:
        o.append("")
        o.append(f"// {b['description']}")
        o.append(f"namespace {b['name']} {{")
        o.append(f"constexpr std::uint16_t kBase = 0x{b['base']:03X};")
        if b["count"] > 1:
            o.append(f"constexpr std::uint16_t kStride = 0x{b['stride']:02X};")
            o.append(f"constexpr std::uint16_t kCount = {b['count']};")
            ports = ", ".join(f"k{camel(n)}" + (" = 0" if i == 0 else "") for i, n in enumerate(b["instances"]))
            o.append(f"enum class Port : std::uint8_t {{ {ports} }};")
            o.append("constexpr std::uint16_t addr(Port p, std::uint16_t offset) {")
            o.append("  return static_cast<std::uint16_t>(kBase + static_cast<std::uint16_t>(p) * kStride + offset);")
            o.append("}")
        else:
            o.append("constexpr std::uint16_t addr(std::uint16_t offset) {")
            o.append("  return static_cast<std::uint16_t>(kBase + offset);")
            o.append("}")
        for r in b["registers"]:
            c = camel(r["name"])
            if r["width"] == 32:
                o.append(f"constexpr std::uint16_t k{c}Lo = 0x{r['offset']:02X};  // {r['access']}, bits 15:0")
                o.append(f"constexpr std::uint16_t k{c}Hi = 0x{r['offset'] + 1:02X};  // {r['access']}, bits 31:16")
                if r["reset"] is not None:
                    o.append(f"constexpr std::uint32_t k{c}Reset = 0x{r['reset']:08X};")
            else:
                o.append(f"constexpr std::uint16_t k{c} = 0x{r['offset']:02X};  // {r['access']}")
                if r["reset"] is not None:
                    o.append(f"constexpr std::uint16_t k{c}Reset = 0x{r['reset']:04X};")
            if r["fields"]:
                o.append(f"namespace {r['name']} {{")
                for f in r["fields"]:
                    fc = camel(f["name"])
                    o.append(f"constexpr unsigned k{fc}Shift = {f['lsb']};")
                    o.append(f"constexpr std::uint16_t k{fc}Mask = 0x{f['mask']:04X};")
                    if f["width"] == 1:
                        o.append(f"constexpr std::uint16_t k{fc} = 1u << {f['lsb']};")
                o.append(f"}}  // namespace {r['name']}")
        o.append(f"}}  // namespace {b['name']}")
    o.append("")
    o.append("}  // namespace nf::dsp::hal::reg")
    return "\n".join(o) + "\n"


# ---------------------------------------------------------------------------------- SystemVerilog

def sv_header(o, what):
    o.append("// Generated from rtl/top/regmap.json by scripts/gen_regmap.py: do not edit.")
    o.append(f"// {what}")


def reg_instances(b):
    """(port prefix, address prefix, full base address) per instance of a block."""
    if b["count"] > 1:
        return [(f"{b['name']}_{n}", f"{b['name']}_{n}".upper(), b["base"] + i * b["stride"])
                for i, n in enumerate(b["instances"])]
    return [(b["name"], b["name"].upper(), b["base"])]


def word_suffixes(r):
    return ["_LO", "_HI"] if r["width"] == 32 else [""]


def gen_pkg(m):
    aw = m["address_width"]
    o = []
    sv_header(o, "Register map constants: block bases and strides, word offsets and full word addresses,")
    o.append("// field LSB/width/mask and reset values. A 32-bit register X has X_LO (bits 15:0) and X_HI.")
    o.append("")
    o.append("`default_nettype none")
    o.append("")
    o.append("package nf_regmap_pkg;")
    o.append("")
    o.append("  // A constants package: every user takes a few of them.")
    o.append("  /* verilator lint_off UNUSEDPARAM */")
    o.append("")
    o.append(f"  localparam int REG_ADDR_WIDTH = {aw};")
    o.append("  localparam int REG_DATA_WIDTH = 16;")
    for b in m["blocks"]:
        B = b["name"].upper()
        o.append("")
        o.append(f"  // {b['name']}")
        o.append(f"  localparam logic [{aw - 1}:0] {B}_BASE = {aw}'h{b['base']:03X};")
        if b["count"] > 1:
            o.append(f"  localparam logic [{aw - 1}:0] {B}_STRIDE = {aw}'h{b['stride']:03X};")
            o.append(f"  localparam int {B}_COUNT = {b['count']};")
            for i, n in enumerate(b["instances"]):
                o.append(f"  localparam int {B}_{n.upper()}_IDX = {i};")
        for r in b["registers"]:
            R = f"{B}_{r['name'].upper()}"
            for w, suf in enumerate(word_suffixes(r)):
                o.append(f"  localparam logic [{aw - 1}:0] {R}{suf}_OFFSET = {aw}'h{r['offset'] + w:03X};")
            for _, P, base in reg_instances(b):
                for w, suf in enumerate(word_suffixes(r)):
                    o.append(f"  localparam logic [{aw - 1}:0] {P}_{r['name'].upper()}{suf}_ADDR = "
                             f"{aw}'h{base + r['offset'] + w:03X};")
            rw = r["width"]
            o.append(f"  localparam logic [{rw - 1}:0] {R}_MASK = {rw}'h{r['mask']:0{rw // 4}X};")
            if r["reset"] is not None:
                o.append(f"  localparam logic [{rw - 1}:0] {R}_RESET = {rw}'h{r['reset']:0{rw // 4}X};")
            for f in r["fields"]:
                F = f"{R}_{f['name'].upper()}"
                o.append(f"  localparam int {F}_LSB = {f['lsb']};")
                o.append(f"  localparam int {F}_WIDTH = {f['width']};")
                o.append(f"  localparam logic [15:0] {F}_MASK = 16'h{f['mask']:04X};")
    o.append("")
    o.append("  /* verilator lint_on UNUSEDPARAM */")
    o.append("")
    o.append("endpackage")
    o.append("")
    o.append("`default_nettype wire")
    return "\n".join(o) + "\n"


def w1c_properties(regs):
    """The w1c registers' properties under `ifdef FORMAL (formal.regs, docs/formal.md): f_<reg>_q
    is the last clock's value, f_<reg>_clr the bits written 1 to its address then, f_<reg>_set its
    set input then (within the mask)."""
    o = ["", "`ifdef FORMAL",
         "  // Properties (docs/formal.md): proven for all time by formal.regs (Yosys, k-induction; the",
         "  // top is Verilated without them, for the virtual platform's speed). For each w1c register:",
         "  // f_*_q its value in the last clock, f_*_clr the bits written 1 to its address then,",
         "  // f_*_set its set input then (within its mask).",
         "  // NF_SELFCHECK_REGS claims no bit is ever cleared, which must fail."]
    for n, _, _ in regs:
        o.append(f"  logic [15:0] f_{n}_q, f_{n}_clr, f_{n}_set;")
    o += ["", "  always_ff @(posedge clk_i or negedge rst_ni) begin", "    if (!rst_ni) begin"]
    for n, _, _ in regs:
        o += [f"      f_{n}_q <= 16'h0;", f"      f_{n}_clr <= 16'h0;", f"      f_{n}_set <= 16'h0;"]
    o += ["    end else begin"]
    for n, a, hx in regs:
        o += [f"      f_{n}_q <= {n}_q;",
              f"      f_{n}_clr <= (reg_we_i && reg_addr_i == {a}) ? reg_wdata_i : 16'h0;",
              f"      f_{n}_set <= {n}_set_i & {hx};"]
    o += ["    end", "  end", "", "  always @(posedge clk_i) begin", "    if (rst_ni) begin",
          "      // A pending bit stays until written back with a 1 (a set in that clock wins); a bit",
          "      // rises only with its set input, and always then; bits outside the mask stay 0."]
    for n, _, hx in regs:
        o += ["`ifdef NF_SELFCHECK_REGS",
              f"      assert ((f_{n}_q & ~{n}_q) == 16'h0);",
              "`else",
              f"      assert ((f_{n}_q & ~f_{n}_clr & ~{n}_q) == 16'h0);",
              "`endif",
              f"      assert (({n}_q & ~f_{n}_q & ~f_{n}_set) == 16'h0);",
              f"      assert ((f_{n}_set & ~{n}_q) == 16'h0);",
              f"      assert (({n}_q & ~{hx}) == 16'h0);"]
    o += ["    end", "  end", "`endif"]
    return o


def gen_regs(m):
    aw = m["address_width"]
    ports = []      # (direction, width, name, comment)
    decls = []      # internal signals
    ff = []         # (q, d, reset expression)
    comb_def = []   # defaults in always_comb
    # The decode under its strobe, so a clock without a bus access tests no address (the Verilated
    # top runs this every clock): writes, the low-word reads that capture a high-word shadow, then
    # the w1c sets (after the clear of the same clock).
    comb_we = []    # under reg_we_i
    comb_re = []    # under reg_re_i
    comb_set = []   # every clock
    read_items = []  # (addr const, expression)
    assigns = []
    unused = []     # input bits the map does not use (fields leave them out)
    w1c = []        # (name, address, mask) of the w1c registers, for their properties

    def vec(w):
        return f"[{w - 1}:0]"

    def flop(name, w, reset):
        decls.append(f"  logic {vec(w)} {name}_d, {name}_q;" if w > 1 else f"  logic {name}_d, {name}_q;")
        ff.append((name, reset))
        comb_def.append(f"    {name}_d = {name}_q;")

    for b in m["blocks"]:
        for p, _, ibase in reg_instances(b):
            for r in b["registers"]:
                n = f"{p}_{r['name']}"
                acc, w, mask = r["access"], r["width"], r["mask"]
                # Literal addresses and resets (the package holds the same values by name): nf_regs
                # needs no package, so it lints, simulates and synthesizes as a file on its own.
                a0 = ibase + r["offset"]
                A_ADDR, A_LO_ADDR, A_HI_ADDR = (f"{aw}'h{a0:03X}", f"{aw}'h{a0:03X}", f"{aw}'h{a0 + 1:03X}")
                we = f"(reg_addr_i == {A_ADDR})"
                hx = f"{w}'h{mask:0{w // 4}X}"
                rv = r["reset"] or 0
                rst = f"{w}'h{rv:0{w // 4}X}"
                if acc in ("rw", "rws"):
                    ports.append(("output", w, f"{n}_q_o", f"{acc}, reset {rst}"))
                    if w == 32:
                        # Two 16-bit halves (Icarus has no constant part-selects in always_*).
                        flop(f"{n}_lo", 16, f"16'h{rv & 0xFFFF:04X}")
                        flop(f"{n}_hi", 16, f"16'h{rv >> 16:04X}")
                        assigns.append(f"  assign {n}_q_o = {{{n}_hi_q, {n}_lo_q}};")
                        comb_we.append(f"      if (reg_addr_i == {A_LO_ADDR}) "
                                       f"{n}_lo_d = reg_wdata_i & 16'h{mask & 0xFFFF:04X};")
                        comb_we.append(f"      if (reg_addr_i == {A_HI_ADDR}) "
                                       f"{n}_hi_d = reg_wdata_i & 16'h{mask >> 16:04X};")
                        read_items.append((A_LO_ADDR, f"{n}_lo_q"))
                        read_items.append((A_HI_ADDR, f"{n}_hi_q"))
                    else:
                        flop(n, w, rst)
                        assigns.append(f"  assign {n}_q_o = {n}_q;")
                        comb_we.append(f"      if {we} {n}_d = reg_wdata_i & {hx};")
                        read_items.append((A_ADDR, f"{n}_q"))
                    if acc == "rws":
                        ports.append(("output", 1, f"{n}_we_o", "one clock after the write, with the new q"))
                        flop(f"{n}_we", 1, "1'b0")
                        comb_def.append(f"    {n}_we_d = 1'b0;")
                        comb_we.append(f"      if {we} {n}_we_d = 1'b1;")
                        assigns.append(f"  assign {n}_we_o = {n}_we_q;")
                elif acc == "ro" and r["constant"]:
                    read_items.append((A_ADDR, rst))
                elif acc == "ro":
                    ports.append(("input", w, f"{n}_i", "ro"))
                    if r["read_strobe"]:
                        ports.append(("output", 1, f"{n}_re_o", "the (low-word) read, in the clock of the bus read"))
                        assigns.append(f"  assign {n}_re_o = reg_re_i && reg_addr_i == {A_LO_ADDR};")
                    if w == 32:
                        flop(f"{n}_hi", 16, "16'h0")
                        decls.append(f"  logic [15:0] {n}_lo_w, {n}_hi_w;")
                        assigns.append(f"  assign {{{n}_hi_w, {n}_lo_w}} = {n}_i;")
                        comb_re.append(f"      if (reg_addr_i == {A_LO_ADDR}) {n}_hi_d = {n}_hi_w;")
                        read_items.append((A_LO_ADDR, f"{n}_lo_w"))
                        read_items.append((A_HI_ADDR, f"{n}_hi_q"))
                    else:
                        read_items.append((A_ADDR, f"{n}_i & {hx}"))
                        if mask != 0xFFFF:
                            unused.append(f"{n}_i")
                elif acc == "rc":
                    ports.append(("input", 16, f"{n}_i", "rc: the FIFO's head"))
                    ports.append(("output", 1, f"{n}_re_o", "pop, in the clock of the bus read"))
                    assigns.append(f"  assign {n}_re_o = reg_re_i && reg_addr_i == {A_ADDR};")
                    read_items.append((A_ADDR, f"{n}_i & {hx}"))
                    if mask != 0xFFFF:
                        unused.append(f"{n}_i")
                elif acc == "wo":
                    ports.append(("output", 16, f"{n}_wdata_o", "wo, valid with we_o"))
                    ports.append(("output", 1, f"{n}_we_o", "push, one clock after the write"))
                    flop(f"{n}_wdata", 16, "16'h0")
                    flop(f"{n}_we", 1, "1'b0")
                    comb_def.append(f"    {n}_we_d = 1'b0;")
                    comb_we.append(f"      if {we} begin")
                    comb_we.append(f"        {n}_wdata_d = reg_wdata_i & {hx};")
                    comb_we.append(f"        {n}_we_d = 1'b1;")
                    comb_we.append("      end")
                    assigns.append(f"  assign {n}_wdata_o = {n}_wdata_q;")
                    assigns.append(f"  assign {n}_we_o = {n}_we_q;")
                elif acc == "wp":
                    ports.append(("output", 16, f"{n}_pulse_o", "wp: the bits written 1, one clock after the write"))
                    flop(f"{n}_pulse", 16, "16'h0")
                    comb_def.append(f"    {n}_pulse_d = 16'h0;")
                    comb_we.append(f"      if {we} {n}_pulse_d = reg_wdata_i & {hx};")
                    assigns.append(f"  assign {n}_pulse_o = {n}_pulse_q;")
                elif acc == "w1c":
                    ports.append(("input", 16, f"{n}_set_i", "w1c: bits set by the hardware"))
                    ports.append(("output", 16, f"{n}_q_o", "w1c: sticky"))
                    flop(n, 16, "16'h0")
                    # Clear first, then set: a set in the clock of a clear wins, no event is lost.
                    comb_we.append(f"      if {we} {n}_d = {n}_d & ~reg_wdata_i;")
                    comb_set.append(f"    {n}_d = ({n}_d | {n}_set_i) & {hx};")
                    assigns.append(f"  assign {n}_q_o = {n}_q;")
                    read_items.append((A_ADDR, f"{n}_q"))
                    w1c.append((n, A_ADDR, hx))
                    if mask != 0xFFFF:
                        unused.append(f"{n}_set_i")
    flop("rdata", 16, "16'h0")

    o = []
    sv_header(o, "Register decode: the DSP's bus side (one-clock reg_we_i / reg_re_i strobes in this clock")
    o.append("// domain, word address, 16-bit data) to one port group per register (docs/registers.md).")
    o.append("// Timing: reg_rdata_o is registered, valid the clock after reg_re_i and held until the next")
    o.append("// read; rc pops (*_re_o) come in the clock of reg_re_i, so each bus read pops exactly once;")
    o.append("// write strobes (rws/wo *_we_o, wp *_pulse_o) come the clock after reg_we_i, with the new")
    o.append("// value on *_q_o / *_wdata_o. Reading a 32-bit ro register's low word captures its high")
    o.append("// word into a shadow that the high-word read returns. Unmapped addresses read 0; only the")
    o.append("// bits covered by fields (the whole word without fields) are stored and read back.")
    o.append("// Addresses and resets are literals (nf_regmap_pkg has them by name): this file stands alone.")
    o.append("")
    o.append("`default_nettype none")
    o.append("")
    o.append("module nf_regs (")
    allp = [("input", 1, "clk_i", ""), ("input", 1, "rst_ni", ""), ("input", 1, "reg_we_i", ""),
            ("input", 1, "reg_re_i", ""), ("input", aw, "reg_addr_i", "word address"),
            ("input", 16, "reg_wdata_i", ""), ("output", 16, "reg_rdata_o", "registered")] + ports
    for i, (d, w, name, c) in enumerate(allp):
        sep = "," if i + 1 < len(allp) else ""
        v = f"{vec(w)} " if w > 1 else ""
        cm = f"  // {c}" if c else ""
        o.append(f"  {d:6} logic {v}{name}{sep}{cm}")
    o.append(");")
    o.append("")
    o.extend(decls)
    o.append("")
    o.append("  always_comb begin")
    o.extend(comb_def)
    o.append("    if (reg_we_i) begin")
    o.extend(comb_we)
    o.append("    end")
    o.append("    if (reg_re_i) begin")
    o.extend(comb_re)
    o.append("    end")
    o.extend(comb_set)
    o.append("    if (reg_re_i) begin")
    o.append("      case (reg_addr_i)  // distinct constant addresses")
    for a, e in read_items:
        o.append(f"        {a}: rdata_d = {e};")
    o.append("        default: rdata_d = 16'h0;")
    o.append("      endcase")
    o.append("    end")
    o.append("  end")
    o.append("")
    o.append("  always_ff @(posedge clk_i or negedge rst_ni) begin")
    o.append("    if (!rst_ni) begin")
    for name, rst in ff:
        o.append(f"      {name}_q <= {rst};")
    o.append("    end else begin")
    for name, _ in ff:
        o.append(f"      {name}_q <= {name}_d;")
    o.append("    end")
    o.append("  end")
    o.append("")
    o.extend(assigns)
    o.append("  assign reg_rdata_o = rdata_q;")
    if unused:
        o.append("")
        o.append("  // Input bits outside every field are not stored or read (Verilator ignores unused_*).")
        o.append("  logic unused_bits;")
        o.append(f"  assign unused_bits = ^{{{', '.join(unused)}}};")
    if w1c:
        o.extend(w1c_properties(w1c))
    o.append("")
    o.append("endmodule")
    o.append("")
    o.append("`default_nettype wire")
    return "\n".join(o) + "\n"


# ------------------------------------------------------------------------------------------ docs

def md_escape(s):
    return s.replace("|", "\\|")


def gen_doc(m):
    o = []
    o.append("# Register map")
    o.append("")
    o.append(f"Generated from `{SOURCE}` by `{SCRIPT}`: do not edit; change the json and run")
    o.append("`cmake --build --preset ci --target registers_doc` (CTest `regmap.docs_current` checks it).")
    o.append("")
    o.append(md_escape(m["description"]))
    o.append("")
    o.append("C++: `dsp/hal/registers.hpp` (namespace `nf::dsp::hal::reg`, e.g. `reg::uart::addr(reg::uart::Port::kIncl, "
             "reg::uart::kFrameData)`, `reg::uart::ctrl::kFrameEn`). SystemVerilog: package `nf_regmap_pkg` "
             "and the decode module `nf_regs` (generated into the build tree).")
    o.append("")
    o.append("## Access kinds")
    o.append("")
    o.append("| Kind | Meaning |")
    o.append("|---|---|")
    for k, v in m["access_kinds"].items():
        o.append(f"| {k} | {md_escape(v)} |")
    o.append("")
    o.append("## Wide registers")
    o.append("")
    o.append(md_escape(m["wide_registers"]))
    o.append("")
    o.append("Unmapped addresses read 0. Bits outside a register's fields read 0 and are not stored.")
    o.append("")
    o.append("## Hardware side (`nf_regs`)")
    o.append("")
    o.append("The bus side is `reg_we_i` / `reg_re_i` (one-clock strobes in the FPGA clock domain), "
             "`reg_addr_i[11:0]` (word address), `reg_wdata_i[15:0]`; `reg_rdata_o[15:0]` is registered: "
             "valid the clock after `reg_re_i`, held until the next read. Per register (`<block>[_<instance>]_<name>`, "
             "e.g. `uart_fog_ctrl_q_o`):")
    o.append("")
    o.append("| Kind | Ports | Timing |")
    o.append("|---|---|---|")
    o.append("| rw | `_q_o` (32-bit: `[31:0]`) | each written word takes effect the clock after its write |")
    o.append("| rws | `_q_o`, `_we_o` | `_we_o` is high for one clock, the first clock `_q_o` holds the new value |")
    o.append("| ro | `_i` (32-bit: `[31:0]`) | sampled by the read; a low-word read of a 32-bit one captures `[31:16]` for the high-word read |")
    o.append("| rc | `_i`, `_re_o` | `_re_o` (the pop) is high in the clock of `reg_re_i`, while `_i` (the FIFO's head) is captured: one pop per bus read |")
    o.append("| wo | `_wdata_o`, `_we_o` | the clock after the write, for one clock |")
    o.append("| wp | `_pulse_o[15:0]` | the bits written 1, the clock after the write, for one clock |")
    o.append("| w1c | `_set_i[15:0]`, `_q_o[15:0]` | sticky; a 1 written clears the bit, a set in the same clock wins |")
    o.append("")
    o.append("A block that must act on a read itself (enc: the low-word read of `position` also captures phase "
             "and magnitude) decodes `reg_re_i && reg_addr_i == nf_regmap_pkg::ENC_POSITION_LO_ADDR` in the top.")
    for b in m["blocks"]:
        o.append("")
        o.append(f"## {b['name']} (base 0x{b['base']:03X})")
        o.append("")
        o.append(md_escape(b["description"]))
        if b["count"] > 1:
            insts = ", ".join(f"{i} {n} (0x{b['base'] + i * b['stride']:03X})" for i, n in enumerate(b["instances"]))
            o.append("")
            o.append(f"{b['count']} instances, stride 0x{b['stride']:02X}: {insts}. Addresses below are "
                     f"offsets from the instance's base.")
        o.append("")
        o.append("| Address | Name | Access | Reset | Description |")
        o.append("|---|---|---|---|---|")
        for r in b["registers"]:
            a = r["offset"] if b["count"] > 1 else b["base"] + r["offset"]
            aw = 2 if b["count"] > 1 else 3
            addr = f"0x{a:0{aw}X}" + (f"-0x{a + 1:0{aw}X}" if r["width"] == 32 else "")
            rst = "-" if r["reset"] is None else f"0x{r['reset']:0{r['width'] // 4}X}"
            desc = md_escape(r["description"])
            if r["width"] == 32:
                desc = (desc + " " if desc else "") + "(32-bit)"
            if r["fields"]:
                fl = "; ".join(f"[{f['msb']}:{f['lsb']}] {f['name']}" if f["width"] > 1 else
                               f"[{f['lsb']}] {f['name']}" for f in r["fields"])
                desc = (desc + " " if desc else "") + f"Fields: {fl}."
            o.append(f"| {addr} | {r['name']} | {r['access']} | {rst} | {desc} |")
        for r in b["registers"]:
            if not r["fields"]:
                continue
            o.append("")
            o.append(f"`{b['name']}.{r['name']}` fields:")
            o.append("")
            o.append("| Bits | Name | Description |")
            o.append("|---|---|---|")
            for f in r["fields"]:
                bits = f"{f['msb']}:{f['lsb']}" if f["width"] > 1 else f"{f['lsb']}"
                o.append(f"| {bits} | {f['name']} | {md_escape(f['description'])} |")
    return "\n".join(o) + "\n"


def write_if_changed(path, text):
    # Unchanged outputs keep their timestamps, so a json edit that changes nothing rebuilds nothing.
    if os.path.exists(path):
        with open(path, encoding="utf-8") as f:
            if f.read() == text:
                return
    d = os.path.dirname(path)
    if d:
        os.makedirs(d, exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", required=True)
    ap.add_argument("--header")
    ap.add_argument("--pkg")
    ap.add_argument("--regs")
    ap.add_argument("--doc")
    args = ap.parse_args(argv)
    try:
        with open(args.json, encoding="utf-8") as f:
            doc = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        print(f"gen_regmap: {args.json}: {e}", file=sys.stderr)
        return 2
    try:
        m = validate(doc)
    except MapError as e:
        for line in str(e).splitlines():
            print(f"gen_regmap: {args.json}: {line}", file=sys.stderr)
        return 2
    for path, gen in ((args.header, gen_header), (args.pkg, gen_pkg), (args.regs, gen_regs), (args.doc, gen_doc)):
        if path:
            write_if_changed(path, gen(m))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
