#!/usr/bin/env python3
"""rtl.top_io.rules: scripts/check_top_io.py's rules on small hand-made netlists with known answers
(an output from a flop passes, from a gate fails; an input into a flop passes, into a mux fails; a
listed exception passes; a constant output fails), so the check on the real top can fail."""

import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from check_top_io import check  # noqa: E402


def netlist(ports, cells):
    return {"modules": {"t": {"ports": ports, "cells": cells}}}


def cell(kind, ins, outs):
    conns = {**{k: v for k, v in ins.items()}, **{k: v for k, v in outs.items()}}
    dirs = {**{k: "input" for k in ins}, **{k: "output" for k in outs}}
    return {"type": kind, "connections": conns, "port_directions": dirs}


def main():
    failed = 0

    def expect(name, got, want_count, want_text=""):
        nonlocal failed
        ok = len(got) == want_count and all(want_text in g for g in got)
        print(f"{'ok  ' if ok else 'FAIL'} {name}: {got}")
        failed += not ok

    ports = {"a_i": {"direction": "input", "bits": [2]}, "y_o": {"direction": "output", "bits": [3]}}
    good = netlist(ports, {"ff_in": cell("$dff", {"D": [2], "CLK": [9]}, {"Q": [4]}),
                           "ff_out": cell("$adff", {"D": [4], "CLK": [9]}, {"Q": [3]})})
    expect("flop to flop", check(good, "t"), 0)
    gate_out = netlist(ports, {"ff_in": cell("$dff", {"D": [2], "CLK": [9]}, {"Q": [4]}),
                               "g": cell("$and", {"A": [4], "B": [4]}, {"Y": [3]})})
    expect("gate drives an output", check(gate_out, "t"), 1, "output y_o is driven by $and g")
    mux_in = netlist(ports, {"m": cell("$mux", {"A": [2], "B": [5], "S": [6]}, {"Y": [4]}),
                             "ff_out": cell("$dff", {"D": [4], "CLK": [9]}, {"Q": [3]})})
    expect("input into a mux", check(mux_in, "t"), 1, "input a_i goes into $mux m")
    const_out = netlist({"y_o": {"direction": "output", "bits": ["0"]}}, {})
    expect("constant output", check(const_out, "t"), 1, "a constant")
    listed = netlist({"emif_d_oe_o": {"direction": "output", "bits": [3]},
                      "emif_oe_ni": {"direction": "input", "bits": [2]}},
                     {"g": cell("$not", {"A": [2]}, {"Y": [3]})})
    expect("listed exceptions", check(listed, "t"), 0)
    print("PASS" if not failed else f"{failed} case(s) failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
