"""The generators' reject tests share this: each broken input is a small patch on the live json;
the generator must refuse it with exit 2 and a message naming the problem."""

import copy
import json
import os
import subprocess
import sys


def run_generator(script, args):
    return subprocess.run([sys.executable, script] + args, capture_output=True, text=True)


def report(name, ok, result):
    print(f"{'ok  ' if ok else 'FAIL'} {name}: exit {result.returncode}: {result.stderr.strip()}")
    return not ok


def run_patched(script, live, cases, tmp, extra_args=()):
    """cases: (name, patch(doc) in place, text expected in stderr); returns the number that failed."""
    failed = 0
    for name, patch, expect in cases:
        doc = copy.deepcopy(live)
        patch(doc)
        path = os.path.join(tmp, f"bad_{name}.json")
        with open(path, "w", encoding="utf-8") as f:
            json.dump(doc, f)
        r = run_generator(script, ["--json", path] + list(extra_args))
        failed += report(name, r.returncode == 2 and expect in r.stderr, r)
    return failed


def verdict(failed):
    print("PASS" if not failed else f"{failed} case(s) failed")
    return 1 if failed else 0
