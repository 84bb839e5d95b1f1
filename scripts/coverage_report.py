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
Toggle points that cannot move (TOGGLE_WAIVERS: constant by design, or counter bits beyond any
run's reach whose behaviour a proof or a directed case covers) are left out of the after-waiver
toggle figures; the report gives each block's raw figure beside it and lists every waived group.
--check: exit 1 when a figure is below its target (RTL 95 % line, 90 % toggle after waivers per
block; dsp/ and refmodel/ 90 % line).
"""
import argparse
import collections
import json
import pathlib
import re
import subprocess
import sys

LINE_TARGET, TOGGLE_TARGET, CPP_TARGET = 95.0, 90.0, 90.0

# The block each testbench is the testbench of (its model's top module): from --testbench
# tb=module, one per nf_rtl_testbench() registration (the coverage target passes them).
BLOCKS = collections.OrderedDict()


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
    ("nf_frame_scan.svh", r"^default:\s+v = state",
     "checksum kinds 5-7 make a profile that is not valid (profile_is_valid): no testbench drives one"),
]


# Toggle points left out of the after-waiver toggle figures (the report lists them, with the raw
# figures beside): (file name, regex searched in the signal's hierarchical name below the testbench's
# `dut`, bits as "hi:lo,b,..." or None for every bit, why). A bit is waived only when it cannot
# toggle in a run: constant by design, or a counter bit that needs more events than a run can give
# (say how many, and what proves or tests the counter instead).
COUNTER32_WHY = ("a 32-bit event counter (+1 per event, wrapping at 2^32): bit k first rises after 2^k events "
                 "of one kind, so bits 31:17 need 1.3x10^5 to 2.1x10^9 of them; tb_frame_asm's directed bursts "
                 "take every counter through bit 16 at a byte a step, the same adder for every bit")
TOGGLE_WAIVERS = [
    # nf_encoder_interp: the CORDIC (nf_cordic_vector) and the tracker.
    ("nf_cordic_vector.sv|nf_encoder_interp.sv|nf_encoder_track.sv",
     r"^nf_encoder_interp\.(cordic_x|u_cordic\.x_o|u_track\.x_i)$", "23",
     "x >= 0 and x < K sqrt(2) 2^21 < 2^23 in every iteration (the 24-bit width bound of "
     "nf_cordic_vector.sv): the sign bit is 0"),
                # nf_frame_engine (nf_frame_asm is it on one port, also inside nf_serial_port): every port's
    # counters side by side in one vector (port j in bits 32j+31..32j).
    ("nf_frame_engine.sv", r"\.cnt_(good|checksum|skipped|overrun|line_err)_o$",
     ",".join(f"{32 * j + 31}:{32 * j + 17}" for j in range(8)),
     COUNTER32_WHY + "; tb_frame_engine's at a byte a slot on every port"),
        ("nf_frame_engine.sv", r"\.rd_byte_q$", "31:10",
     "the ring's byte memory is 32 bits wide for Yosys's xc7 mapping; bits 31:10 are written 0"),
    ("nf_serial_port.sv", r"^nf_serial_port\.cnt_(good|checksum|skipped|overrun|line_err)_o$", "31:17",
     COUNTER32_WHY + " (the port's outputs are its frame engine's counters)"),
    # The UARTs (also inside the ports).
    ("nf_uart_(rx|tx).sv", r"\.last_bit$", "3:2",
     "last_bit = 9 + parity + stop2 is 9, 10 or 11: bit 3 is always 1, bit 2 always 0"),
    ("nf_baud_gen.sv", r"u_rx\.u_baud\.clear_i$|^nf_uart_rx\.u_baud\.clear_i$", None,
     "the receiver ties its baud generator's clear_i to 0"),
    ("nf_uart_tx.sv", r"\.load$", "10:9", "the character's two top bits are stop bits, the constant 1"),
    ("nf_uart_tx.sv", r"\.shifted$", "10", "the shift register fills with stop bits, the constant 1"),
    # nf_frame_fifo.
    ("nf_frame_fifo.sv", r"^nf_frame_fifo\.rd_word_o$", "14:10", "rd_word_o is {valid, 5'b0, last, first, data}"),
    ("nf_frame_fifo.sv|nf_fifo.sv", r"^nf_frame_fifo\.(d_overrun_count|u_data\.(ovr_count_[dq]|overrun_count_o))$", None,
     "not the design: nf_frame_fifo leaves the data FIFO's own overrun count unconnected (`unused`: overflow_o "
     "and drop_count_o say what is lost), so synthesis removes it; tb_fifo takes the same counter through all "
     "16 bits and its wrap"),
    ("nf_frame_fifo.sv", r"^nf_frame_fifo\.t_overrun(_count)?$", None,
     "the time FIFO never overruns: a frame is kept only with a free time entry (formal.frame_fifo proves "
     "it, nf_frame_fifo.sv: \"The time FIFO never overruns\")"),
    ("nf_fifo.sv|nf_frame_fifo.sv",
     r"^nf_frame_fifo\.(u_time\.(overrun_[dqo]|overrun_count_o|ovr_count_[dq]|drop|gap_[dq]|rd_gap_o)|t_gap)$", None,
     "the time FIFO never overruns (formal.frame_fifo), so its overrun flag, count, drop and gap stay 0"),
    ("nf_fifo.sv", r"^nf_frame_fifo\.u_time\.(wr_word|rd_word_q)$", "32",
     "the time FIFO's stored gap bit: it never overruns (formal.frame_fifo)"),
    ("nf_fifo.sv", r"^nf_frame_fifo\.u_time\.clear_overrun_i$", None, "tied to 0: the time FIFO never overruns"),
    # nf_timebase, nf_watchdog, nf_irq, nf_pwm.
    ("nf_timebase.sv", r"^nf_timebase\.time_[dqo]$", "31:17",
     "bit k of the microsecond count first rises after 2^k us = 100 x 2^k clocks: bits 31:17 need 1.3x10^7 "
     "to 2.1x10^11 clocks (the wrap 4.3x10^11); formal.timebase proves time_o + 1 modulo 2^32 from every "
     "value, the wrap included"),
    ("nf_watchdog.sv", r"^nf_watchdog\.ms_[dq]$", "15:12",
     "bit k of the millisecond count needs 2^k ms without a kick, 1000 x 2^k clocks at a tick every clock: "
     "bits 15:12 need 4.1x10^6 to 3.3x10^7 clocks; formal.watchdog_1000 proves the expiry for every timeout "
     "with the real 1000 us per ms"),
    ("nf_irq.sv", r"^nf_irq\.(raw_o|status_set_o)$", "15:9", "tied to 0 above the 9 sources ({(16 - N){1'b0}, ...})"),
    ("nf_irq.sv", r"^nf_irq\.status_q_i$", "15:9",
     "nf_regs holds sys.irq_status bits 15:9 at 0 (no source; formal.regs proves bits outside the mask stay 0)"),
]


def parse_bits(spec):
    """The bit numbers of "hi:lo,b,..." (None: every bit; a (text, function of the signal's regex
    match) pair: bits that depend on the signal, e.g. on a stage number)."""
    if spec is None or isinstance(spec, tuple):
        return spec
    out = set()
    for part in spec.split(","):
        hi, _, lo = part.partition(":")
        out.update(range(int(lo or hi), int(hi) + 1))
    return out


TOGGLE_WAIVER_BITS = [parse_bits(w[2]) for w in TOGGLE_WAIVERS]


def split_signal(sig):
    """'dut.a.b[3]' -> ('a.b', 3); a one-bit signal has bit None."""
    m = re.match(r"^(?:dut\.)?(.*?)(?:\[(\d+)\])?$", sig)
    return m.group(1), (int(m.group(2)) if m.group(2) is not None else None)


def toggle_waiver(path, sig):
    """The index in TOGGLE_WAIVERS of the waiver of a toggle point, or None."""
    name = pathlib.Path(path).name
    signal, bit = split_signal(sig)
    for i, (f, rx, _, _) in enumerate(TOGGLE_WAIVERS):
        if not re.fullmatch(f, name):
            continue
        m = re.search(rx, signal)
        if not m:
            continue
        bits = TOGGLE_WAIVER_BITS[i]
        if isinstance(bits, tuple):
            bits = bits[1](m)
        if bits is None or (bit if bit is not None else 0) in bits:
            return i
    return None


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
    """[(file, line, kind, count, signal)] of a Verilator coverage.dat; kind is 'line', 'toggle',
    'waived' (a line point of WAIVERS) or 'twaived<i>' (a toggle point of TOGGLE_WAIVERS[i]); signal is
    the toggle point's hierarchy.signal[bit]."""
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
        sig = f"{fields.get('h', '')}.{fields.get('o', '')}"
        if kind == "line" and waiver(fields["f"], line):
            kind = "waived"
        elif kind == "toggle":
            w = toggle_waiver(fields["f"], sig)
            if w is not None:
                kind = f"twaived{w}"
        points.append((fields["f"], line, kind, int(m.group(2)), sig))
    return points


def figures(points):
    """pct, tot, hit by kind: 'line', 'toggle' (after waivers), 'toggle_raw' (every toggle point),
    'waived' (line points waived), 'twaived' (toggle points waived)."""
    tot = collections.Counter()
    hit = collections.Counter()
    for _, _, kind, count, _ in points:
        if kind.startswith("twaived"):
            kind = "twaived"
        tot[kind] += 1
        hit[kind] += count > 0
    tot["toggle_raw"] = tot["toggle"] + tot["twaived"]
    hit["toggle_raw"] = hit["toggle"] + hit["twaived"]
    pct = {k: (100.0 * hit[k] / tot[k] if tot[k] else 100.0) for k in ("line", "toggle", "toggle_raw")}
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


def signal_list(points):
    """'`a.b`[7:0], `c`' for toggle points (the testbench's `dut.` prefix dropped)."""
    bits = collections.defaultdict(list)
    for _, _, _, _, sig in points:
        name, bit = split_signal(sig)
        bits[name].append(bit if bit is not None else -1)
    items = []
    for name in sorted(bits):
        b = sorted(x for x in bits[name] if x >= 0)
        items.append(f"`{name}`" + (f"[{bit_ranges(b)}]" if b else ""))
    return ", ".join(items)


def rtl_section(build, root, out, failures):
    dats = {p.name.removesuffix(".coverage.dat"): p for p in build.rglob("*.coverage.dat")}
    out.append("## RTL blocks (Verilator line and toggle coverage)\n")
    out.append(f"Targets: {LINE_TARGET:.0f} % line, {TOGGLE_TARGET:.0f} % toggle per block after waivers, from its "
               "own testbench (`rtl.tb.<tb>`, every file of the block's model). \"toggle, raw\" counts every "
               "toggle point; \"toggle\" leaves out the waived ones (listed below), in both the points reached "
               "and the points there are.\n")
    out.append("| block | testbench | line | toggle, raw | toggle | line points | toggle points, raw | "
               "toggle points | line points waived | toggle points waived |")
    out.append("|---|---|---|---|---|---|---|---|---|---|")
    tb_points = {}
    for tb, block in BLOCKS.items():
        if tb not in dats:
            out.append(f"| `{block}` | {tb} | not run | | | | | | | |")
            failures.append(f"{block}: no coverage data from {tb}")
            continue
        pts = tb_points[tb] = read_dat(dats[tb])
        pct, tot, hit = figures(pts)
        out.append(f"| `{block}` | {tb} | {pct['line']:.1f} % | {pct['toggle_raw']:.1f} % | {pct['toggle']:.1f} % | "
                   f"{hit['line']}/{tot['line']} | {hit['toggle_raw']}/{tot['toggle_raw']} | "
                   f"{hit['toggle']}/{tot['toggle']} | {tot['waived']} | {tot['twaived']} |")
        if pct["line"] < LINE_TARGET:
            failures.append(f"{block}: line {pct['line']:.1f} % < {LINE_TARGET} %")
        if pct["toggle"] < TOGGLE_TARGET:
            failures.append(f"{block}: toggle {pct['toggle']:.1f} % (after waivers; raw {pct['toggle_raw']:.1f} %) "
                            f"< {TOGGLE_TARGET} %")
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
        out.append("| file | line | toggle, raw | toggle | lines never reached |")
        out.append("|---|---|---|---|---|")
        miss = missed_lines(mpts)
        for f in sorted(byfile, key=lambda x: rel(x, root)):
            pct, _, _ = figures(byfile[f])
            m = miss.get(f, [])
            out.append(f"| `{rel(f, root)}` | {pct['line']:.1f} % | {pct['toggle_raw']:.1f} % | {pct['toggle']:.1f} % | "
                       f"{', '.join(map(str, m)) if m else 'none'} |")
        out.append("\nLines not reached by their own block's testbench (source text as it is now):\n")
        any_missed = False
        for tb, block in BLOCKS.items():
            if tb not in tb_points:
                continue
            miss = missed_lines(tb_points[tb])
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
        out.append("\nToggle points waived (left out of the after-waiver toggle figures), each group with the "
                   "signals it takes in each block's own testbench; a waived bit that toggled all the same "
                   "is named (for a bit waived as constant that would say the waiver is wrong):\n")
        for i, (f, rx, spec, why) in enumerate(TOGGLE_WAIVERS):
            text = spec[0] if isinstance(spec, tuple) else spec
            out.append(f"- `{f}` `{rx}`" + (f" bits {text}" if text else " every bit") + f": {why}.")
            used = False
            for tb in BLOCKS:
                pts = [p for p in tb_points.get(tb, []) if p[2] == f"twaived{i}"]
                if not pts:
                    continue
                used = True
                moved = [p for p in pts if p[3] > 0]
                out.append(f"  - {tb}: {len(pts)} point{'' if len(pts) == 1 else 's'}: {signal_list(pts)}"
                           + (f"; toggled all the same: {signal_list(moved)}" if moved else ""))
            if not used:
                out.append("  - no point in any testbench")
        out.append("\nSignal bits that never toggled in their own block's testbench, not waived (they count in "
                   "the after-waiver figures):\n")
        any_left = False
        for tb, block in BLOCKS.items():
            left = [p for p in tb_points.get(tb, []) if p[2] == "toggle" and p[3] == 0]
            if left:
                any_left = True
                out.append(f"- {tb}: {signal_list(left)}")
        if not any_left:
            out.append("none")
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
    ap.add_argument("--testbench", action="append", default=[], metavar="TB=MODULE",
                    help="a block's testbench and the block's top module (one per block)")
    ap.add_argument("--rtl-only", action="store_true", help="the RTL section only (no gcovr): a quick look")
    ap.add_argument("--ctest", help="run ctest with these arguments first (after deleting old counts)")
    ap.add_argument("--rerun", action="append", default=[],
                    help="then run ctest with these arguments too, adding to the counts (e.g. tests that "
                         "timed out under load); a test passing here no longer counts as failed")
    args = ap.parse_args()
    for item in args.testbench:
        tb, sep, module = item.partition("=")
        if not sep or not tb or not module:
            ap.error(f"--testbench {item!r}: expected TB=MODULE, e.g. tb_pwm=nf_pwm")
        BLOCKS[tb] = module
    if not BLOCKS:
        ap.error("no --testbench given: the coverage target passes one per nf_rtl_testbench()")
    build, root = pathlib.Path(args.build).resolve(), pathlib.Path(args.root).resolve()
    out = [pathlib.Path(args.header).read_text().rstrip() + "\n"]
    failures = []
    runs = []  # (ctest arguments, its output)
    if args.ctest is not None:
        # The counts of an earlier run go, and the log of its reruns with them (a report written
        # later from the counts on disk would list that rerun as part of this run).
        for p in list(build.rglob("*.gcda")) + list(build.rglob("*.coverage.dat")) + \
                list(build.glob("coverage_rerun.log")):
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
    if not args.rtl_only:
        cpp_section(build, root, out, failures)
    out.append("## Below target\n")
    out += [f"- {f}" for f in failures] if failures else ["none"]
    pathlib.Path(args.out).write_text("\n".join(out).rstrip() + "\n")
    for f in failures:
        print(f"coverage: {f}", file=sys.stderr)
    return 1 if (args.check and failures) else 0


if __name__ == "__main__":
    sys.exit(main())
