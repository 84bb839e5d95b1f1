#!/usr/bin/env python3
"""The same scenario from 8 resting angles of the dial (0..360 deg), through the real firmware at
either fidelity: the home to the index mark must make the headings independent of where the dial
rested (issue 10). Each run is `northfinder simulate --json` on a copy of the scenario with
base.initial_dial_deg set; rtl runs take minutes each (one per process: SystemC elaborates once),
two at a time. Prints each run and the largest pairwise difference in units of that pair's
combined 1-sigma (the acceptance: below 3).

  bench/firmware/resting_angles.py NORTHFINDER SCENARIO.json [--fidelity model|rtl] [--jobs 2] [--json]
"""
import argparse
import itertools
import json
import math
import os
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor


def run(northfinder, scenario, angle, fidelity, workdir):
    with open(scenario) as f:
        s = json.load(f)
    s.setdefault("base", {})["initial_dial_deg"] = angle
    path = os.path.join(workdir, f"rest_{angle:g}.json")
    with open(path, "w") as f:
        json.dump(s, f)
    p = subprocess.run([northfinder, "simulate", "--scenario", path, "--fidelity", fidelity, "--json", "--quiet"],
                       capture_output=True, text=True)
    if not p.stdout.strip():
        return {"initial_dial_deg": angle, "error": p.stderr.strip()}
    r = json.loads(p.stdout)
    r["initial_dial_deg"] = angle
    r["exit_status"] = p.returncode
    return r


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("northfinder")
    ap.add_argument("scenario")
    ap.add_argument("--fidelity", default="model", choices=["model", "rtl"])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    angles = [45.0 * k + 10.0 for k in range(8)]
    with tempfile.TemporaryDirectory() as d, ThreadPoolExecutor(max_workers=a.jobs) as pool:
        runs = list(pool.map(lambda x: run(a.northfinder, a.scenario, x, a.fidelity, d), angles))
    bad = [r for r in runs if r.get("heading_deg") is None]
    worst = 0.0
    for x, y in itertools.combinations([r for r in runs if r.get("heading_deg") is not None], 2):
        diff = (x["heading_deg"] - y["heading_deg"] + 180.0) % 360.0 - 180.0
        worst = max(worst, abs(diff) / math.hypot(x["sigma_deg"], y["sigma_deg"]))
    summary = {"scenario": a.scenario, "fidelity": a.fidelity, "worst_pair_sigmas": worst,
               "runs_without_heading": len(bad),
               "runs": [{k: r.get(k) for k in ("initial_dial_deg", "heading_deg", "sigma_arcsec", "error_arcsec",
                                               "state", "fault", "instrument_s", "wall_s", "verdict")} for r in runs]}
    if a.json:
        print(json.dumps(summary, indent=2))
    else:
        for r in summary["runs"]:
            h = r["heading_deg"]
            print(f"rest {r['initial_dial_deg']:6.1f} deg: " +
                  (f"heading {h:9.4f} deg  sigma {r['sigma_arcsec']:6.1f}\"  error {r['error_arcsec']:+7.1f}\"  "
                   f"{r['instrument_s']:.2f} s instrument, {r['wall_s']:.0f} s wall" if h is not None
                   else f"no heading: {r.get('verdict') or r}"))
        print(f"{a.fidelity} fidelity: largest pairwise difference {worst:.2f} sigma of the pair (acceptance < 3)")
    return 1 if bad or worst >= 3.0 else 0


if __name__ == "__main__":
    sys.exit(main())
