#!/usr/bin/env python3
"""`harmonid design` and `harmonid report` on every shipped model, as whole processes.

Writes the section between the markers `<!-- shipped: begin -->` and `<!-- shipped: end -->`
of bench/README.md (bench/run.sh calls it; it can run alone on a built tree):

    python3 bench/shipped.py [--build build] [--runs 3]

Each model's design is a free program of 18 positions at the command's default step (the
criterion Ds), `--compare` the comparative study, and the report the PDF in English
(TeX included). A model with a fixed angle that has no invariance value gets --fix A=90.
Figures are medians of --runs runs in this invocation: wall time, CPU time (user + system
of the child), against the targets: design <= 2 s, --compare <= 3 s,
report <= 5 s.
"""
import argparse
import datetime
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BEGIN, END = "<!-- shipped: begin -->", "<!-- shipped: end -->"
TARGETS = {"design": 2.0, "compare": 3.0, "report": 5.0}


def run(cmd):
    """(wall s, stdout, stderr, exit status) of one run."""
    start = time.perf_counter()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=ROOT)
    return time.perf_counter() - start, p.stdout.decode(), p.stderr.decode(), p.returncode


def measure(cmd, runs):
    walls, cpus = [], []
    out = err = ""
    code = 0
    for _ in range(runs):
        before = os.times()
        wall, out, err, code = run(cmd)
        after = os.times()
        walls.append(wall)
        cpus.append((after.children_user - before.children_user) +
                    (after.children_system - before.children_system))
        if code not in (0, 1):
            break
    return {"wall": statistics.median(walls), "cpu": statistics.median(cpus), "code": code,
            "out": out, "err": err.strip()}


def seconds(s):
    return "%.2f s" % s


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default="build")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--readme", default=os.path.join(HERE, "README.md"))
    a = ap.parse_args()
    build = a.build if os.path.isabs(a.build) else os.path.join(ROOT, a.build)
    h = os.path.join(build, "cli", "harmonid")
    log = lambda *s: print(*s, file=sys.stderr, flush=True)
    load0 = os.getloadavg()[0]
    date = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for f in sorted(os.listdir(os.path.join(ROOT, "models"))):
            if not f.endswith(".yaml"):
                continue
            name = f[:-5]
            fix = []
            probe = measure([h, "design", name, "--positions", "18", "--starts", "0"], 1)
            if probe["code"] == 2 and "--fix" in probe["err"]:
                fix = ["--fix", "A=90"]
            row = {"model": name, "fix": " ".join(fix)}
            for kind, cmd in [
                ("design", [h, "design", name, "--positions", "18"] + fix),
                ("compare", [h, "design", name, "--compare"] + fix),
                ("report", [h, "report", name, "-o", os.path.join(tmp, name + ".pdf")] + fix),
            ]:
                log(kind + ":", name)
                m = measure(cmd, a.runs)
                if m["code"] not in (0, 1):
                    m["note"] = m["err"].splitlines()[-1] if m["err"] else "exit %d" % m["code"]
                if kind == "design":
                    step = re.search(r"on a (\S+) deg step", m["out"])
                    row["step"] = step.group(1) if step else "-"
                row[kind] = m
            rows.append(row)

    L = [BEGIN, "",
         "| model | step | `design --positions 18` CPU (wall) | `design --compare` CPU (wall) | "
         "`report` PDF CPU (wall) |",
         "|---|---|---|---|---|"]
    missed = []
    for r in rows:
        cells = []
        for kind in ("design", "compare", "report"):
            m = r[kind]
            if "note" in m:
                cells.append("fails: " + m["note"].replace("|", "/"))
                continue
            over = m["cpu"] > TARGETS[kind]
            if over:
                missed.append("%s %s" % (r["model"], kind))
            cells.append("%s%s (%s)%s" % ("**" if over else "", seconds(m["cpu"]), seconds(m["wall"]),
                                          "**" if over else ""))
        model = "`%s`%s" % (r["model"], " (%s)" % r["fix"] if r["fix"] else "")
        L.append("| %s | %s | %s |" % (model, r["step"], " | ".join(cells)))
    L += ["", "Targets: design <= 2 s, `--compare` <= 3 s, report <= 5 s of CPU; in bold where "
          "missed (%s)." % (", ".join(missed) if missed else "none"),
          "", "%s; %d run(s) per figure; load average %.1f at the start, %.1f at the end (wall "
          "times include waiting for a core, CPU times do not)." % (
              date, a.runs, load0, os.getloadavg()[0]), "", END]
    text = open(a.readme).read() if os.path.exists(a.readme) else "# Benchmarks\n"
    block = "\n".join(L)
    if BEGIN in text and END in text:
        text = text[:text.index(BEGIN)] + block + text[text.index(END) + len(END):]
    else:
        text = text.rstrip("\n") + "\n\n## Design and report on every shipped model (whole process)\n\n" + block + "\n"
    open(a.readme, "w").write(text)
    print(block)


if __name__ == "__main__":
    main()
