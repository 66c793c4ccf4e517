#!/usr/bin/env python3
"""A test of the benchmark inputs (run by CTest): the generated scaling family loads and
analyzes with every numeric check passed, and the sympy peer finds harmonid's rank and blocks
on the seed (A symbolic and A = 90 deg) and on two seed copies.

Usage: check.py HARMONID WORKDIR
"""
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def harmonid(h, model, fix=None):
    cmd = [h, "analyze", model, "--json", "-"] + (["--fix", fix] if fix else [])
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode not in (0, 1):  # 1: a parameter of interest is not identifiable
        raise SystemExit("%s: exit status %d: %s" % (" ".join(cmd), p.returncode, p.stderr.strip()))
    d = json.loads(p.stdout)
    failed = [c for c in d.get("numeric_checks", {}).get("checks", []) if not c.get("passed")]
    if failed:
        raise SystemExit("%s: numeric checks failed: %s" % (model, failed))
    return d["rank"], sorted(sorted(b["parameters"]) for b in d["blocks"])


def main(argv):
    h, work = argv[1], argv[2]
    subprocess.run([sys.executable, os.path.join(HERE, "generate.py"), work, "1", "2"], check=True)
    seed = os.path.join(ROOT, "models", "dtg-horizontal-stand.yaml")
    cases = [(seed, None), (seed, "A=90"), (os.path.join(work, "seed-x2.yaml"), None)]
    harmonid(h, os.path.join(work, "strapdown.yaml"))
    try:
        import sympy  # noqa: F401
        import yaml  # noqa: F401
    except ImportError:
        print("sympy or PyYAML missing: the peer is not compared")
        return 0
    for model, fix in cases:
        rank, blocks = harmonid(h, model, fix)
        cmd = [sys.executable, os.path.join(HERE, "peers", "sympy_peer.py"), model] + \
            (["--fix", fix] if fix else [])
        d = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
        peer = (d["rank"], sorted(sorted(b) for b in d["blocks"]))
        if peer != (rank, blocks):
            raise SystemExit("%s %s: peer %s, harmonid %s" % (model, fix or "", peer, (rank, blocks)))
        print("%s %s: rank %d, %d blocks, the peer agrees" % (os.path.basename(model), fix or "", rank,
                                                              len(blocks)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
