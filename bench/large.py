#!/usr/bin/env python3
"""The largest model of the scaling family, whole process: `harmonid analyze` of K copies of
the seed channel (bench/generate.py; K = 100: 1000 parameters, 100 channels) with the numeric
checks, `--max-parameters 2000`.

Usage: large.py HARMONID [--copies K] [--runs N] [--dir DIR]

Prints one line per run and the medians (wall, CPU user + system, peak memory) and the
checks' outcome; exits 1 when `analyze` does not exit 0 (3: a disagreement between the
symbolic and numeric results) or a check failed. bench/measure.py runs it for bench/README.md.
Python 3 standard library only.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import generate  # noqa: E402
import measure  # noqa: E402


def model_path(directory, k):
    path = os.path.join(directory, "seed-x%d.yaml" % k)
    if not os.path.exists(path):
        with open(path, "w") as f:
            f.write(generate.seed_copies(k))
    return path


def run(harmonid, k=100, runs=3, directory=None):
    """{'wall', 'cpu', 'rss', 'status', 'rank', 'checks', 'failed', 'undecided', 'parameters'}."""
    directory = directory or tempfile.mkdtemp(prefix="harmonid-large-")
    path = model_path(directory, k)
    cmd = [harmonid, "analyze", path, "--max-parameters", str(max(500, 20 * k)), "--json", "-"]
    walls, cpus, rss, doc, status = [], [], [], None, 0
    for _ in range(runs):
        wall, cpu, peak, status, out = measure.run_once(cmd)
        walls.append(wall)
        cpus.append(cpu)
        rss.append(peak)
        if status in (0, 3):
            doc = json.loads(out)
        if status != 0:
            break
    checks = doc["numeric_checks"]["checks"] if doc and "numeric_checks" in doc else []
    peak = measure.peak_memory(cmd)
    return {"wall": statistics.median(walls), "cpu": statistics.median(cpus),
            "rss": peak if peak is not None else max(rss), "status": status, "runs": len(walls),
            "rank": doc["rank"] if doc else None, "parameters": 10 * k, "checks": len(checks),
            "failed": [c["name"] for c in checks if not c["passed"] and c.get("outcome") != "undecided"],
            "undecided": [c["name"] for c in checks if c.get("outcome") == "undecided"]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("harmonid")
    ap.add_argument("--copies", type=int, default=100)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--dir")
    a = ap.parse_args()
    r = run(a.harmonid, a.copies, a.runs, a.dir)
    print("seed-x%d (%d parameters): analyze exit %d, rank %s, %d checks, failed %s, undecided %s" % (
        a.copies, r["parameters"], r["status"], r["rank"], r["checks"], r["failed"] or "none",
        r["undecided"] or "none"))
    print("median of %d: wall %.2f s, CPU %.2f s, peak %.0f MiB" % (
        r["runs"], r["wall"], r["cpu"], r["rss"] / 1024.0))
    return 0 if r["status"] == 0 and not r["failed"] else 1


if __name__ == "__main__":
    sys.exit(main())
