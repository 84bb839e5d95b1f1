"""What the generators (gen_regmap.py, gen_pins.py, gen_consts.py) share for their outputs."""
import os
import sys


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def write_if_changed(path, text):
    # Unchanged outputs keep their timestamps, so a json edit that changes nothing rebuilds nothing.
    if os.path.exists(path) and read(path) == text:
        return
    d = os.path.dirname(path)
    if d:
        os.makedirs(d, exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def check_or_write(tool, outputs, check, source, refresh):
    """outputs: (path, text). With check, name each stale output (exit 1) and write nothing;
    otherwise write what changed (exit 0)."""
    if check:
        stale = [p for p, text in outputs if not os.path.exists(p) or read(p) != text]
        for p in stale:
            print(f"{tool}: {p} is stale against {source}; refresh it with\n  {refresh}", file=sys.stderr)
        if not stale:
            print(f"{tool}: {len(outputs)} outputs current against {source}")
        return 1 if stale else 0
    for path, text in outputs:
        write_if_changed(path, text)
    return 0
