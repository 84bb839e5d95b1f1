#!/usr/bin/env python3
"""Register-map generator: rtl/top/regmap.json -> C++ header and register-file model, SystemVerilog
package, decode logic and the top's wiring of it, and docs/registers.md, each from its template in
scripts/regmap/. Python 3 standard library only.

    gen_regmap.py --json rtl/top/regmap.json [--patch P] [--header H] [--regfile F] [--pkg P]
                  [--regs R] [--wiring W] [--doc D]

With no output given it only validates. A broken map exits 2 with one line per problem, each naming
the block, register and field and saying what was expected.
"""

import argparse
import json
import os
import re
import string
import sys

from gen_output import write_if_changed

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
                # "bits": "N:0" on a register without fields: only bits N:0 are stored, read back and wired
                # (a baud increment of 24 bits, a byte): the hardware's port is that wide.
                taken = width
                if "bits" in r:
                    if fields:
                        raise MapError(f"{rw}: 'bits' on a register with fields (expected one or the other)")
                    msb, lsb = parse_bits(r["bits"], rw)
                    if lsb != 0 or msb >= width:
                        raise MapError(f"{rw}: bits '{r['bits']}' (expected \"N:0\" with N < {width})")
                    taken = msb + 1
                mask = fmask if fields else (1 << taken) - 1
                reset = None
                if "reset" in r:
                    reset = parse_int(r["reset"], rw, "reset")
                    if reset < 0 or reset >> width:
                        raise MapError(f"{rw}: reset 0x{reset:X} wider than {width} bits")
                    if reset & ~mask:
                        raise MapError(f"{rw}: reset 0x{reset:X} sets bits outside "
                                       f"{'the fields' if fields else f'bits {taken - 1}:0'} "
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
                regs.append({"name": rname, "offset": off, "access": acc, "width": width, "used": taken,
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


# ------------------------------------------------------------------------------------- templates
# Every output is a template file in scripts/regmap/ (string.Template: ${name} placeholders) filled
# with the lines the map gives; the lines themselves come from the one-line templates below.

TEMPLATES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "regmap")


def render(name, **fields):
    with open(os.path.join(TEMPLATES, name), encoding="utf-8") as f:
        text = string.Template(f.read()).substitute(source=SOURCE, script=SCRIPT, **fields)
    return text


def lines(items):
    return "\n".join(items)


T = string.Template


# ---------------------------------------------------------------------------------------------- C++

CXX_BLOCK = T("\n// $description\nnamespace $name {\nconstexpr std::uint16_t kBase = 0x$base;\n$addr\n$regs\n}  // namespace $name")
CXX_ADDR_ONE = ("constexpr std::uint16_t addr(std::uint16_t offset) {\n"
                "  return static_cast<std::uint16_t>(kBase + offset);\n}")
CXX_ADDR_MANY = T("constexpr std::uint16_t kStride = 0x$stride;\nconstexpr std::uint16_t kCount = $count;\n"
                  "enum class Port : std::uint8_t { $ports };\n"
                  "constexpr std::uint16_t addr(Port p, std::uint16_t offset) {\n"
                  "  return static_cast<std::uint16_t>(kBase + static_cast<std::uint16_t>(p) * kStride + offset);\n}")
CXX_WIDE = T("constexpr std::uint16_t k${c}Lo = 0x$lo;  // $acc, bits 15:0\n"
             "constexpr std::uint16_t k${c}Hi = 0x$hi;  // $acc, bits 31:16")
CXX_WORD = T("constexpr std::uint16_t k$c = 0x$off;  // $acc")
CXX_RESET = T("constexpr std::uint${w}_t k${c}Reset = 0x$v;")
CXX_FIELD = T("constexpr unsigned k${fc}Shift = $lsb;\nconstexpr std::uint16_t k${fc}Mask = 0x$mask;")
CXX_BIT = T("constexpr std::uint16_t k$fc = 1u << $lsb;")
CXX_USED = T("constexpr std::uint${w}_t k${c}Mask = 0x$mask;  // bits $msb:0 taken, the others read 0")


def gen_header(m):
    blocks = []
    for b in m["blocks"]:
        if b["count"] > 1:
            ports = ", ".join(f"k{camel(n)}" + (" = 0" if i == 0 else "") for i, n in enumerate(b["instances"]))
            addr = CXX_ADDR_MANY.substitute(stride=f"{b['stride']:02X}", count=b["count"], ports=ports)
        else:
            addr = CXX_ADDR_ONE
        regs = []
        for r in b["registers"]:
            c = camel(r["name"])
            if r["width"] == 32:
                regs.append(CXX_WIDE.substitute(c=c, lo=f"{r['offset']:02X}", hi=f"{r['offset'] + 1:02X}", acc=r["access"]))
            else:
                regs.append(CXX_WORD.substitute(c=c, off=f"{r['offset']:02X}", acc=r["access"]))
            if r["reset"] is not None:
                regs.append(CXX_RESET.substitute(w=r["width"], c=c, v=f"{r['reset']:0{r['width'] // 4}X}"))
            if not r["fields"] and r["used"] < r["width"]:
                regs.append(CXX_USED.substitute(w=r["width"], c=c, mask=f"{r['mask']:0{r['width'] // 4}X}",
                                                msb=r["used"] - 1))
            if r["fields"]:
                regs.append(f"namespace {r['name']} {{")
                for f in r["fields"]:
                    fc = camel(f["name"])
                    regs.append(CXX_FIELD.substitute(fc=fc, lsb=f["lsb"], mask=f"{f['mask']:04X}"))
                    if f["width"] == 1:
                        regs.append(CXX_BIT.substitute(fc=fc, lsb=f["lsb"]))
                regs.append(f"}}  // namespace {r['name']}")
        blocks.append(CXX_BLOCK.substitute(description=b["description"], name=b["name"], base=f"{b['base']:03X}",
                                           addr=addr, regs=lines(regs)))
    return render("registers.hpp.tpl", blocks=lines(blocks))


# ------------------------------------------------------------------------------- C++ register file

CXX_BLOCK_ROW = T("    {Block::k$b, 0x$base, 0x$stride, $count},")
CXX_REG_ROW = T("    {Id::k$id, Block::k$b, Access::k$acc, 0x$off, $w, $const, 0x$mask, 0x$reset},")


def gen_regfile(m):
    block_rows, reg_rows, ids = [], [], []
    for b in m["blocks"]:
        B = camel(b["name"])
        block_rows.append(CXX_BLOCK_ROW.substitute(b=B, base=f"{b['base']:03X}", stride=f"{b['stride']:02X}",
                                                   count=b["count"]))
        for r in b["registers"]:
            rid = B + camel(r["name"])
            ids.append(f"  k{rid},")
            reg_rows.append(CXX_REG_ROW.substitute(id=rid, b=B, acc=r["access"].capitalize(), off=f"{r['offset']:02X}",
                                                   w=r["width"], const="true" if r["constant"] else "false",
                                                   mask=f"{r['mask']:X}", reset=f"{(r['reset'] or 0):X}"))
    return render("register_file.hpp.tpl", block_ids=", ".join(f"k{camel(b['name'])}" for b in m["blocks"]),
                  reg_ids=lines(ids), block_count=len(m["blocks"]), block_rows=lines(block_rows),
                  reg_count=len(reg_rows), reg_rows=lines(reg_rows),
                  max_instances=max(b["count"] for b in m["blocks"]),
                  addr_mask=f"0x{(1 << m['address_width']) - 1:X}")


# ---------------------------------------------------------------------------------- SystemVerilog

def reg_instances(b):
    """(signal prefix, address prefix, full base address) per instance of a block."""
    if b["count"] > 1:
        return [(f"{b['name']}_{n}", f"{b['name']}_{n}".upper(), b["base"] + i * b["stride"])
                for i, n in enumerate(b["instances"])]
    return [(b["name"], b["name"].upper(), b["base"])]


def word_suffixes(r):
    return ["_LO", "_HI"] if r["width"] == 32 else [""]


def w1c_bits(r):
    return max(f["msb"] for f in r["fields"]) + 1 if r["fields"] else 16


PKG_ADDR = T("  localparam logic [$a:0] $name = $aw'h$v;")
PKG_INT = T("  localparam int $name = $v;")
PKG_VEC = T("  localparam logic [$w1:0] $name = $w'h$v;")


def gen_pkg(m):
    aw = m["address_width"]
    o = []

    def addr(name, v):
        o.append(PKG_ADDR.substitute(a=aw - 1, name=name, aw=aw, v=f"{v:03X}"))

    for b in m["blocks"]:
        B = b["name"].upper()
        o.append("")
        o.append(f"  // {b['name']}")
        addr(f"{B}_BASE", b["base"])
        if b["count"] > 1:
            addr(f"{B}_STRIDE", b["stride"])
        o.append(PKG_INT.substitute(name=f"{B}_COUNT", v=b["count"]))
        if b["count"] > 1:
            for i, n in enumerate(b["instances"]):
                o.append(PKG_INT.substitute(name=f"{B}_{n.upper()}_IDX", v=i))
        for r in b["registers"]:
            R = f"{B}_{r['name'].upper()}"
            for w, suf in enumerate(word_suffixes(r)):
                addr(f"{R}{suf}_OFFSET", r["offset"] + w)
            for _, P, base in reg_instances(b):
                for w, suf in enumerate(word_suffixes(r)):
                    addr(f"{P}_{r['name'].upper()}{suf}_ADDR", base + r["offset"] + w)
            rw = r["width"]
            o.append(PKG_INT.substitute(name=f"{R}_WIDTH", v=rw))
            if r["fields"] or r["used"] < rw:
                o.append(PKG_INT.substitute(name=f"{R}_BITS", v=w1c_bits(r) if r["fields"] else r["used"]))
            o.append(PKG_VEC.substitute(w1=rw - 1, w=rw, name=f"{R}_MASK", v=f"{r['mask']:0{rw // 4}X}"))
            if r["reset"] is not None:
                o.append(PKG_VEC.substitute(w1=rw - 1, w=rw, name=f"{R}_RESET", v=f"{r['reset']:0{rw // 4}X}"))
            for f in r["fields"]:
                F = f"{R}_{f['name'].upper()}"
                o.append(PKG_INT.substitute(name=f"{F}_LSB", v=f["lsb"]))
                o.append(PKG_INT.substitute(name=f"{F}_WIDTH", v=f["width"]))
                o.append(PKG_VEC.substitute(w1=15, w=16, name=f"{F}_MASK", v=f"{f['mask']:04X}"))
    return render("nf_regmap_pkg.sv.tpl", aw=aw, blocks=lines(o))


SV_PORT = T("  $dir logic $vec$name$sep$comment")
W1C_DECL = T("  logic [15:0] f_${n}_q, f_${n}_clr, f_${n}_set;")
W1C_RESET = T("      f_${n}_q <= 16'h0;\n      f_${n}_clr <= 16'h0;\n      f_${n}_set <= 16'h0;")
W1C_NEXT = T("      f_${n}_q <= ${n}_q;\n"
             "      f_${n}_clr <= (reg_we_i && reg_addr_i == $a) ? reg_wdata_i : 16'h0;\n"
             "      f_${n}_set <= ${n}_set & $hx;")
W1C_ASSERT = T("`ifdef NF_SELFCHECK_REGS\n"
               "      assert ((f_${n}_q & ~${n}_q) == 16'h0);\n"
               "`else\n"
               "      assert ((f_${n}_q & ~f_${n}_clr & ~${n}_q) == 16'h0);\n"
               "`endif\n"
               "      assert ((${n}_q & ~f_${n}_q & ~f_${n}_set) == 16'h0);\n"
               "      assert ((f_${n}_set & ~${n}_q) == 16'h0);\n"
               "      assert ((${n}_q & ~$hx) == 16'h0);")


def w1c_properties(regs):
    """The w1c registers' properties under `ifdef FORMAL (formal.regs, docs/formal.md)."""
    return render("w1c_formal.sv.tpl",
                  decls=lines(W1C_DECL.substitute(n=n) for n, _, _ in regs),
                  resets=lines(W1C_RESET.substitute(n=n) for n, _, _ in regs),
                  nexts=lines(W1C_NEXT.substitute(n=n, a=a, hx=hx) for n, a, hx in regs),
                  asserts=lines(W1C_ASSERT.substitute(n=n, hx=hx) for n, _, hx in regs))


def vec(w):
    return f"[{w - 1}:0]"


def concat(parts):
    """A concatenation of (width, expr) from msb to lsb."""
    return parts[0][1] if len(parts) == 1 else "{" + ", ".join(e for _, e in parts) + "}"


def from_fields(r, field_expr):
    """The 16-bit word of a register with fields, each field's bits from field_expr(f), zeros between."""
    parts, bit = [], 16
    for f in sorted(r["fields"], key=lambda f: -f["msb"]):
        if f["msb"] + 1 < bit:
            parts.append((bit - f["msb"] - 1, f"{bit - f['msb'] - 1}'h0"))
        parts.append((f["width"], field_expr(f)))
        bit = f["lsb"]
    if bit > 0:
        parts.append((bit, f"{bit}'h0"))
    return concat(parts)


def gen_regs(m):
    """nf_regs and the top's wiring include: returns (nf_regs.sv, nf_regs_wiring.svh)."""
    aw = m["address_width"]
    ports = []      # (direction, width, name, comment)
    decls = []      # internal signals
    inputs = []     # the per-instance words assembled from the input ports
    ff = []         # (q, reset expression)
    comb_def = []   # defaults in always_comb
    # The decode under its strobe, so a clock without a bus access tests no address (the Verilated
    # top runs this every clock): writes, the low-word reads that capture a high-word shadow, then
    # the w1c sets (after the clear of the same clock).
    comb_we = []    # under reg_we_i
    comb_re = []    # under reg_re_i
    comb_set = []   # every clock
    read_items = []  # (addr const, expression)
    assigns = []
    w1c = []        # (name, address, mask) of the w1c registers, for their properties

    def flop(name, w, reset):
        decls.append(f"  logic {vec(w)} {name}_d, {name}_q;" if w > 1 else f"  logic {name}_d, {name}_q;")
        ff.append((name, reset))
        comb_def.append(f"    {name}_d = {name}_q;")

    def out_port(b, name, w, per_inst, comment):
        """An output of w bits per instance: per_inst[k] is instance k's expression."""
        ports.append(("output", w * len(per_inst), name, comment))
        assigns.append(f"  assign {name} = {concat([(w, e) for e in reversed(per_inst)])};")

    def in_port(b, name, w, comment):
        """An input of w bits per instance; returns instance k's slice of it."""
        n = b["count"]
        ports.append(("input", w * n, name, comment))
        if n == 1:
            return [name]
        return [f"{name}[{(k + 1) * w - 1}:{k * w}]" if w > 1 else f"{name}[{k}]" for k in range(n)]

    for b in m["blocks"]:
        insts = reg_instances(b)
        for r in b["registers"]:
            acc, w, mask = r["access"], r["width"], r["mask"]
            P = f"{b['name']}_{r['name']}"
            names = [f"{p}_{r['name']}" for p, _, _ in insts]
            fl = r["fields"]
            # Field ports (or one for the register without fields) of a register kind.
            if acc in ("ro", "rc") and not r["constant"]:
                if fl:
                    sl = {f["name"]: in_port(b, f"{P}_{f['name']}_i", f["width"], f"{acc}: bits {f['msb']}:{f['lsb']}")
                          for f in fl}
                    for k, n in enumerate(names):
                        decls.append(f"  logic [15:0] {n}_hw;")
                        inputs.append(f"  assign {n}_hw = {from_fields(r, lambda f: sl[f['name']][k])};")
                else:
                    sl = in_port(b, f"{P}_i", w, acc)
                    for k, n in enumerate(names):
                        decls.append(f"  logic {vec(w)} {n}_hw;")
                        inputs.append(f"  assign {n}_hw = {sl[k]};")
            for k, (p, _, ibase) in enumerate(insts):
                n = names[k]
                # Literal addresses and resets (the package holds the same values by name): nf_regs
                # needs no package, so it lints, simulates and synthesizes as a file on its own.
                a0 = ibase + r["offset"]
                A_ADDR, A_LO_ADDR, A_HI_ADDR = (f"{aw}'h{a0:03X}", f"{aw}'h{a0:03X}", f"{aw}'h{a0 + 1:03X}")
                we = f"(reg_addr_i == {A_ADDR})"
                hx = f"{w}'h{mask:0{w // 4}X}"
                rv = r["reset"] or 0
                rst = f"{w}'h{rv:0{w // 4}X}"
                if acc in ("rw", "rws"):
                    if w == 32:
                        # Two 16-bit halves (Icarus has no constant part-selects in always_*).
                        flop(f"{n}_lo", 16, f"16'h{rv & 0xFFFF:04X}")
                        flop(f"{n}_hi", 16, f"16'h{rv >> 16:04X}")
                        comb_we.append(f"      if (reg_addr_i == {A_LO_ADDR}) "
                                       f"{n}_lo_d = reg_wdata_i & 16'h{mask & 0xFFFF:04X};")
                        comb_we.append(f"      if (reg_addr_i == {A_HI_ADDR}) "
                                       f"{n}_hi_d = reg_wdata_i & 16'h{mask >> 16:04X};")
                        read_items.append((A_LO_ADDR, f"{n}_lo_q"))
                        read_items.append((A_HI_ADDR, f"{n}_hi_q"))
                    else:
                        flop(n, w, rst)
                        comb_we.append(f"      if {we} {n}_d = reg_wdata_i & {hx};")
                        read_items.append((A_ADDR, f"{n}_q"))
                    if acc == "rws":
                        flop(f"{n}_we", 1, "1'b0")
                        comb_def.append(f"    {n}_we_d = 1'b0;")
                        comb_we.append(f"      if {we} {n}_we_d = 1'b1;")
                elif acc == "ro" and r["constant"]:
                    read_items.append((A_ADDR, rst))
                elif acc == "ro":
                    if r["read_strobe"]:
                        decls.append(f"  logic {n}_re;")
                        assigns.append(f"  assign {n}_re = reg_re_i && reg_addr_i == {A_LO_ADDR};")
                    if w == 32:
                        flop(f"{n}_hi", 16, "16'h0")
                        decls.append(f"  logic [15:0] {n}_lo_w, {n}_hi_w;")
                        assigns.append(f"  assign {{{n}_hi_w, {n}_lo_w}} = {n}_hw;")
                        comb_re.append(f"      if (reg_addr_i == {A_LO_ADDR}) {n}_hi_d = {n}_hi_w;")
                        read_items.append((A_LO_ADDR, f"{n}_lo_w"))
                        read_items.append((A_HI_ADDR, f"{n}_hi_q"))
                    else:
                        read_items.append((A_ADDR, f"{n}_hw"))
                elif acc == "rc":
                    decls.append(f"  logic {n}_re;")
                    assigns.append(f"  assign {n}_re = reg_re_i && reg_addr_i == {A_ADDR};")
                    read_items.append((A_ADDR, f"{n}_hw"))
                elif acc == "wo":
                    flop(f"{n}_wdata", 16, "16'h0")
                    flop(f"{n}_we", 1, "1'b0")
                    comb_def.append(f"    {n}_we_d = 1'b0;")
                    comb_we.append(f"      if {we} begin")
                    comb_we.append(f"        {n}_wdata_d = reg_wdata_i & {hx};")
                    comb_we.append(f"        {n}_we_d = 1'b1;")
                    comb_we.append("      end")
                elif acc == "wp":
                    flop(f"{n}_pulse", 16, "16'h0")
                    comb_def.append(f"    {n}_pulse_d = 16'h0;")
                    comb_we.append(f"      if {we} {n}_pulse_d = reg_wdata_i & {hx};")
                elif acc == "w1c":
                    flop(n, 16, "16'h0")
                    decls.append(f"  logic [15:0] {n}_set;")
                    # Clear first, then set: a set in the clock of a clear wins, no event is lost.
                    comb_we.append(f"      if {we} {n}_d = {n}_d & ~reg_wdata_i;")
                    comb_set.append(f"    {n}_d = ({n}_d | {n}_set) & {hx};")
                    read_items.append((A_ADDR, f"{n}_q"))
                    w1c.append((n, A_ADDR, hx))
            # Output ports (and the w1c set inputs), one per field, instances side by side.
            def cut(sig, bits, u):
                return f"{sig}[{u - 1}:0]" if u < bits else sig

            def q_of(n, u=w):
                """The stored value's bits u-1:0 (a 32-bit register as its two halves)."""
                if w == 32:
                    return f"{{{cut(f'{n}_hi_q', 16, u - 16)}, {n}_lo_q}}" if u > 16 else cut(f"{n}_lo_q", 16, u)
                return cut(f"{n}_q", w, u)

            def field_outs(suffix, reg_sig, comment):
                if fl:
                    for f in fl:
                        sel = f"[{f['msb']}:{f['lsb']}]" if f["width"] > 1 else f"[{f['lsb']}]"
                        out_port(b, f"{P}_{f['name']}_{suffix}_o", f["width"], [f"{reg_sig(n, w)}{sel}" for n in names],
                                 f"{comment}: bits {f['msb']}:{f['lsb']}")
                else:
                    full = w if suffix == "q" else 16
                    u = r["used"] if suffix in ("q", "wdata") else full
                    out_port(b, f"{P}_{suffix}_o", u, [reg_sig(n, u) for n in names],
                             f"{comment}: bits {u - 1}:0" if u < full else comment)

            if acc in ("rw", "rws"):
                field_outs("q", q_of, f"{acc}, reset {w}'h{(r['reset'] or 0):0{w // 4}X}")
                if acc == "rws":
                    out_port(b, f"{P}_we_o", 1, [f"{n}_we_q" for n in names], "one clock after the write, with the new q")
            elif acc == "ro" and r["read_strobe"]:
                out_port(b, f"{P}_re_o", 1, [f"{n}_re" for n in names], "the (low-word) read, in the clock of the bus read")
            elif acc == "rc":
                out_port(b, f"{P}_re_o", 1, [f"{n}_re" for n in names], "pop, in the clock of the bus read")
            elif acc == "wo":
                field_outs("wdata", lambda n, u=16: cut(f"{n}_wdata_q", 16, u), "wo, valid with we_o")
                out_port(b, f"{P}_we_o", 1, [f"{n}_we_q" for n in names], "push, one clock after the write")
            elif acc == "wp":
                field_outs("pulse", lambda n, u=16: cut(f"{n}_pulse_q", 16, u), "wp: the bit written 1, one clock after the write")
            elif acc == "w1c":
                sl = in_port(b, f"{P}_set_i", 16, "w1c: bits set by the hardware (fields: nf_regmap_pkg <..>_MASK)")
                for k, n in enumerate(names):
                    inputs.append(f"  assign {n}_set = {sl[k]};")
                out_port(b, f"{P}_q_o", 16, [f"{n}_q" for n in names], "w1c: sticky")
    flop("rdata", 16, "16'h0")

    allp = [("input", 1, "clk_i", ""), ("input", 1, "rst_ni", ""), ("input", 1, "reg_we_i", ""),
            ("input", 1, "reg_re_i", ""), ("input", aw, "reg_addr_i", "word address"),
            ("input", 16, "reg_wdata_i", ""), ("output", 16, "reg_rdata_o", "registered")] + ports
    port_lines = []
    for i, (d, w, name, c) in enumerate(allp):
        port_lines.append(SV_PORT.substitute(dir=f"{d:6}", vec=f"{vec(w)} " if w > 1 else "", name=name,
                                             sep="," if i + 1 < len(allp) else "", comment=f"  // {c}" if c else ""))
    regs = render("nf_regs.sv.tpl", ports=lines(port_lines), decls=lines(decls), inputs=lines(inputs),
                  comb_def=lines(comb_def), comb_we=lines(comb_we), comb_re=lines(comb_re), comb_set=lines(comb_set),
                  read_items=lines(f"        {a}: rdata_d = {e};" for a, e in read_items),
                  ff_reset=lines(f"      {n}_q <= {r};" for n, r in ff),
                  ff_next=lines(f"      {n}_q <= {n}_d;" for n, _ in ff),
                  assigns=lines(assigns), formal=w1c_properties(w1c) if w1c else "")
    # The wiring: one net per port, and the instance.
    bus = {"clk_i": "", "rst_ni": "rst_n", "reg_we_i": "reg_we", "reg_re_i": "reg_re", "reg_addr_i": "reg_addr",
           "reg_wdata_i": "reg_wdata", "reg_rdata_o": "reg_rdata"}
    wdecls = [f"  logic {vec(w) + ' ' if w > 1 else ''}{name[:-2]};" for _, w, name, _ in ports]
    width = max(len(name) for _, _, name, _ in allp)
    conns = []
    for i, (_, _, name, _) in enumerate(allp):
        net = bus.get(name, name[:-2])
        sep = "," if i + 1 < len(allp) else ""
        conns.append(f"    .{name}{sep}" if not net else f"    .{name:{width}} ({net}){sep}")
    wiring = render("nf_regs_wiring.svh.tpl", decls=lines(wdecls), conns=lines(conns))
    return regs, wiring


# ------------------------------------------------------------------------------------------ docs

def md_escape(s):
    return s.replace("|", "\\|")


MD_BLOCK = T("\n\n## $name (base 0x$base)\n\n$description$instances\n\n| Address | Name | Access | Reset | Description |\n"
             "|---|---|---|---|---|\n$rows$fields")
MD_ROW = T("| $addr | $name | $acc | $reset | $desc |")
MD_FIELDS = T("\n\n`$block.$reg` fields:\n\n| Bits | Name | Description |\n|---|---|---|\n$rows")


def gen_doc(m):
    blocks = []
    for b in m["blocks"]:
        insts = ""
        if b["count"] > 1:
            il = ", ".join(f"{i} {n} (0x{b['base'] + i * b['stride']:03X})" for i, n in enumerate(b["instances"]))
            insts = (f"\n\n{b['count']} instances, stride 0x{b['stride']:02X}: {il}. Addresses below are "
                     f"offsets from the instance's base.")
        rows, fields = [], []
        for r in b["registers"]:
            a = r["offset"] if b["count"] > 1 else b["base"] + r["offset"]
            aw = 2 if b["count"] > 1 else 3
            addr = f"0x{a:0{aw}X}" + (f"-0x{a + 1:0{aw}X}" if r["width"] == 32 else "")
            rst = "-" if r["reset"] is None else f"0x{r['reset']:0{r['width'] // 4}X}"
            desc = md_escape(r["description"])
            if r["width"] == 32:
                desc = (desc + " " if desc else "") + "(32-bit)"
            if not r["fields"] and r["used"] < r["width"]:
                desc = (desc + " " if desc else "") + f"Bits {r['used'] - 1}:0 (the others read 0)."
            if r["fields"]:
                fdesc = "; ".join(f"[{f['msb']}:{f['lsb']}] {f['name']}" if f["width"] > 1 else
                                  f"[{f['lsb']}] {f['name']}" for f in r["fields"])
                desc = (desc + " " if desc else "") + f"Fields: {fdesc}."
                frows = [f"| {f['msb']}:{f['lsb']} | {f['name']} | {md_escape(f['description'])} |" if f["width"] > 1
                         else f"| {f['lsb']} | {f['name']} | {md_escape(f['description'])} |" for f in r["fields"]]
                fields.append(MD_FIELDS.substitute(block=b["name"], reg=r["name"], rows=lines(frows)))
            rows.append(MD_ROW.substitute(addr=addr, name=r["name"], acc=r["access"], reset=rst, desc=desc))
        blocks.append(MD_BLOCK.substitute(name=b["name"], base=f"{b['base']:03X}", description=md_escape(b["description"]),
                                          instances=insts, rows=lines(rows), fields="".join(fields)))
    return render("registers.md.tpl", description=md_escape(m["description"]),
                  access_kinds=lines(f"| {k} | {md_escape(v)} |" for k, v in m["access_kinds"].items()),
                  wide_registers=md_escape(m["wide_registers"]), blocks="".join(blocks))


# ----------------------------------------------------------------------------------------- patches

def apply_patch(doc, ops):
    """JSON-patch-like edits on the map: {"op": "replace" | "add" | "remove", "path": "/a/b/...",
    "value": ...}. A path step into a list is an index, or the name of the element (its "name"
    key), so a patch reads /blocks/sys/registers/scratch/offset."""
    for op in ops:
        steps = [s for s in op["path"].split("/") if s]
        node = doc
        for s in steps[:-1]:
            node = step(node, s, op["path"])
        last = steps[-1]
        if isinstance(node, list):
            i = len(node) if last == "-" else index_of(node, last, op["path"])
            if op["op"] == "add":
                node.insert(i, op["value"])
            elif op["op"] == "remove":
                del node[i]
            else:
                node[i] = op["value"]
        elif op["op"] == "remove":
            del node[last]
        else:
            node[last] = op["value"]
    return doc


def index_of(lst, s, path):
    if s.isdigit():
        return int(s)
    for i, x in enumerate(lst):
        if isinstance(x, dict) and x.get("name") == s:
            return i
    raise MapError(f"patch: no element '{s}' on the path {path}")


def step(node, s, path):
    if isinstance(node, list):
        return node[index_of(node, s, path)]
    if s not in node:
        raise MapError(f"patch: no key '{s}' on the path {path}")
    return node[s]




def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", required=True)
    ap.add_argument("--patch", help="a json file {\"patch\": [ops]} applied to the map first (the tests' broken maps)")
    ap.add_argument("--header")
    ap.add_argument("--regfile", help="the C++ register-file model (sim/register_file.hpp)")
    ap.add_argument("--pkg")
    ap.add_argument("--regs")
    ap.add_argument("--wiring")
    ap.add_argument("--doc")
    args = ap.parse_args(argv)
    try:
        with open(args.json, encoding="utf-8") as f:
            doc = json.load(f)
        if args.patch:
            with open(args.patch, encoding="utf-8") as f:
                patch = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        print(f"gen_regmap: {e}", file=sys.stderr)
        return 2
    try:
        if args.patch:
            doc = apply_patch(doc, patch["patch"])
        m = validate(doc)
    except MapError as e:
        for line in str(e).splitlines():
            print(f"gen_regmap: {args.json}: {line}", file=sys.stderr)
        return 2
    regs, wiring = gen_regs(m)
    for path, text in ((args.header, lambda: gen_header(m)), (args.regfile, lambda: gen_regfile(m)), (args.pkg, lambda: gen_pkg(m)), (args.regs, lambda: regs),
                       (args.wiring, lambda: wiring), (args.doc, lambda: gen_doc(m))):
        if path:
            write_if_changed(path, text())
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
