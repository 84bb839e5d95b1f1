#!/usr/bin/env python3
"""consts.reject_bad_input: each broken constants json, a small patch on the live
refmodel/encoder/encoder_consts.json, must be refused by scripts/gen_consts.py with exit 2 and a
message naming the problem.

    reject_test.py --script scripts/gen_consts.py --json refmodel/encoder/encoder_consts.json
"""

import argparse
import copy
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from reject_cases import run_patched, verdict  # noqa: E402


def const(doc, name):
    return next(c for c in doc["constants"] if c["name"] == name)


def patch_table_length(doc):
    const(doc, "atan")["values"].pop()


def patch_fit(doc):
    const(doc, "inv_gain")["value"] = 1 << 18


def patch_expr_name(doc):
    const(doc, "angle_bits")["expr"] = "phase_bits + no_such_bits"


def patch_duplicate(doc):
    doc["constants"].append(copy.deepcopy(const(doc, "guard_bits")))


def patch_kind(doc):
    const(doc, "max_step")["expr"] = "phase_bits"


CASES = [
    ("table_length", patch_table_length, "15 values for length 16"),
    ("fit", patch_fit, "does not fit in 18 unsigned bits"),
    ("expr_name", patch_expr_name, "expr names 'no_such_bits'"),
    ("duplicate", patch_duplicate, "constant 'guard_bits': duplicate name"),
    ("kind", patch_kind, "give exactly one of value, expr, values"),
]


def main(argv):
    ap = argparse.ArgumentParser()
    ap.add_argument("--script", required=True)
    ap.add_argument("--json", required=True)
    a = ap.parse_args(argv)
    with open(a.json, encoding="utf-8") as f:
        live = json.load(f)
    with tempfile.TemporaryDirectory() as tmp:
        # --check against outputs in tmp: a refused json never gets as far as comparing.
        failed = run_patched(a.script, live, CASES, tmp,
                             ["--check", "--header", os.path.join(tmp, "h.hpp"), "--pkg", os.path.join(tmp, "p.sv")])
    return verdict(failed)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
