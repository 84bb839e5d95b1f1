#!/usr/bin/env python3
"""Formal proofs of the RTL blocks' properties (docs/formal.md), with Yosys 0.23 alone or with
yosys-smtbmc and z3. SymbiYosys is not packaged in Debian 12: this is the small driver in its place.

  nf_formal.py prove --name N --top T [--define D]... [--param P=V]... [--maxsteps K]
                     [--engine sat|smtbmc] [--expect-fail] [--json OUT.json] [--workdir DIR] SOURCES...
      Reads SOURCES with `read_verilog -formal -sv` (so FORMAL is defined), flattens the design
      under T, maps memories to flops, turns asynchronous resets into synchronous ones
      (async2sync: in reset the flops show their reset value at once) and proves every `assert`
      with every `assume` taken as given:
        sat     Yosys `sat -tempinduct -seq 1 -set-at 1 rst_ni 0`: the base case is a bounded model
                check from reset (reset low in step 1, free afterwards), the induction step starts
                from any state where the asserts held for k steps; k grows until both close or
                reaches --maxsteps (then the proof is not closed: failure). The default engine.
        smtbmc  write_smt2, then `yosys-smtbmc -s z3`: a BMC of --maxsteps steps from reset and
                `-i` k-induction of --maxsteps steps (the same proof by a second solver).
      --expect-fail: the selfcheck twin; passes only if the engine finds a counterexample from
      reset (a base-case failure, not an induction that does not close).
      Prints one verdict line; with --json writes the figures for the report.
  nf_formal.py doc --out docs/formal.md --root ROOT RESULT.json...
      Writes the report: for every proof its properties (each assert's comment in the RTL), the
      depth of its base case, its induction length, its run time, and its selfcheck.
"""
import argparse
import json
import os
import pathlib
import re
import resource
import subprocess
import sys
import time


def cpu_children():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run(cmd, log_path):
    """Runs cmd with its output into log_path; returns (returncode, output, wall s, cpu s)."""
    t0, c0 = time.monotonic(), cpu_children()
    with open(log_path, "w") as log:
        res = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, text=True)
    out = pathlib.Path(log_path).read_text(errors="replace")
    return res.returncode, out, time.monotonic() - t0, cpu_children() - c0


def frontend(args):
    defines = " ".join(f"-D{d}" for d in args.define)
    script = [f"read_verilog -formal -sv {defines} {' '.join(args.sources)}"]
    for p in args.param:
        name, value = p.split("=", 1)
        script.append(f"chparam -set {name} {value} {args.top}")
    # memory_map: the sat solver has no model of $mem cells; the FIFOs' storage becomes flops.
    script += [f"prep -flatten -top {args.top}", "memory_map", "opt_clean", "async2sync", "opt_clean",
               # The proof needs only the logic the asserts and assumes depend on (their whole input
               # cone, through the flops): the solver models that selection and nothing else.
               "select -set cone t:$assert t:$assume %u %ci*"]
    return script


def count_asserts(out):
    return len(set(re.findall(r"Import proof for assert: (\S+) when", out)))


def failed_asserts(out):
    """The asserts that fail in the base-case counterexample that `sat -show-regs` prints: Yosys
    registers an assert of a clocked process (its condition as CHECK, its enable as EN, sampled at
    the edge), so the failing ones are those with CHECK 0 and EN 1 (or no EN) in the last step."""
    at = out.rfind("model found for base case")
    model = out[at:] if at >= 0 else out[out.rfind("Induction step failed"):]
    rows = re.findall(r"^\s+(\d+) (\S*\$formal\$(\S+?\.sv):(\d+)\$\d+)_(CHECK|EN)\s+(\d+)", model, flags=re.M)
    if not rows:
        return [], 0
    last = max(int(r[0]) for r in rows)
    vals = {}
    for step, cell, path, line, kind, value in rows:
        if int(step) == last:
            vals.setdefault(cell, {"where": f"{pathlib.Path(path).name}:{line}"})[kind] = value
    # An EN that opt_merge shared with another assert's has lost its name: such an assert is only
    # a candidate ("?"), listed when no assert fails for sure.
    sure = sorted({v["where"] for v in vals.values() if v.get("CHECK") == "0" and v.get("EN") == "1"})
    maybe = sorted({v["where"] + "?" for v in vals.values() if v.get("CHECK") == "0" and "EN" not in v})
    return sure or maybe, last


def prove_sat(args, work):
    # A selfcheck needs only the bounded check from reset (the base cases), not the induction.
    mode = "-tempinduct-baseonly" if args.expect_fail else "-tempinduct"
    initsteps = f" -initsteps {args.initsteps}" if args.initsteps else ""
    script = frontend(args) + [
        f"sat {mode} -prove-asserts -set-assumes -seq 1 -set-at 1 rst_ni 0 -maxsteps {args.maxsteps}{initsteps} -show-regs @cone"]
    ys = work / f"{args.name}.ys"
    ys.write_text("\n".join(script) + "\n")
    rc, out, wall, cpu = run(["yosys", "-s", str(ys)], work / f"{args.name}.log")
    res = {"engine": "sat", "wall_s": wall, "cpu_s": cpu, "asserts": count_asserts(out)}
    bases = [int(n) for n in re.findall(r"Base case for induction length (\d+) proven", out)]
    res["depth"] = max(bases) if bases else 0
    if rc != 0 or "ERROR" in out:
        res["verdict"] = "error"
    elif "Induction step proven: SUCCESS" in out:
        steps = re.findall(r"\[induction step (\d+)\]", out)
        res["verdict"] = "proven"
        res["induction"] = int(steps[-1]) if steps else 0
    elif "model found for base case: FAIL" in out:
        res["verdict"] = "counterexample"
        failing, last = failed_asserts(out)
        res["depth"] = last or len(bases) + 1  # the failing step
        res["detail"] = ", ".join(failing)
    else:
        res["verdict"] = "open"  # maximum steps reached, induction not closed
        res["detail"] = ", ".join(failed_asserts(out)[0])  # what the last induction step broke
    return res


def prove_smtbmc(args, work):
    smt2 = work / f"{args.name}.smt2"
    script = frontend(args) + ["dffunmap", f"write_smt2 -wires {smt2}"]
    ys = work / f"{args.name}.ys"
    ys.write_text("\n".join(script) + "\n")
    rc, out, wall, cpu = run(["yosys", "-s", str(ys)], work / f"{args.name}.log")
    res = {"engine": "smtbmc (z3)", "wall_s": wall, "cpu_s": cpu, "asserts": 0, "depth": 0}
    if rc != 0:
        res["verdict"] = "error"
        return res
    # Reset in step 0 of the BMC (yosys-smtbmc --smtc: a constraints file).
    constr = work / f"{args.name}.constr"
    constr.write_text("initial\nassume (not [rst_ni])\n")
    k = str(args.maxsteps)
    rc, out, w, c = run(["yosys-smtbmc", "-s", "z3", "-t", k, "--smtc", str(constr), str(smt2)],
                        work / f"{args.name}.bmc.log")
    res["wall_s"] += w
    res["cpu_s"] += c
    res["asserts"] = len(re.findall(r"^; yosys-smt2-assert ", smt2.read_text(), flags=re.M))
    if "Assert failed" in out or "BMC failed" in out:
        res["verdict"] = "counterexample"
        steps = re.findall(r"Checking assertions in step (\d+)", out)
        res["depth"] = int(steps[-1]) if steps else 0
        res["detail"] = ", ".join(sorted({f"{pathlib.Path(f).name}:{n}" for f, n in
                                          re.findall(r"Assert failed in \S+ (\S+?\.sv):(\d+)\.", out)}))
        return res
    if rc != 0 or "PASSED" not in out:
        res["verdict"] = "error"
        return res
    res["depth"] = args.maxsteps
    rc, out, w, c = run(["yosys-smtbmc", "-s", "z3", "-i", "-t", k, str(smt2)],
                        work / f"{args.name}.ind.log")
    res["wall_s"] += w
    res["cpu_s"] += c
    if rc == 0 and "PASSED" in out:
        res["verdict"] = "proven"
        steps = re.findall(r"Trying induction in step (\d+)", out)
        res["induction"] = args.maxsteps - int(steps[-1]) if steps else args.maxsteps
    else:
        res["verdict"] = "open"
    return res


def cmd_prove(args):
    work = pathlib.Path(args.workdir or ".")
    work.mkdir(parents=True, exist_ok=True)
    res = (prove_sat if args.engine == "sat" else prove_smtbmc)(args, work)
    res.update({"name": args.name, "top": args.top, "defines": args.define, "params": args.param,
                "sources": args.sources, "maxsteps": args.maxsteps, "expect_fail": args.expect_fail})
    v = res["verdict"]
    figures = f"{res['asserts']} asserts, {res['wall_s']:.1f} s wall, {res['cpu_s']:.1f} s CPU ({res['engine']})"
    log = work / f"{args.name}.log"
    if args.expect_fail:
        ok = v == "counterexample"
        line = (f"PASS: {args.name} fails as it must: counterexample from reset at step {res['depth']}, {figures}"
                if ok else f"FAIL: {args.name} should fail but the engine says '{v}', {figures}; log {log}")
        if ok:
            line = line.replace(" at step", f" (assert {res.get('detail', '?')}) at step")
    else:
        ok = v == "proven"
        if ok:
            line = (f"PASS: {args.name} proven for all time: base case {res['depth']} steps from reset, "
                    f"induction length {res['induction']}, {figures}")
        elif v == "counterexample":
            line = (f"FAIL: {args.name}: counterexample from reset at step {res['depth']} "
                    f"(assert {res.get('detail', '?')}), {figures}; log {log}")
        elif v == "open":
            line = (f"FAIL: {args.name}: induction not closed within {args.maxsteps} steps (the last induction "
                    f"step broke {res.get('detail', '?')}), {figures}; log {log}")
        else:
            line = f"FAIL: {args.name}: the tool failed, see {log}"
    print(line)
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(res, indent=1) + "\n")
    return 0 if ok or args.report else 1


# ---- the report ----

ASSERT = re.compile(r"\bassert\s*\(")


def properties(path):
    """Every assert of a FORMAL section with the comment lines that precede it (the property's
    text); asserts under one comment share it; a selfcheck's variant (`ifdef NF_SELFCHECK_...) is
    left out."""
    lines = pathlib.Path(path).read_text().splitlines()
    props, comment, used = [], [], False
    in_formal, depth, selfcheck = False, 0, False
    for n, line in enumerate(lines, 1):
        s = line.strip()
        if s.startswith("`ifdef FORMAL"):
            in_formal, depth, comment = True, 0, []
            continue
        if not in_formal:
            continue
        if s.startswith("`ifdef") or s.startswith("`ifndef"):
            depth += 1
            selfcheck = "NF_SELFCHECK" in s and s.startswith("`ifdef")
            continue
        if s.startswith("`else"):
            selfcheck = False
            continue
        if s.startswith("`endif"):
            if depth == 0:
                in_formal = False
            else:
                depth -= 1
                selfcheck = False
            continue
        if s.startswith("//"):
            if used:
                comment, used = [], False
            comment.append(s[2:].strip())
        elif ASSERT.search(s):
            if comment and not selfcheck:
                props.append((n, " ".join(comment)))
                used = True
        elif re.search(r"<=|\bassign\b|\blogic\b|\balways|\blocalparam\b", s):
            comment, used = [], False
    return props


def cmd_doc(args):
    results = [json.loads(pathlib.Path(p).read_text()) for p in args.results]
    root = pathlib.Path(args.root).resolve()
    proofs = [r for r in results if not r["expect_fail"]]
    checks = {}
    for r in results:
        if r["expect_fail"]:
            checks.setdefault(r["name"].split(".selfcheck.")[0], []).append(r)
    out = [pathlib.Path(args.header).read_text().rstrip() + "\n"]
    out.append("\n## Figures\n")
    out.append("Measured by `cmake --build --preset ci --target formal-report` (this file is its output); "
               "time is wall and CPU of yosys (and yosys-smtbmc, z3) on this machine, 2 cores shared with "
               "other builds (wall times vary with the load; CPU less).\n")
    out.append("| proof (CTest `formal.<name>`) | top | asserts | engine | base case (BMC depth from reset) | induction length | wall / CPU s | selfchecks: counterexample at step (failing assert, CPU) |")
    out.append("|---|---|---|---|---|---|---|---|")
    total_wall = total_cpu = 0.0
    for r in results:
        total_wall += r["wall_s"]
        total_cpu += r["cpu_s"]
    for r in proofs:
        cs = "; ".join(
            (f"{c['name'].split('.selfcheck.')[1]}: {c['depth']} ({c.get('detail', '')}, {c['cpu_s']:.1f} s)"
             if c["verdict"] == "counterexample" else f"{c['name']}: NOT FAILING")
            for c in checks.get(r["name"], [])) or "none"
        ind = r.get("induction", "not closed") if r["verdict"] == "proven" else r["verdict"]
        params = f" ({', '.join(r['params'])})" if r["params"] else ""
        out.append(f"| {r['name']} | `{r['top']}`{params} | {r['asserts']} | {r['engine']} | {r['depth']} | {ind} | "
                   f"{r['wall_s']:.1f} / {r['cpu_s']:.1f} | {cs} |")
    out.append(f"\nAll of them together, selfchecks included: {total_wall:.1f} s wall, {total_cpu:.1f} s CPU.\n")
    out.append("## The properties, as the RTL states them\n")
    out.append("Each `assert` under `` `ifdef FORMAL `` with the comment above it (several asserts may share "
               "one comment). `Induction strengthening` asserts are invariants of the internal state that "
               "make the induction close; they are proven like the others.\n")
    seen = set()
    for r in proofs:
        out.append(f"### {r['name']} (`{r['top']}`)\n")
        for src in r["sources"]:
            p = pathlib.Path(src).resolve()
            rel = p.relative_to(root) if p.is_relative_to(root) else p.name
            props = properties(p)
            if not props:
                continue
            if p in seen:
                out.append(f"- `{rel}`: its properties, listed above, are part of this proof too\n")
                continue
            seen.add(p)
            groups = []  # (lines, text): consecutive asserts under one comment
            for n, text in props:
                if groups and groups[-1][1] == text:
                    groups[-1][0].append(n)
                else:
                    groups.append(([n], text))
            for ns, text in groups:
                out.append(f"- `{rel}:{', '.join(map(str, ns))}`: {text}")
            out.append("")
    pathlib.Path(args.out).write_text("\n".join(out).rstrip() + "\n")
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("prove")
    p.add_argument("--name", required=True)
    p.add_argument("--top", required=True)
    p.add_argument("--define", action="append", default=[])
    p.add_argument("--param", action="append", default=[])
    p.add_argument("--maxsteps", type=int, default=20)
    p.add_argument("--initsteps", type=int, default=0,
                   help="first length tried (a selfcheck whose counterexample is known to be deep)")
    p.add_argument("--engine", choices=["sat", "smtbmc"], default="sat")
    p.add_argument("--expect-fail", action="store_true")
    p.add_argument("--json")
    p.add_argument("--report", action="store_true", help="exit 0 whatever the verdict (the report shows it)")
    p.add_argument("--workdir")
    p.add_argument("sources", nargs="+")
    d = sub.add_parser("doc")
    d.add_argument("--out", required=True)
    d.add_argument("--root", required=True)
    d.add_argument("--header", required=True)
    d.add_argument("results", nargs="+")
    args = ap.parse_args()
    return cmd_prove(args) if args.cmd == "prove" else cmd_doc(args)


if __name__ == "__main__":
    sys.exit(main())
