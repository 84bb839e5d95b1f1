#!/usr/bin/env python3
"""Pin-table generator: rtl/top/pins.json -> nf_top's port list, nf_board, the XDC pin lines, the
virtual platform's pin struct and bindings, and docs/fpga-flow.md's pin table. Python 3 standard
library only; every output is a string.Template filled from the table.

    gen_pins.py --json rtl/top/pins.json [--top rtl/top/nf_top.sv] [--board rtl/top/generated/nf_board.sv]
                [--xdc constraints/nf_top_xc7a35t.xdc] [--doc docs/fpga-flow.md]
                [--vp-pins DIR/top_pins.hpp] [--vp-bind DIR/top_bind.hpp] [--check]

--top, --xdc and --doc rewrite only the block between the file's "BEGIN pins" and "END pins" lines
(the rest is hand-written); --board, --vp-pins and --vp-bind are whole generated files. With
--check nothing is written: each output that differs from what the table gives is named and the
exit status is 1. A broken table exits 2 with one line per problem. With no output it only validates.
"""

import argparse
import json
import os
import re
import sys
import textwrap
from string import Template

from gen_output import check_or_write, read

SCRIPT = "scripts/gen_pins.py"
SOURCE = "rtl/top/pins.json"
REFRESH = "cmake --build --preset ci --target pins_files"
MARK = f"generated from {SOURCE} by {SCRIPT} (target pins_files): do not edit"
IDENT = re.compile(r"^[a-z][a-z0-9_]*$")
PKG_PIN = re.compile(r"^[A-Z]{1,2}[0-9]{1,2}$")
# lowRISC port suffixes by direction (DESIGN.md "FPGA conventions").
SUFFIXES = {"in": ("_i", "_ni"), "out": ("_o", "_no"), "inout": ("_io",)}
DEVICE_PORT = re.compile(r"^[a-z][a-z0-9_]*\.[a-z][a-z0-9_]*$")


class TableError(Exception):
    pass


# ------------------------------------------------------------------------------------ the table

def validate(doc):
    """The table as a list of groups of nf_top ports (inouts expanded) plus the board pins, or
    raises TableError listing every problem."""
    errors = []
    iostd = doc.get("iostandard", "LVCMOS33")
    clock = doc.get("clock") or {}
    groups = []
    top_names, board_names, pkg_pins, signals = {}, {}, {}, {}
    for g in doc.get("groups", []):
        gname = g.get("name", "?")
        ports, board = [], []
        for p in g.get("pins", []):
            name = p.get("name", "?")
            where = f"pin '{name}' (group '{gname}')"
            try:
                if not IDENT.match(name):
                    raise TableError(f"{where}: name not lower_snake_case")
                d = p.get("dir")
                if d not in SUFFIXES:
                    raise TableError(f"{where}: dir '{d}' (expected in, out or inout)")
                if not name.endswith(SUFFIXES[d]):
                    raise TableError(f"{where}: dir '{d}' needs a name ending in {' or '.join(SUFFIXES[d])}")
                if name in board_names:
                    raise TableError(f"{where}: duplicate pin name")
                width = p.get("width", 1)
                if not isinstance(width, int) or not 1 <= width <= 32:
                    raise TableError(f"{where}: width {width} (expected 1..32)")
                pins = p.get("pins")
                pins = [pins] if isinstance(pins, str) else pins
                if not isinstance(pins, list) or len(pins) != width:
                    raise TableError(f"{where}: {0 if not isinstance(pins, list) else len(pins)} package pins "
                                     f"for width {width} (expected one per bit, bit 0 first)")
                for pp in pins:
                    if not isinstance(pp, str) or not PKG_PIN.match(pp):
                        raise TableError(f"{where}: package pin '{pp}' malformed (expected e.g. \"AB12\")")
                    if pp in pkg_pins:
                        raise TableError(f"{where}: package pin {pp} already used by '{pkg_pins[pp]}'")
                    pkg_pins[pp] = name
                pull = p.get("pull")
                if pull not in (None, "up", "down"):
                    raise TableError(f"{where}: pull '{pull}' (expected up or down)")
                board_names[name] = True
                bp = {"name": name, "dir": d, "width": width, "pins": pins, "pull": pull,
                      "iostandard": p.get("iostandard", iostd), "async": bool(p.get("async")),
                      "what": p.get("what", ""), "ports": []}
                if d == "inout":
                    sub = p.get("ports") or {}
                    if set(sub) != {"in", "out", "oe"}:
                        raise TableError(f"{where}: an inout needs 'ports' in, out and oe (nf_top's three ports)")
                    expand = [(sub["in"], "in", width), (sub["out"], "out", width), (sub["oe"], "out", 1)]
                else:
                    expand = [(p, d, width)]
                for sp, sd, sw in expand:
                    sname = sp.get("name", "?")
                    sw_where = f"{where}, port '{sname}'" if d == "inout" else where
                    if not IDENT.match(sname) or not sname.endswith(SUFFIXES[sd]):
                        raise TableError(f"{sw_where}: nf_top port name must be lower_snake_case ending in "
                                         f"{' or '.join(SUFFIXES[sd])}")
                    if sname in top_names:
                        raise TableError(f"{sw_where}: duplicate nf_top port")
                    top_names[sname] = True
                    vp = sp.get("vp")
                    if not isinstance(vp, dict):
                        raise TableError(f"{sw_where}: no 'vp' (expected its TopPins signal, or bind 'engine')")
                    bind = vp.get("bind")
                    signal = vp.get("signal")
                    is_clock = bind == "engine"
                    if is_clock:
                        if sname != clock.get("pin") or signal is not None:
                            raise TableError(f"{sw_where}: only the clock ('{clock.get('pin')}') is bound by the engine, "
                                             f"with no signal")
                    else:
                        if not signal or not IDENT.match(signal):
                            raise TableError(f"{sw_where}: vp.signal missing or not lower_snake_case")
                        if signal in signals:
                            raise TableError(f"{sw_where}: vp.signal '{signal}' already used by '{signals[signal]}'")
                        signals[signal] = sname
                        if bind is not None and not DEVICE_PORT.match(bind):
                            raise TableError(f"{sw_where}: vp.bind '{bind}' (expected \"device.port\")")
                        init = vp.get("init")
                        if sw == 1 and not isinstance(init, bool):
                            raise TableError(f"{sw_where}: vp.init {init!r} (expected true or false)")
                        if sw > 1 and (isinstance(init, bool) or not isinstance(init, int)):
                            raise TableError(f"{sw_where}: vp.init {init!r} (expected a number for a bus)")
                    port = {"name": sname, "dir": sd, "width": sw, "what": sp.get("what", bp["what"]),
                            "signal": signal, "init": vp.get("init"), "bind": None if is_clock else bind,
                            "clock": is_clock, "board": bp, "role": sd if d != "inout" else
                            next(k for k, v in (p.get("ports") or {}).items() if v is sp)}
                    ports.append(port)
                    bp["ports"].append(port)
                board.append(bp)
            except TableError as e:
                errors.append(str(e))
        groups.append({"name": gname, "title": g.get("title", gname), "xdc": g.get("xdc", g.get("title", gname)),
                       "pull_note": g.get("pull_note"), "ports": ports, "board": board})
    if clock.get("pin") not in top_names:
        errors.append(f"clock: pin '{clock.get('pin')}' is not in the table (expected one of its input pins)")
    if not isinstance(clock.get("period_ns"), (int, float)) or clock.get("period_ns", 0) <= 0:
        errors.append("clock: period_ns missing (expected the clock period in ns)")
    if errors:
        raise TableError("\n".join(errors))
    outputs = [p for g in groups for p in g["ports"] if p["dir"] == "out"]
    if sum(p["width"] for p in outputs) > 64:
        raise TableError("outputs: more than 64 bits (the fast engine sees a change by one 64-bit compare)")
    return {"module": doc.get("module", "nf_top"), "board_module": doc.get("board_module", "nf_board"),
            "part": doc.get("part", ""), "clock": clock, "groups": groups}


def top_ports(t):
    return [p for g in t["groups"] for p in g["ports"]]


def board_pins(t):
    return [b for g in t["groups"] for b in g["board"]]


def vrange(width):
    return f"[{width - 1}:0]" if width > 1 else ""


def column(rows, key):
    w = max(len(r[key]) for r in rows)
    for r in rows:
        r[key] = r[key].ljust(w)


def gen_header(comment):
    return comment + f" Generated from {SOURCE} by {SCRIPT}: do not edit\n// (change the json, then {REFRESH})."


# ------------------------------------------------------------------------------- SystemVerilog

PORT_LINE = Template("  ${dir} ${type} ${range} ${name}${sep}")
GROUP_LINE = Template("  // ${title}.")
TOP_BLOCK = Template("""\
  // BEGIN pins: ${mark}
${lines}
  // END pins""")


def sv_port_lines(ports, kind):
    rows = [{"dir": {"in": "input ", "out": "output", "inout": "inout "}[p["dir"]], "type": kind,
             "range": vrange(p["width"]), "name": p["name"], "sep": "," if i + 1 < len(ports) else ""}
            for i, p in enumerate(ports)]
    column(rows, "range")
    return [PORT_LINE.substitute(r) for r in rows]


def gen_top_block(t):
    ports = top_ports(t)
    lines = sv_port_lines(ports, "logic")
    out, i = [], 0
    for g in t["groups"]:
        out.append(GROUP_LINE.substitute(title=g["title"]))
        for _ in g["ports"]:
            out.append(lines[i])
            i += 1
    return TOP_BLOCK.substitute(mark=MARK, lines="\n".join(out))


BOARD = Template("""\
`default_nettype none
//${header}
// The board wrapper: ${module} with its inout pins as the bidirectional pins they are on the board
// (constraints/nf_top_xc7a35t.xdc names these ports). The tri-state buffers are the only logic
// here; synthesis maps them to the pins' IOBUFs. Simulation and the virtual platform use
// ${module}, whose pins have no inout.
module ${board_module} (
${ports}
);

${wires}

  ${module} u_top (
${conns}
  );

${assigns}

endmodule
`default_nettype wire
""")
WIRE = Template("  wire ${range} ${name};")
CONN = Template("    .${port}${pad}${expr}${sep}")
TRISTATE = Template("  assign ${pin} = ${oe} ? ${out} : ${width}'h${z};")


def gen_board(t):
    pins = board_pins(t)
    ports = sv_port_lines(pins, "wire")
    wires, conns, assigns = [], [], []
    top = top_ports(t)
    inner = {}
    for b in pins:
        if b["dir"] == "inout":
            byrole = {p["role"]: p for p in b["ports"]}
            out, oe = byrole["out"], byrole["oe"]
            inner[byrole["in"]["name"]] = b["name"]
            inner[out["name"]] = f"{b['name']}_out"
            inner[oe["name"]] = f"{b['name']}_oe"
            wrows = [{"range": vrange(out["width"]), "name": f"{b['name']}_out"},
                     {"range": vrange(1), "name": f"{b['name']}_oe"}]
            column(wrows, "range")
            wires += [WIRE.substitute(r) for r in wrows]
            assigns.append(TRISTATE.substitute(pin=b["name"], oe=f"{b['name']}_oe", out=f"{b['name']}_out",
                                               width=b["width"], z="z" * ((b["width"] + 3) // 4)))
    named = [p for p in top if p["name"] in inner]
    pad_w = max((len(p["name"]) for p in named), default=0)
    for i, p in enumerate(top):
        sep = "," if i + 1 < len(top) else ""
        if p["name"] in inner:
            conns.append(CONN.substitute(port=p["name"], pad=" " * (pad_w - len(p["name"]) + 1),
                                         expr=f"({inner[p['name']]})", sep=sep))
        else:
            conns.append(CONN.substitute(port=p["name"], pad="", expr="", sep=sep))
    return BOARD.substitute(header=gen_header(""), module=t["module"], board_module=t["board_module"],
                            ports="\n".join(ports), wires="\n".join(wires), conns="\n".join(conns),
                            assigns="\n".join(assigns))


# ----------------------------------------------------------------------------------------- XDC

XDC_BLOCK = Template("""\
## BEGIN pins: ${mark}
${groups}

## ---- Asynchronous inputs: each goes into a 2-flop synchronizer (nf_sync2) or the reset synchronizer;
## there is no timing relation to ${clock} to meet.
${false_paths}
## END pins""")
XDC_GROUP = Template("""\

## ---- ${title} ${rule}
${lines}""")
XDC_PIN = Template("set_property -dict {PACKAGE_PIN ${pin} IOSTANDARD ${iostd}} [get_ports ${port}]")
XDC_CLOCK = Template("create_clock -name ${name} -period ${period} -waveform {0.000 ${half}} [get_ports ${port}]")
XDC_PULL = Template("set_property ${pull} true [get_ports ${ports}]")
XDC_FALSE = Template("set_false_path -from [get_ports ${ports}]")


def xdc_list(names):
    return names[0] if len(names) == 1 else "{" + " ".join(names) + "}"


def gen_xdc_block(t):
    blocks = []
    clock = t["clock"]
    for g in t["groups"]:
        rows = []
        for b in g["board"]:
            for bit, pp in enumerate(b["pins"]):
                port = f"{{{b['name']}[{bit}]}}" if b["width"] > 1 else b["name"]
                rows.append({"pin": pp, "iostd": b["iostandard"], "port": port})
        column(rows, "pin")
        lines = [XDC_PIN.substitute(r) for r in rows]
        for b in g["board"]:
            if b["name"] == clock["pin"]:
                p = float(clock["period_ns"])
                lines.append(XDC_CLOCK.substitute(name=clock["name"], period=f"{p:.3f}", half=f"{p / 2:.3f}",
                                                  port=b["name"]))
        pulls = [(k, [b["name"] for b in g["board"] if b["pull"] == k]) for k in ("up", "down")]
        pull_lines = [XDC_PULL.substitute(pull="PULL" + k.upper(), ports=xdc_list(n)) for k, n in pulls if n]
        if pull_lines and g["pull_note"]:
            lines += textwrap.wrap(g["pull_note"], 100, initial_indent="## ", subsequent_indent="## ")
        lines += pull_lines
        title = g["xdc"]
        blocks.append(XDC_GROUP.substitute(title=title, rule="-" * max(4, 92 - len(title)), lines="\n".join(lines)))
    false_paths = []  # one line per group, short enough to read
    for g in t["groups"]:
        names = [b["name"] for b in g["board"] if b["async"]]
        if names:
            false_paths.append(XDC_FALSE.substitute(ports=xdc_list(names)))
    return XDC_BLOCK.substitute(mark=MARK, groups="\n".join(blocks).lstrip("\n"),
                                clock=clock["name"], false_paths="\n".join(false_paths))


def check_xdc_names(t, text, path):
    """Every port the hand-written XDC lines name must be a board pin (a renamed pin fails here)."""
    names = {b["name"] for b in board_pins(t)}
    bad = []
    for m in re.finditer(r"get_ports\s+(\{[^}]*\}|\S+)", text):
        for n in m.group(1).strip("{}").split():
            base = re.sub(r"\[.*\]$", "", n.rstrip("]").split("[")[0])
            if base not in names:
                bad.append(base)
    if bad:
        raise TableError(f"{path}: names ports the table does not have: {', '.join(sorted(set(bad)))}")


# ---------------------------------------------------------------------------------------- docs

DOC_BLOCK = Template("""\
<!-- BEGIN pins: ${mark} -->
| pin (${board_module}) | dir | package pin | pull | what | ${module} port: `TopPins` signal, the device port bound to it (virtual platform) |
|---|---|---|---|---|---|
${rows}

Every pin is ${iostd}; the package pins are a placeholder until the board's pinout is fixed (the
XDC's header). Asynchronous inputs (false paths in the XDC; each passes a synchronizer):
${async_pins}.
<!-- END pins -->""")
DOC_ROW = Template("| `${pin}` | ${dir} | ${pkg} | ${pull} | ${what} | ${vp} |")


def vp_text(p):
    if p["clock"]:
        return f"`{p['name']}`: the engine's clock"
    dev = f", `{p['bind']}`" if p["bind"] else " (no device)"
    return f"`{p['name']}`: `{p['signal']}`{dev}"


def gen_doc_block(t):
    rows = []
    for g in t["groups"]:
        for b in g["board"]:
            pkg = " ".join(b["pins"]) if b["width"] <= 2 else f"{b['pins'][0]} (bit 0) .. {b['pins'][-1]}"
            rows.append(DOC_ROW.substitute(pin=b["name"] + vrange(b["width"]), dir=b["dir"], pkg=pkg,
                                           pull=b["pull"] or "", what=b["what"].replace("|", "\\|"),
                                           vp="; ".join(vp_text(p) for p in b["ports"])))
    iostd = sorted({b["iostandard"] for b in board_pins(t)})
    async_pins = ", ".join(f"`{b['name']}`" for b in board_pins(t) if b["async"])
    return DOC_BLOCK.substitute(mark=MARK, board_module=t["board_module"],
                                module=t["module"], rows="\n".join(rows), iostd=" / ".join(iostd),
                                async_pins=async_pins)


# ------------------------------------------------------------------------------------------ C++

VP_PINS = Template("""\
#pragma once
//${header}
// The signals on ${module}'s pins (docs/fpga-flow.md "The top", docs/vp.md): what the virtual
// platform's device modules and the FPGA engine (the Verilated top) are bound to (top_bind.hpp).
// Multi-bit buses are sc_signal<uint32_t>, the type Verilator's SystemC mode gives 2..32-bit ports.

#include <cstdint>

#include <systemc>

namespace nf::vp {

struct TopPins {
  template <typename T>
  using sig = sc_core::sc_signal<T>;
${members}
};

inline constexpr double kClockHz = ${hz};
inline const sc_core::sc_time kClockPeriod{${period}, sc_core::SC_NS};

}  // namespace nf::vp
""")
VP_GROUP = Template("  // ${title}")
VP_MEMBER = Template("  sig<${type}> ${signal}{\"${signal}\", ${init}};  // ${port}")

VP_BIND = Template("""\
#pragma once
//${header}
// How ${module}'s pins meet TopPins (top_pins.hpp): the two engines' bindings, templates on the
// Verilated model's class (Vnf_top in C++ mode, Vnf_top_sc in SystemC mode), and the devices',
// a template on the platform's set of devices (members named as pins.json's vp.bind says).

#include <cstdint>

#include "vp/top_pins.hpp"

namespace nf::vp::top_bind {

// Fast engine: the pins' values into the model's inputs (before an edge; the clock is the engine's).
template <class Model>
void write_inputs(Model& m, const TopPins& p) {
${inputs}
}

// Fast engine: every output in one word, to see a change with one compare.
template <class Model>
std::uint64_t output_word(const Model& m) {
  return ${word};
}

// Fast engine: the model's outputs onto the pins.
template <class Model>
void read_outputs(const Model& m, TopPins& p) {
${outputs}
}

// SystemC engine: every port but the clock bound to its pin's signal.
template <class Model>
void bind_ports(Model& m, TopPins& p) {
${ports}
}

// The devices: d.<device>.<port> bound to the signal of the pin it drives or reads.
template <class Devices>
void bind_devices(TopPins& p, Devices& d) {
${devices}
}

}  // namespace nf::vp::top_bind
""")


def cpp_uint(width):
    return "std::uint8_t" if width <= 8 else "std::uint16_t" if width <= 16 else "std::uint32_t"


def gen_vp_pins(t):
    members = []
    for g in t["groups"]:
        ps = [p for p in g["ports"] if not p["clock"]]
        if not ps:
            continue
        members.append("")
        members.append(VP_GROUP.substitute(title=g["title"]))
        for p in ps:
            init = ("true" if p["init"] else "false") if p["width"] == 1 else str(p["init"])
            members.append(VP_MEMBER.substitute(type="bool" if p["width"] == 1 else "std::uint32_t",
                                                signal=p["signal"], init=init,
                                                port=p["name"] + vrange(p["width"])))
    period = float(t["clock"]["period_ns"])
    return VP_PINS.substitute(header=gen_header(""), module=t["module"], members="\n".join(members),
                              hz=f"{1e3 / period:g}e6", period=repr(period))


def gen_vp_bind(t):
    ports = [p for p in top_ports(t) if not p["clock"]]
    ins = [p for p in ports if p["dir"] == "in"]
    outs = [p for p in ports if p["dir"] == "out"]
    inputs = []
    for p in ins:
        rd = f"p.{p['signal']}.read()"
        if p["width"] > 1:
            rd = f"static_cast<{cpp_uint(p['width'])}>({rd})"
        inputs.append(f"  m.{p['name']} = {rd};")
    word, shift = [], 0
    for p in outs:
        term = f"std::uint64_t{{m.{p['name']}}}"
        word.append(term if shift == 0 else f"{term} << {shift}")
        shift += p["width"]
    outputs = [f"  p.{p['signal']}.write(m.{p['name']});" for p in outs]
    binds = [f"  m.{p['name']}(p.{p['signal']});" for p in ports]
    devices = [f"  d.{p['bind']}(p.{p['signal']});" for p in ports if p["bind"]]
    return VP_BIND.substitute(header=gen_header(""), module=t["module"], inputs="\n".join(inputs),
                              word=" |\n         ".join(word), outputs="\n".join(outputs),
                              ports="\n".join(binds), devices="\n".join(devices))


# ------------------------------------------------------------------------------------- writing

def replace_block(path, text, block, begin, end):
    """text with the lines from the one `begin` line to the one `end` line replaced by block."""
    lines = text.split("\n")
    b = [i for i, l in enumerate(lines) if l.lstrip().startswith(begin)]
    e = [i for i, l in enumerate(lines) if l.lstrip().startswith(end)]
    if len(b) != 1 or len(e) != 1 or e[0] < b[0]:
        raise TableError(f"{path}: expected one '{begin}' line and, after it, one '{end}' line")
    return "\n".join(lines[:b[0]] + block.split("\n") + lines[e[0] + 1:])





def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", required=True)
    ap.add_argument("--top")
    ap.add_argument("--board")
    ap.add_argument("--xdc")
    ap.add_argument("--doc")
    ap.add_argument("--vp-pins")
    ap.add_argument("--vp-bind")
    ap.add_argument("--check", action="store_true", help="write nothing; exit 1 naming each stale output")
    args = ap.parse_args(argv)
    try:
        doc = json.loads(read(args.json))
    except (OSError, json.JSONDecodeError) as e:
        print(f"gen_pins: {args.json}: {e}", file=sys.stderr)
        return 2
    try:
        t = validate(doc)
        outputs = []  # (path, new text)
        for path, begin, end, gen in ((args.top, "// BEGIN pins", "// END pins", gen_top_block),
                                      (args.xdc, "## BEGIN pins", "## END pins", gen_xdc_block),
                                      (args.doc, "<!-- BEGIN pins", "<!-- END pins", gen_doc_block)):
            if path:
                new = replace_block(path, read(path), gen(t), begin, end)
                if gen is gen_xdc_block:
                    check_xdc_names(t, new, path)
                outputs.append((path, new))
        for path, gen in ((args.board, gen_board), (args.vp_pins, gen_vp_pins), (args.vp_bind, gen_vp_bind)):
            if path:
                outputs.append((path, gen(t)))
    except (TableError, OSError) as e:
        for line in str(e).splitlines():
            print(f"gen_pins: {args.json}: {line}", file=sys.stderr)
        return 2
    return check_or_write("gen_pins", outputs, args.check, SOURCE, REFRESH)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
