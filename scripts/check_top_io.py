#!/usr/bin/env python3
"""rtl.top_io: the FPGA top's pins by construction. After a generic Yosys synthesis of the flattened
top, every output pin must be driven straight by a flip-flop and every input pin must go only into
flip-flops (a synchronizer's first stage, or a register that samples it), so that the XDC's I/O
constraints (constraints/nf_top_xc7a35t.xdc) hold whatever the place and route does inside. The
few pins that are not, by design, are listed below with the reason and the XDC line that covers
them; any other is an error (pin, bit, the cell in between).

    check_top_io.py --top nf_top [--include DIR]... FILE.sv...

Exit 0 when the pins follow the rules, 1 when one does not (each named), 2 on a tool failure.
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile

# Pins that are not a flop's output / only a flop's input, on purpose (the XDC says how they are
# constrained). A new exception needs its reason here and its constraint in the XDC.
OUTPUT_EXCEPTIONS = {
    "emif_d_oe_o": "the data bus enable follows the raw oe_n/ce_n pins through one gate, so the FPGA "
                   "lets go of the bus when the read ends (XDC: set_max_delay -datapath_only 12 ns)",
    "pwm_ah_o": "each gate is a decode of the leg's two state flops, which never change together "
                "(glitch free) and turn every gate off in the unreachable fourth state (XDC: false path)",
    "pwm_al_o": "as pwm_ah_o",
    "pwm_bh_o": "as pwm_ah_o",
    "pwm_bl_o": "as pwm_ah_o",
}
INPUT_EXCEPTIONS = {
    "clk_i": "the clock",
    "emif_a_i": "sampled two clocks after it settled, when the synchronized strobe is seen "
                "(XDC: set_input_delay 5 ns)",
    "emif_ce_ni": "also drives the data bus enable directly (see emif_d_oe_o)",
    "emif_oe_ni": "also drives the data bus enable directly (see emif_d_oe_o)",
}


def is_flop(cell_type):
    # Yosys's generic flip-flops after `synth -run begin:fine`: $dff, $adff, $sdff, $dffe, $adffe,
    # $sdffe, $sdffce, $dffsr, $aldff ... (never a latch: the RTL has none).
    return cell_type.startswith("$") and "dff" in cell_type and "latch" not in cell_type


def check(netlist, top):
    mod = netlist["modules"][top]
    drivers, loads = {}, {}
    for name, cell in mod["cells"].items():
        for pin, bits in cell["connections"].items():
            out = cell["port_directions"].get(pin) == "output"
            for b in bits:
                if isinstance(b, str):
                    continue
                if out:
                    drivers[b] = (name, cell["type"])
                else:
                    loads.setdefault(b, []).append((name, cell["type"]))
    problems = []
    for port, p in mod["ports"].items():
        for i, b in enumerate(p["bits"]):
            where = f"{port}[{i}]" if len(p["bits"]) > 1 else port
            if p["direction"] == "output" and port not in OUTPUT_EXCEPTIONS:
                d = drivers.get(b)
                if isinstance(b, str) or d is None or not is_flop(d[1]):
                    what = "a constant" if isinstance(b, str) else (f"{d[1]} {d[0]}" if d else "nothing")
                    problems.append(f"output {where} is driven by {what}, not a flip-flop")
            elif p["direction"] == "input" and port not in INPUT_EXCEPTIONS:
                for name, t in loads.get(b, []):
                    if not is_flop(t):
                        problems.append(f"input {where} goes into {t} {name}, not only flip-flops")
    return problems


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--top", required=True)
    ap.add_argument("--include", action="append", default=[])
    ap.add_argument("sources", nargs="+")
    a = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "top.json")
        incs = " ".join(f"-I{d}" for d in a.include)
        script = (f"read_verilog -sv {incs} {' '.join(a.sources)}; synth -flatten -top {a.top} -run begin:fine; "
                  f"opt_clean; write_json {out}")
        r = subprocess.run(["yosys", "-q", "-p", script], capture_output=True, text=True)
        if r.returncode != 0:
            sys.stderr.write(f"check_top_io: yosys failed:\n{r.stdout}{r.stderr}")
            return 2
        with open(out, encoding="utf-8") as f:
            netlist = json.load(f)
    problems = check(netlist, a.top)
    ports = netlist["modules"][a.top]["ports"]
    for p in problems:
        print(f"check_top_io: {a.top}: {p}")
    n_out = sum(1 for p in ports.values() if p["direction"] == "output")
    n_in = len(ports) - n_out
    print(f"check_top_io: {a.top}: {n_out} outputs, {n_in} inputs; exceptions by design: "
          f"{', '.join(sorted(OUTPUT_EXCEPTIONS))} (outputs), {', '.join(sorted(INPUT_EXCEPTIONS))} (inputs); "
          + ("PASS" if not problems else f"FAIL: {len(problems)} pin bit(s) break the rule"))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
