#!/usr/bin/env python3
"""docs/coverage.md from a run of the coverage build (the `coverage` target, docs/coverage.md).

  coverage_report.py --build build/coverage --root . --header tests/coverage/coverage_header.md
                     --out docs/coverage.md [--ctest ARGS] [--check]

--ctest ARGS: first delete the counts of an earlier run (*.gcda, *.coverage.dat), then run
`ctest ARGS` in the build (its failures are listed in the report, and do not stop it).
--rerun ARGS: run `ctest ARGS` too, adding to the counts, without deleting anything first.

RTL: every <tb>.coverage.dat the Verilated testbenches wrote (testbench/common/testbench.hpp) is
read as written by Verilator 5.006 (one `C '<key>\\x02<value>\\x01...' <count>` line per point);
each block's figures come from its own testbench; `verilator_coverage -write` merges them all into
rtl_merged.dat, whose figures per file say what every testbench together reaches. Line coverage
counts Verilator's line and branch points, toggle coverage its toggle points (one per bit). Points
inside `ifdef FORMAL` (the properties' monitors, docs/formal.md) are not the design: left out.
C++: gcovr over the gcov counts of refmodel/, dsp/ and sim/.
--check: exit 1 when a figure is below its target (RTL 95 % line, 90 % toggle per block; dsp/ and
refmodel/ 90 % line).
"""
import argparse
import collections
import json
import pathlib
import re
import subprocess
import sys

LINE_TARGET, TOGGLE_TARGET, CPP_TARGET = 95.0, 90.0, 90.0

# The block each testbench is the testbench of (its model's top module).
BLOCKS = collections.OrderedDict([
    ("tb_encoder", "nf_encoder_interp"), ("tb_pwm", "nf_pwm"), ("tb_uart_rx", "nf_uart_rx"),
    ("tb_uart_tx", "nf_uart_tx"), ("tb_fifo", "nf_fifo"), ("tb_frame_asm", "nf_frame_asm"),
    ("tb_serial_port", "nf_serial_port"), ("tb_frame_fifo", "nf_frame_fifo"),
    ("tb_emif_bridge", "nf_emif_bridge"), ("tb_timebase", "nf_timebase"), ("tb_watchdog", "nf_watchdog"),
    ("tb_irq", "nf_irq"), ("tb_tx_port", "nf_tx_port"), ("tb_adc_dual", "nf_adc_dual"),
])


# Line points that no stimulus can reach, left out of the line figures (the report lists them):
# (file name, regex on the source line, why).
WAIVERS = [
    ("nf_cordic_vector.sv", r"^function automatic|^for \(int|^if \(\(\(b >>",
     "a constant function: Verilator runs it while elaborating (the CORDIC's widths and angle "
     "table), never in the model"),
    ("*", r"^always_comb begin$|^function automatic",
     "Verilator 5.006 counts the line of an always_comb or a function only while the model settles at "
     "time 0, before the counts start at the first reset; the statements inside have points of their own"),
    ("nf_pwm_leg.sv", r"^default: state_d = LegOff",
     "the encoding 2'b11 is unreachable: formal.pwm proves state_q != 2'b11"),
    ("nf_uart_rx.sv", r"^default: state_d = StIdle",
     "the encoding 2'd3 is unreachable: formal.uart_rx proves state_q != 2'd3"),
    ("nf_emif_bridge.sv", r"^default: state_d = StIdle",
     "encodings 6 and 7 are unreachable: formal.emif_bridge_pins proves state_q <= StHold"),
    ("nf_frame_asm.sv", r"^default: (v = state|state_d = StScan)",
     "the case covers every value the state register takes (written only with the enum's values)"),
]


def waiver(path, line):
    name = pathlib.Path(path).name
    text = source_line(path, line)
    for f, rx, why in WAIVERS:
        if f in (name, "*") and re.search(rx, text):
            return why
    return None


def formal_lines(path, cache={}):
    """The line numbers of a source file inside `ifdef FORMAL ... `endif (nesting counted)."""
    if path in cache:
        return cache[path]
    lines, inside, depth = set(), False, 0
    try:
        text = pathlib.Path(path).read_text().splitlines()
    except OSError:
        text = []
    for n, line in enumerate(text, 1):
        s = line.strip()
        if not inside and s.startswith("`ifdef FORMAL"):
            inside, depth = True, 0
        elif inside:
            if s.startswith("`ifdef") or s.startswith("`ifndef"):
                depth += 1
            elif s.startswith("`endif"):
                if depth == 0:
                    inside = False
                    lines.add(n)
                    continue
                depth -= 1
        if inside:
            lines.add(n)
    cache[path] = lines
    return lines


def read_dat(path):
    """[(file, line, kind, count, signal)] of a Verilator coverage.dat; kind is 'line', 'toggle' or
    'waived' (a line point of WAIVERS); signal is the toggle point's hierarchy.signal[bit]."""
    points = []
    for raw in pathlib.Path(path).read_text(errors="replace").splitlines():
        m = re.match(r"^C '(.*)' (\d+)$", raw)
        if not m:
            continue
        fields = dict(kv.split("\x02", 1) for kv in m.group(1).split("\x01") if "\x02" in kv)
        page = fields.get("page", "")
        kind = "toggle" if page.startswith("v_toggle") else (
            "line" if page.startswith("v_line") or page.startswith("v_branch") else None)
        if kind is None or "f" not in fields:
            continue
        line = int(fields.get("l", "0"))
        if line in formal_lines(fields["f"]):
            continue
        if kind == "line" and waiver(fields["f"], line):
            kind = "waived"
        points.append((fields["f"], line, kind, int(m.group(2)), f"{fields.get('h', '')}.{fields.get('o', '')}"))
    return points


def figures(points):
    tot = collections.Counter()
    hit = collections.Counter()
    for _, _, kind, count, _ in points:
        tot[kind] += 1
        hit[kind] += count > 0
    pct = {k: (100.0 * hit[k] / tot[k] if tot[k] else 100.0) for k in ("line", "toggle")}
    return pct, tot, hit


def missed_lines(points):
    """{file: sorted line numbers with a line/branch point never reached}"""
    best = collections.defaultdict(int)
    for f, line, kind, count, _ in points:
        if kind == "line":
            best[(f, line)] = max(best[(f, line)], count)
    out = collections.defaultdict(list)
    for (f, line), count in best.items():
        if count == 0:
            out[f].append(line)
    return {f: sorted(v) for f, v in out.items()}


def bit_ranges(bits):
    ranges, start, prev = [], bits[0], bits[0]
    for b in bits[1:] + [None]:
        if b is not None and b == prev + 1:
            prev = b
            continue
        ranges.append(f"{start}" if start == prev else f"{prev}:{start}")
        if b is not None:
            start = prev = b
    return ",".join(reversed(ranges))


def source_line(path, n):
    try:
        return pathlib.Path(path).read_text().splitlines()[n - 1].strip()
    except (OSError, IndexError):
        return ""


def rel(path, root):
    p = pathlib.Path(path).resolve()
    try:
        return str(p.relative_to(root))
    except ValueError:
        return p.name


def rtl_section(build, root, out, failures):
    dats = {p.name.removesuffix(".coverage.dat"): p for p in build.rglob("*.coverage.dat")}
    out.append("## RTL blocks (Verilator line and toggle coverage)\n")
    out.append(f"Targets: {LINE_TARGET:.0f} % line, {TOGGLE_TARGET:.0f} % toggle per block, from its own "
               "testbench (`rtl.tb.<tb>`, every file of the block's model).\n")
    out.append("| block | testbench | line | toggle | line points | toggle points | line points waived |")
    out.append("|---|---|---|---|---|---|---|")
    allpoints = []
    for tb, block in BLOCKS.items():
        if tb not in dats:
            out.append(f"| `{block}` | {tb} | not run | | | | |")
            failures.append(f"{block}: no coverage data from {tb}")
            continue
        pts = read_dat(dats[tb])
        allpoints += pts
        pct, tot, hit = figures(pts)
        out.append(f"| `{block}` | {tb} | {pct['line']:.1f} % | {pct['toggle']:.1f} % | "
                   f"{hit['line']}/{tot['line']} | {hit['toggle']}/{tot['toggle']} | {tot['waived']} |")
        if pct["line"] < LINE_TARGET:
            failures.append(f"{block}: line {pct['line']:.1f} % < {LINE_TARGET} %")
        if pct["toggle"] < TOGGLE_TARGET:
            failures.append(f"{block}: toggle {pct['toggle']:.1f} % < {TOGGLE_TARGET} %")
    # Merged with verilator_coverage: what all testbenches together reach, per file.
    merged = build / "rtl_merged.dat"
    if dats:
        subprocess.run(["verilator_coverage", "-write", str(merged)] + [str(p) for p in dats.values()],
                       check=True, stdout=subprocess.DEVNULL)
        mpts = read_dat(merged)
        byfile = collections.defaultdict(list)
        for p in mpts:
            byfile[p[0]].append(p)
        out.append("\nEvery testbench together (`verilator_coverage -write rtl_merged.dat`), per file:\n")
        out.append("| file | line | toggle | lines never reached |")
        out.append("|---|---|---|---|")
        miss = missed_lines(mpts)
        for f in sorted(byfile, key=lambda x: rel(x, root)):
            pct, _, _ = figures(byfile[f])
            m = miss.get(f, [])
            out.append(f"| `{rel(f, root)}` | {pct['line']:.1f} % | {pct['toggle']:.1f} % | "
                       f"{', '.join(map(str, m)) if m else 'none'} |")
        out.append("\nLines not reached by their own block's testbench (source text as it is now):\n")
        any_missed = False
        for tb, block in BLOCKS.items():
            if tb not in dats:
                continue
            miss = missed_lines(read_dat(dats[tb]))
            for f in sorted(miss, key=lambda x: rel(x, root)):
                for n in miss[f]:
                    out.append(f"- {tb}: `{rel(f, root)}:{n}` `{source_line(f, n)}`")
                    any_missed = True
        if not any_missed:
            out.append("none")
        out.append("\nLine points waived (left out of the figures above; never reached, and why they cannot be):\n")
        waived = sorted({(rel(f, root), n) for f, n, kind, _, _ in mpts if kind == "waived"})
        for f, n in waived:
            path = root / f
            out.append(f"- `{f}:{n}` `{source_line(path, n)}`: {waiver(path, n)}")
        out.append("\nSignal bits that never toggled in their own block's testbench:\n")
        for tb, block in BLOCKS.items():
            if tb not in dats:
                continue
            bits = collections.defaultdict(list)
            for _, _, kind, count, sig in read_dat(dats[tb]):
                if kind == "toggle" and count == 0:
                    m = re.match(r"^dut\.(.*?)(?:\[(\d+)\])?$", sig)
                    name, bit = (m.group(1), m.group(2)) if m else (sig, None)
                    bits[name].append(int(bit) if bit is not None else -1)
            if bits:
                items = []
                for name in sorted(bits):
                    b = sorted(x for x in bits[name] if x >= 0)
                    items.append(f"`{name}`" + (f"[{bit_ranges(b)}]" if b else ""))
                out.append(f"- {tb}: " + ", ".join(items))
        out.append("")


def cpp_section(build, root, out, failures):
    js = build / "gcovr.json"
    subprocess.run(["gcovr", "-r", str(root), "--object-directory", str(build), "-j", "2",
                    "--filter", str(root / "refmodel") + "/", "--filter", str(root / "dsp") + "/",
                    "--filter", str(root / "sim") + "/", "--gcov-ignore-parse-errors",
                    "--json", str(js)], check=True, stdout=subprocess.DEVNULL)
    data = json.loads(js.read_text())
    per_dir = collections.defaultdict(lambda: [0, 0])
    per_file = {}
    uncovered = collections.defaultdict(list)
    for f in data["files"]:
        name = f["file"]
        top = name.split("/", 1)[0]
        lines = [ln for ln in f["lines"] if not ln.get("gcovr/noncode")]
        counts = collections.defaultdict(int)
        for ln in lines:
            counts[ln["line_number"]] += ln["count"]
        tot = len(counts)
        hit = sum(1 for c in counts.values() if c > 0)
        per_dir[top][0] += hit
        per_dir[top][1] += tot
        per_file[name] = (hit, tot)
        uncovered[name] = sorted(n for n, c in counts.items() if c == 0)
    out.append("## C++ (gcov, summarized by gcovr)\n")
    out.append(f"Target: {CPP_TARGET:.0f} % line coverage for dsp/ and refmodel/ (sim/ reported).\n")
    out.append("| folder | line | lines |")
    out.append("|---|---|---|")
    for top in ("refmodel", "dsp", "sim"):
        hit, tot = per_dir.get(top, [0, 0])
        pct = 100.0 * hit / tot if tot else 0.0
        out.append(f"| {top}/ | {pct:.1f} % | {hit}/{tot} |")
        if top != "sim" and pct < CPP_TARGET:
            failures.append(f"{top}/: line {pct:.1f} % < {CPP_TARGET} %")
    out.append("\nPer file (below 100 %):\n")
    out.append("| file | line | lines |")
    out.append("|---|---|---|")
    for name in sorted(per_file):
        hit, tot = per_file[name]
        if tot and hit < tot:
            out.append(f"| `{name}` | {100.0 * hit / tot:.1f} % | {hit}/{tot} |")
    out.append("\nThe lines of dsp/ not reached (line numbers, ranges joined):\n")
    for name in sorted(n for n in uncovered if n.startswith("dsp/")):
        ns = uncovered[name]
        if not ns:
            continue
        ranges, start, prev = [], ns[0], ns[0]
        for n in ns[1:] + [None]:
            if n is not None and n == prev + 1:
                prev = n
                continue
            ranges.append(f"{start}" if start == prev else f"{start}-{prev}")
            if n is not None:
                start = prev = n
        out.append(f"- `{name}`: {', '.join(ranges)}")
    out.append("")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", required=True)
    ap.add_argument("--root", required=True)
    ap.add_argument("--header", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--ctest", help="run ctest with these arguments first (after deleting old counts)")
    ap.add_argument("--rerun", action="append", default=[],
                    help="then run ctest with these arguments too, adding to the counts (e.g. tests that "
                         "timed out under load); a test passing here no longer counts as failed")
    args = ap.parse_args()
    build, root = pathlib.Path(args.build).resolve(), pathlib.Path(args.root).resolve()
    out = [pathlib.Path(args.header).read_text().rstrip() + "\n"]
    failures = []
    runs = []  # (ctest arguments, its output)
    if args.ctest is not None:
        for p in list(build.rglob("*.gcda")) + list(build.rglob("*.coverage.dat")):
            p.unlink()
    else:  # the counts on disk come from the runs logged there
        for log in ["coverage_ctest.log"] + ([] if args.rerun else ["coverage_rerun.log"]):
            if (build / log).exists():
                first, _, text = (build / log).read_text().partition("\n")
                runs.append((first.removeprefix("ctest "), text))
    for kind, ctest_args in ([("ctest", args.ctest)] if args.ctest is not None else []) + \
            [("rerun", a) for a in args.rerun]:
        res = subprocess.run(["ctest"] + ctest_args.split(), cwd=build, text=True,
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        (build / f"coverage_{kind}.log").write_text(f"ctest {ctest_args}\n" + res.stdout)
        runs.append((ctest_args, res.stdout))
    still_failing = set()
    for ctest_args, text in runs:
        summary = re.search(r"(\d+)% tests passed, (\d+) tests failed out of (\d+)", text)
        failed = re.findall(r"^\s+\d+ - (\S+) \(", text, flags=re.M)
        passed = set(re.findall(r"Test +#\d+: (\S+) \.+ +Passed", text))
        still_failing = (still_failing - passed) | set(failed)
        out.append(f"The run: `ctest {ctest_args}` in the coverage build (counts of every run added up): "
                   + (f"{summary.group(3)} tests, {summary.group(2)} failed" if summary else "no summary")
                   + (f" ({', '.join(failed)})" if failed else "") + ".\n")
    failures += [f"test {t} failed in the coverage build" for t in sorted(still_failing)]
    rtl_section(build, root, out, failures)
    cpp_section(build, root, out, failures)
    out.append("## Below target\n")
    out += [f"- {f}" for f in failures] if failures else ["none"]
    pathlib.Path(args.out).write_text("\n".join(out).rstrip() + "\n")
    for f in failures:
        print(f"coverage: {f}", file=sys.stderr)
    return 1 if (args.check and failures) else 0


if __name__ == "__main__":
    sys.exit(main())
