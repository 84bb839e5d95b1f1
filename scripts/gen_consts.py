#!/usr/bin/env python3
"""Block-constants generator: one json per FPGA block (refmodel/<block>/<block>_consts.json) -> the
C++ struct the refmodel's traits inherit (and the HLS kernel uses through them) and the
SystemVerilog package the RTL reads. Python 3 standard library only; the outputs are
string.Template fills.

    gen_consts.py --json refmodel/motor/pwm_consts.json [--header H] [--pkg P] [--check]

The json names its outputs' paths (relative to the repository root, given by --root, default the
script's parent); --header / --pkg override them. With --check nothing is written: each output that
differs from what the json gives is named and the exit status is 1. A broken json exits 2 with
one line per problem.

A constant: name (lower_snake_case; C++ kCamelCase, SV CamelCase), what, and one of
  value   an integer (or a "0x..." string: written in hex in both outputs);
  expr    an integer expression (+ - * << and parentheses) of earlier constants' names;
  values  a list of integers with "length" (a number or an earlier constant's name).
Optional: cpp (its C++ type, default int; std::array element type for values), bits (the SV type
logic [bits-1:0] and the literal's width; without it the SV type is int).
"""

import argparse
import json
import os
import re
import sys
from string import Template

from gen_output import check_or_write, read

SCRIPT = "scripts/gen_consts.py"
REFRESH = "cmake --build --preset ci --target consts_files"
IDENT = re.compile(r"^[a-z][a-z0-9_]*$")
EXPR = re.compile(r"^[a-z0-9_+\-*<() ]+$")
CPP_TYPES = ("int", "std::uint8_t", "std::uint16_t", "std::uint32_t", "std::int32_t", "std::int64_t")


class ConstError(Exception):
    pass


def camel(name):
    return "".join(part.capitalize() for part in name.split("_"))


def translate(expr, style):
    return re.sub(r"[a-z][a-z0-9_]*", lambda m: ("k" if style == "cpp" else "") + camel(m.group(0)), expr)


def validate(doc, src):
    errors = []
    for key in ("block", "what", "namespace", "header", "package", "pkg"):
        if not isinstance(doc.get(key), str) or not doc[key]:
            errors.append(f"{src}: '{key}' missing (expected a string)")
    if errors:
        raise ConstError("\n".join(errors))
    values = {}
    consts = []
    for c in doc.get("constants", []):
        name = c.get("name", "?")
        where = f"{src}: constant '{name}'"
        try:
            if not IDENT.match(name):
                raise ConstError(f"{where}: name not lower_snake_case")
            if name in values:
                raise ConstError(f"{where}: duplicate name")
            kinds = [k for k in ("value", "expr", "values") if k in c]
            if len(kinds) != 1:
                raise ConstError(f"{where}: give exactly one of value, expr, values")
            cpp = c.get("cpp", "int")
            if cpp not in CPP_TYPES:
                raise ConstError(f"{where}: cpp type '{cpp}' (expected one of {', '.join(CPP_TYPES)})")
            bits = c.get("bits")
            if bits is not None and (not isinstance(bits, int) or not 1 <= bits <= 64):
                raise ConstError(f"{where}: bits {bits!r} (expected 1..64)")
            out = {"name": name, "what": c.get("what", ""), "cpp": cpp, "bits": bits, "kind": kinds[0]}
            if "value" in c:
                v = c["value"]
                if isinstance(v, str) and re.fullmatch(r"0x[0-9A-Fa-f_]+", v):
                    out["hex"] = True
                    v = int(v.replace("_", ""), 16)
                if not isinstance(v, int) or isinstance(v, bool):
                    raise ConstError(f"{where}: value {v!r} is not an integer (or a \"0x...\" string)")
                out["value"] = v
            elif "expr" in c:
                e = c["expr"]
                if not isinstance(e, str) or not EXPR.match(e):
                    raise ConstError(f"{where}: expr {e!r} (expected + - * << ( ) of earlier names)")
                for ident in re.findall(r"[a-z][a-z0-9_]*", e):
                    if ident not in values or isinstance(values[ident], list):
                        raise ConstError(f"{where}: expr names '{ident}', not an earlier scalar constant")
                out["expr"] = e
                out["value"] = eval(e, {"__builtins__": {}}, dict(values))  # names and + - * << only
            else:
                vs = c["values"]
                n = c.get("length")
                length = values.get(n) if isinstance(n, str) else n
                if not isinstance(length, int) or isinstance(length, bool):
                    raise ConstError(f"{where}: length {n!r} (expected a number or an earlier constant)")
                if not isinstance(vs, list) or len(vs) != length or not all(isinstance(v, int) for v in vs):
                    raise ConstError(f"{where}: {len(vs) if isinstance(vs, list) else 0} values for length "
                                     f"{length} (expected {length} integers)")
                if bits is None:
                    raise ConstError(f"{where}: values need 'bits' (the width of one entry in the SV table)")
                out["values"] = vs
                out["length"] = n
            v = out["values"] if "values" in out else [out["value"]]
            if bits is not None and any(x < 0 or x >= 1 << bits for x in v):
                raise ConstError(f"{where}: a value does not fit in {bits} unsigned bits")
            values[name] = out["values"] if "values" in out else out["value"]
            consts.append(out)
        except ConstError as e:
            errors.append(str(e))
    if errors:
        raise ConstError("\n".join(errors))
    return {"src": src, "block": doc["block"], "what": doc["what"], "namespace": doc["namespace"],
            "header": doc["header"], "package": doc["package"], "pkg": doc["pkg"], "consts": consts}


def wrap_comment(text, indent, width=100):
    words, lines, line = text.split(), [], ""
    for w in words:
        if line and len(indent) + 3 + len(line) + 1 + len(w) > width:
            lines.append(line)
            line = w
        else:
            line = f"{line} {w}" if line else w
    if line:
        lines.append(line)
    return [f"{indent}// {l}" for l in lines]


# ------------------------------------------------------------------------------------------ C++

HEADER = Template("""\
#pragma once
// Generated from ${src} by ${script}: do not edit
// (change the json, then ${refresh}).
${intro}

${includes}
namespace ${namespace} {

struct Consts {
${members}
};

}  // namespace ${namespace}
""")
CPP_SCALAR = Template("  static constexpr ${type} k${name} = ${value};")
CPP_ARRAY = Template("  static constexpr std::array<${type}, ${length}> k${name} = {\n${rows}};")


def cpp_rows(values, indent="      ", width=100):
    """The values, comma separated, in lines of at most width characters."""
    rows, line = [], indent
    for i, v in enumerate(values):
        item = f"{v}," if i + 1 < len(values) else f"{v}"
        if len(line) + len(item) + 1 > width and line.strip():
            rows.append(line.rstrip())
            line = indent
        line += item + " "
    rows.append(line.rstrip())
    return "\n".join(rows)


def cpp_literal(c):
    if c.get("hex"):
        return f"0x{c['value']:0{((c['bits'] or 32) + 3) // 4}X}" + ("u" if "uint" in c["cpp"] else "")
    return str(c["value"])


def gen_header(m):
    members = []
    arrays = False
    for c in m["consts"]:
        members += wrap_comment(c["what"], "  ")
        if c["kind"] == "values":
            arrays = True
            length = f"k{camel(c['length'])}" if isinstance(c["length"], str) else str(c["length"])
            members.append(CPP_ARRAY.substitute(type=c["cpp"], length=length, name=camel(c["name"]),
                                                rows=cpp_rows(c["values"])))
        else:
            value = translate(c["expr"], "cpp") if c["kind"] == "expr" else cpp_literal(c)
            members.append(CPP_SCALAR.substitute(type=c["cpp"], name=camel(c["name"]), value=value))
    includes = ("#include <array>\n" if arrays else "") + "#include <cstdint>\n"
    intro = "\n".join(wrap_comment(
        f"The constants of {m['what']}: the refmodel and, through it, the HLS kernel take them from "
        f"here, and the RTL reads the same numbers from the package {m['package']} ({m['pkg']}).", ""))
    return HEADER.substitute(src=m["src"], script=SCRIPT, refresh=REFRESH, intro=intro, includes=includes, namespace=m["namespace"], members="\n".join(members))


# ------------------------------------------------------------------------------- SystemVerilog

PKG = Template("""\
`default_nettype none
// Generated from ${src} by ${script}: do not edit
// (change the json, then ${refresh}).
${intro}
package ${package};
  // Every constant of the block is here and each module uses some: Verilator would call the others
  // unused in that module's lint.
  /* verilator lint_off UNUSEDPARAM */
${members}

  /* verilator lint_on UNUSEDPARAM */
endpackage
`default_nettype wire
""")
SV_INT = Template("  localparam int ${name} = ${value};")
SV_BITS = Template("  localparam logic [${msb}:0] ${name} = ${value};")
SV_TABLE = Template("  localparam logic [${length}*${bits}-1:0] ${name} = {\n${rows}\n  };")


def gen_pkg(m):
    members = []
    for c in m["consts"]:
        members.append("")
        what = c["what"]
        if c["kind"] == "values":
            what += f" Entry i in bits [{c['bits']}i+{c['bits'] - 1} : {c['bits']}i]."
        members += wrap_comment(what, "  ")
        name = camel(c["name"])
        if c["kind"] == "values":
            length = camel(c["length"]) if isinstance(c["length"], str) else str(c["length"])
            items = [f"{c['bits']}'d{v}" for v in reversed(c["values"])]
            rows = cpp_rows(items, indent="    ")
            members.append(SV_TABLE.substitute(length=length, bits=c["bits"], name=name, rows=rows))
        elif c["bits"] is not None:
            value = (f"{c['bits']}'({translate(c['expr'], 'sv')})" if c["kind"] == "expr"
                     else f"{c['bits']}'h{c['value']:0{(c['bits'] + 3) // 4}X}" if c.get("hex")
                     else f"{c['bits']}'d{c['value']}")
            members.append(SV_BITS.substitute(msb=c["bits"] - 1, name=name, value=value))
        else:
            value = translate(c["expr"], "sv") if c["kind"] == "expr" else str(c["value"])
            members.append(SV_INT.substitute(name=name, value=value))
    intro = "\n".join(wrap_comment(
        f"The constants of {m['what']}: the same numbers as the refmodel's {m['header']}. Read it "
        f"before the block's files (every tool); use the names qualified ({m['package']}::Name).", ""))
    return PKG.substitute(src=m["src"], script=SCRIPT, refresh=REFRESH, intro=intro, package=m["package"], members="\n".join(members))


# ------------------------------------------------------------------------------------- writing




def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", required=True, nargs="+")
    ap.add_argument("--root", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap.add_argument("--header", help="only with one --json")
    ap.add_argument("--pkg", help="only with one --json")
    ap.add_argument("--check", action="store_true", help="write nothing; exit 1 naming each stale output")
    args = ap.parse_args(argv)
    outputs = []
    for path in args.json:
        src = os.path.relpath(os.path.abspath(path), args.root)
        if src.startswith(".."):
            src = os.path.abspath(path)
        try:
            m = validate(json.loads(read(path)), src)
        except (OSError, json.JSONDecodeError, ConstError) as e:
            for line in str(e).splitlines():
                print(f"gen_consts: {line}", file=sys.stderr)
            return 2
        outputs.append((args.header or os.path.join(args.root, m["header"]), gen_header(m)))
        outputs.append((args.pkg or os.path.join(args.root, m["pkg"]), gen_pkg(m)))
    return check_or_write("gen_consts", outputs, args.check, "its json", REFRESH)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
