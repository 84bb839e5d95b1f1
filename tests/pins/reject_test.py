#!/usr/bin/env python3
"""pins.reject_bad_input: each broken table, a small patch on the live rtl/top/pins.json, must be
refused by scripts/gen_pins.py with exit 2 and a message naming the problem; and a hand-written XDC
line that names a port the table lacks must be refused too.

    reject_test.py --script scripts/gen_pins.py --json rtl/top/pins.json --xdc constraints/nf_top_xc7a35t.xdc
"""

import argparse
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from reject_cases import report, run_generator, run_patched, verdict  # noqa: E402


def pin(doc, name):
    for g in doc["groups"]:
        for p in g["pins"]:
            if p["name"] == name:
                return p
    raise KeyError(name)


def patch_suffix(doc):
    pin(doc, "fog_rxd_i")["name"] = "fog_rxd"


def patch_package_pin(doc):
    pin(doc, "incl_rxd_i")["pins"] = pin(doc, "fog_rxd_i")["pins"]


def patch_width(doc):
    pin(doc, "emif_a_i")["width"] = 13


def patch_signal(doc):
    pin(doc, "gps_rxd_i")["vp"]["signal"] = "fog_rxd"


def patch_bind(doc):
    pin(doc, "adc_cs_no")["vp"]["bind"] = "adc"


def patch_inout(doc):
    del pin(doc, "emif_d_io")["ports"]["oe"]


CASES = [
    ("suffix", patch_suffix, "dir 'in' needs a name ending in _i or _ni"),
    ("package_pin", patch_package_pin, "package pin H13 already used by 'fog_rxd_i'"),
    ("width", patch_width, "12 package pins for width 13"),
    ("signal", patch_signal, "vp.signal 'fog_rxd' already used by 'fog_rxd_i'"),
    ("bind", patch_bind, "vp.bind 'adc' (expected \"device.port\")"),
    ("inout", patch_inout, "an inout needs 'ports' in, out and oe"),
]


def main(argv):
    ap = argparse.ArgumentParser()
    ap.add_argument("--script", required=True)
    ap.add_argument("--json", required=True)
    ap.add_argument("--xdc", required=True)
    a = ap.parse_args(argv)
    with open(a.json, encoding="utf-8") as f:
        live = json.load(f)
    with tempfile.TemporaryDirectory() as tmp:
        failed = run_patched(a.script, live, CASES, tmp)
        with open(a.xdc, encoding="utf-8") as f:
            xdc = f.read()
        bad_xdc = os.path.join(tmp, "bad.xdc")
        with open(bad_xdc, "w", encoding="utf-8") as f:
            f.write(xdc + "set_false_path -to [get_ports {pwm_ah_o no_such_pin_o}]\n")
        r = run_generator(a.script, ["--json", a.json, "--xdc", bad_xdc, "--check"])
        failed += report("xdc_names", r.returncode == 2 and "no_such_pin_o" in r.stderr, r)
    return verdict(failed)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
