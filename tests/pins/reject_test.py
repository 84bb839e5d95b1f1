#!/usr/bin/env python3
"""pins.reject_bad_input: each broken table, a small patch on the live rtl/top/pins.json, must be
refused by scripts/gen_pins.py with exit 2 and a message naming the problem; and a hand-written XDC
line that names a port the table lacks must be refused too.

    reject_test.py --script scripts/gen_pins.py --json rtl/top/pins.json --xdc constraints/nf_top_xc7a35t.xdc
"""

import argparse
import copy
import json
import os
import subprocess
import sys
import tempfile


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


def run(script, args):
    return subprocess.run([sys.executable, script] + args, capture_output=True, text=True)


def main(argv):
    ap = argparse.ArgumentParser()
    ap.add_argument("--script", required=True)
    ap.add_argument("--json", required=True)
    ap.add_argument("--xdc", required=True)
    a = ap.parse_args(argv)
    with open(a.json, encoding="utf-8") as f:
        live = json.load(f)
    failed = 0
    with tempfile.TemporaryDirectory() as tmp:
        for name, patch, expect in CASES:
            doc = copy.deepcopy(live)
            patch(doc)
            path = os.path.join(tmp, f"bad_{name}.json")
            with open(path, "w", encoding="utf-8") as f:
                json.dump(doc, f)
            r = run(a.script, ["--json", path])
            ok = r.returncode == 2 and expect in r.stderr
            print(f"{'ok  ' if ok else 'FAIL'} {name}: exit {r.returncode}: {r.stderr.strip()}")
            failed += not ok
        with open(a.xdc, encoding="utf-8") as f:
            xdc = f.read()
        bad_xdc = os.path.join(tmp, "bad.xdc")
        with open(bad_xdc, "w", encoding="utf-8") as f:
            f.write(xdc + "set_false_path -to [get_ports {pwm_ah_o no_such_pin_o}]\n")
        r = run(a.script, ["--json", a.json, "--xdc", bad_xdc, "--check"])
        ok = r.returncode == 2 and "no_such_pin_o" in r.stderr
        print(f"{'ok  ' if ok else 'FAIL'} xdc_names: exit {r.returncode}: {r.stderr.strip()}")
        failed += not ok
    print("PASS" if not failed else f"{failed} case(s) failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
