"""What the generators (gen_regmap.py, gen_pins.py, gen_consts.py) share for their outputs."""
import os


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
