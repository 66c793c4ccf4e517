#!/usr/bin/env python3
"""Whole-process timings, the scaling family and the sympy peer; writes bench/README.md.

Run by bench/run.sh after the Google Benchmark run (its JSON: --stages). Every figure is the
median of --runs runs made in this one invocation; process figures are wall time, CPU time
(user + system of the child) and peak resident memory (wait4), with the start of an empty
process (/bin/true) measured alongside as the baseline.
"""
import argparse
import datetime
import json
import math
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SEED = "dtg-horizontal-stand"
KS = [1, 2, 4, 8, 16, 32]


GNU_TIME = "/usr/bin/time"


def peak_memory(cmd):
    """Peak resident memory (KiB) of one run, from GNU time: a child of a small process. (The
    peak wait4 reports for a child of this interpreter includes the interpreter's own pages,
    held by the child between fork and exec.) None when GNU time is not installed."""
    if not os.access(GNU_TIME, os.X_OK):
        return None
    with tempfile.NamedTemporaryFile("r") as f:
        subprocess.run([GNU_TIME, "-f", "%M", "-o", f.name] + cmd, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL, cwd=ROOT)
        try:
            return int(f.read().split()[-1])
        except (ValueError, IndexError):
            return None


def run_once(cmd, timeout=None):
    """(wall s, cpu s, peak KiB, exit status, stdout) of one run; None on timeout."""
    with tempfile.TemporaryFile() as out:
        start = time.perf_counter()
        p = subprocess.Popen(cmd, stdout=out, stderr=subprocess.DEVNULL, cwd=ROOT)
        timer = None
        killed = []
        if timeout:
            def kill():
                killed.append(True)
                p.kill()
            timer = threading.Timer(timeout, kill)
            timer.start()
        _, status, ru = os.wait4(p.pid, 0)
        wall = time.perf_counter() - start
        p.returncode = os.waitstatus_to_exitcode(status)
        if timer:
            timer.cancel()
        if killed:
            return None
        out.seek(0)
        return wall, ru.ru_utime + ru.ru_stime, ru.ru_maxrss, p.returncode, out.read().decode()


def measure(cmd, runs, timeout=None, ok=(0,)):
    """Medians over `runs` runs: {'wall', 'cpu', 'rss', 'stdout'}; None on timeout."""
    walls, cpus, rss, stdout = [], [], [], ""
    for _ in range(runs):
        r = run_once(cmd, timeout)
        if r is None:
            return None
        if r[3] not in ok:
            raise SystemExit("%s: exit status %d" % (" ".join(cmd), r[3]))
        walls.append(r[0])
        cpus.append(r[1])
        rss.append(r[2])
        stdout = r[4]
    peak = peak_memory(cmd)
    return {"wall": statistics.median(walls), "cpu": statistics.median(cpus),
            "rss": peak if peak is not None else max(rss), "stdout": stdout, "runs": runs}


def ms(s):
    return "%.1f ms" % (1e3 * s) if s < 1 else "%.2f s" % s


def mib(kib):
    return "%.0f MiB" % (kib / 1024.0)


def machine():
    cpu = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    mem = ""
    try:
        with open("/proc/meminfo") as f:
            mem = "%.0f GiB" % (int(f.readline().split()[1]) / 1048576.0)
    except (OSError, ValueError, IndexError):
        pass
    return "%s, %d cores, %s RAM, Linux %s" % (cpu, os.cpu_count() or 0, mem, platform.release())


def stages(path):
    """{benchmark run_name: (median real s, median cpu s)} from Google Benchmark JSON."""
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    out = {}
    with open(path) as f:
        doc = json.load(f)
    for b in doc.get("benchmarks", []):
        if b.get("aggregate_name", "median") != "median" or b.get("error_occurred"):
            continue
        k = scale[b.get("time_unit", "ns")]
        out[b.get("run_name", b["name"])] = (b["real_time"] * k, b["cpu_time"] * k)
    return out, doc.get("context", {})


def harmonid_result(h, model, fix):
    cmd = [h, "analyze", model, "--no-checks", "--json", "-"] + (["--fix", fix] if fix else [])
    d = json.loads(subprocess.run(cmd, check=True, capture_output=True, cwd=ROOT).stdout)
    return d["rank"], [b["parameters"] for b in d["blocks"]], len(d["parameters"])


def slope(xs, ys):
    """Least-squares slope of log y against log x: the growth exponent."""
    lx = [math.log(x) for x in xs]
    ly = [math.log(y) for y in ys]
    mx, my = statistics.mean(lx), statistics.mean(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default="build")
    ap.add_argument("--runs", type=int, default=7)
    ap.add_argument("--stages", required=True)
    ap.add_argument("--readme", default=os.path.join(HERE, "README.md"))
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--peer-timeout", type=float, default=600)
    a = ap.parse_args()
    build = os.path.join(ROOT, a.build) if not os.path.isabs(a.build) else a.build
    h = os.path.join(build, "cli", "harmonid")
    gen = os.path.join(build, "bench", "models")
    peer = [sys.executable, os.path.join(HERE, "peers", "sympy_peer.py")]
    runs = a.runs
    load0 = os.getloadavg()
    date = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    inproc, context = stages(a.stages)
    by_file = {}
    for key, v in inproc.items():
        head, _, path = key.partition("/")
        if head in ("BM_AnalyzeModel", "BM_LoadModel", "BM_PeerWorkModel"):
            by_file[(head, os.path.basename(path))] = v
    in_model = lambda path: by_file.get(("BM_AnalyzeModel", os.path.basename(path)))
    same_work = lambda path: by_file.get(("BM_PeerWorkModel", os.path.basename(path)))
    log = lambda *s: print(*s, file=sys.stderr, flush=True)

    # Whole processes on the shipped seed, and the empty process as the baseline.
    proc_rows = []
    base = measure(["/bin/true"], runs * 3)
    proc_rows.append(("`/bin/true` (baseline: an empty process)", base))
    for label, cmd, okc in [
        ("`harmonid --help` (start-up)", [h, "--help"], (0,)),
        ("`harmonid models` (loads and lists the shipped models)", [h, "models"], (0,)),
        ("`harmonid analyze %s`" % SEED, [h, "analyze", SEED], (0,)),
        ("`harmonid analyze %s --no-checks`" % SEED, [h, "analyze", SEED, "--no-checks"], (0,)),
        ("`harmonid analyze %s --fix A=90`" % SEED, [h, "analyze", SEED, "--fix", "A=90"], (0,)),
        ("`harmonid analyze %s --json -`" % SEED, [h, "analyze", SEED, "--json", "-"], (0,)),
    ]:
        log("process:", label)
        proc_rows.append((label, measure(cmd, runs * 3, ok=okc)))

    shipped_rows = []
    for f in sorted(os.listdir(os.path.join(ROOT, "models"))):
        if not f.endswith(".yaml"):
            continue
        name = f[:-5]
        log("shipped:", name)
        shipped_rows.append((name, measure([h, "analyze", name], runs, ok=(0, 1))))

    design_rows = []
    for label, extra in [("18 free positions, D", ["--positions", "18", "--criterion", "D"]),
                         ("18 free positions, Ds", ["--positions", "18", "--criterion", "Ds"]),
                         ("3 x 6 grid, D", ["--grid", "alpha1=3,alpha2=6", "--criterion", "D"]),
                         ("3 x 6 grid, Ds", ["--grid", "alpha1=3,alpha2=6", "--criterion", "Ds"])]:
        log("design:", label)
        cmd = [h, "design", SEED, "--fix", "A=90", "--step", "1"] + extra + ["--json", "-"]
        m = measure(cmd, max(3, runs // 2))
        d = json.loads(m["stdout"])
        design_rows.append((label, m, d.get("efficiency_bound")))

    # The scaling family: whole `analyze` (with the numeric checks) and the analysis alone.
    family = [("seed-x%d" % k, k, os.path.join(gen, "seed-x%d.yaml" % k)) for k in KS]
    family.append(("strapdown", None, os.path.join(gen, "strapdown.yaml")))
    scale_rows = []
    for name, k, path in family:
        log("family:", name)
        m = measure([h, "analyze", path], max(3, runs // 2), ok=(0, 1))
        rank, blocks, n = harmonid_result(h, path, None)
        ip = in_model(path)
        scale_rows.append((name, k, n, m, ip, rank, len(blocks)))

    # The largest model: 100 copies (1000 parameters), whole `analyze` with every check.
    import large
    log("largest: seed-x100")
    big = large.run(h, 100, max(1, runs // 3), gen)

    # The peer: same models, same work (rank, blocks), results compared.
    peer_models = [("%s (A symbolic)" % SEED, os.path.join(ROOT, "models", SEED + ".yaml"), None,
                    inproc.get("BM_Analysis/0"), inproc.get("BM_PeerWork/0")),
                   ("%s, A = 90" % SEED, os.path.join(ROOT, "models", SEED + ".yaml"), "A=90",
                    inproc.get("BM_Analysis/90"), inproc.get("BM_PeerWork/90"))]
    for name, k, path in family:
        if a.quick and k and k > 4:
            continue
        if a.quick and k is None:
            continue
        peer_models.append((name, path, None, in_model(path), same_work(path)))
    peer_rows = []
    for name, path, fix, ip, sw in peer_models:
        log("peer:", name)
        fixargs = ["--fix", fix] if fix else []
        pr = run_once(peer + [path] + fixargs, a.peer_timeout)
        if pr is None:
            peer_rows.append((name, None, None, ip, None, "did not finish in %.0f s" % a.peer_timeout, sw))
            continue
        # Repeat only when a run is short enough.
        prs = [pr] + [run_once(peer + [path] + fixargs) for _ in range(2 if pr[0] < 30 else 0)]
        docs = [json.loads(r[4]) for r in prs]
        peer_in = statistics.median(d["cpu_seconds"] for d in docs)
        peer_wall = statistics.median(r[0] for r in prs)
        rank, blocks, _ = harmonid_result(h, path, fix)
        agree = docs[0]["rank"] == rank and \
            sorted(map(sorted, docs[0]["blocks"])) == sorted(map(sorted, blocks))
        hp = measure([h, "analyze", path, "--no-checks"] + fixargs, runs, ok=(0, 1))
        verdict = "yes (rank %d, %d blocks)" % (rank, len(blocks)) if agree else \
            "NO: peer rank %d, blocks %s; harmonid rank %d, blocks %s" % (
                docs[0]["rank"], docs[0]["blocks"], rank, blocks)
        peer_rows.append((name, peer_in, peer_wall, ip, hp, verdict, sw))
    load1 = os.getloadavg()

    # The README.
    L = []
    w = L.append
    w("# Benchmarks\n")
    w("All figures below are written by one command, `bash bench/run.sh` (it builds with\n"
      "`-DHARMONID_BENCH=ON`, runs everything and rewrites this file; `--quick` for a smoke run).\n"
      "Figures are medians of several runs made in the same invocation; process figures are\n"
      "wall time, CPU time (user + system) and peak resident memory of the child process (GNU\n"
      "`time`).\n")
    w("- `stages.bench.cpp`: Google Benchmark of the in-process stages on the seed model.\n"
      "- `generate.py`: the scaling family, ordinary model files: `seed-xK.yaml`, K independent\n"
      "  copies of the seed channel (renamed parameters), and `strapdown.yaml`, a strapdown block\n"
      "  (three gyros, three accelerometers, 48 instrument errors) on a three-axis stand with\n"
      "  10 stand errors: 58 parameters, six channels, three program angles.\n"
      "- `peers/sympy_peer.py`: the same symbolic work in Python with sympy (harmonic normal form\n"
      "  by exponential rewriting, exact rank over the field of the constants, blocks by the first\n"
      "  angle's harmonics); its rank and blocks are compared with harmonid's on every model.\n"
      "- `large.py`: the largest model, 100 copies of the seed channel (1000 parameters), whole\n"
      "  `analyze` with the numeric checks.\n"
      "- `measure.py`: the process timings, the family, the peer, and this file.\n")
    w("## Machine and run\n")
    w("- %s" % machine())
    w("- %s; %d runs per figure; load average %.1f at the start, %.1f at the end (other jobs\n"
      "  shared the machine: wall times include waiting for a core, CPU times do not)%s\n" % (
          date, runs, load0[0], load1[0], "; **quick run**" if a.quick else ""))
    if context:
        w("- Google Benchmark: %s CPUs at %s MHz; harmonid built RelWithDebInfo (-O2)\n" % (
            context.get("num_cpus", "?"), context.get("mhz_per_cpu", "?")))

    w("## Whole process on the seed\n")
    w("| command | wall | CPU | peak memory | CPU / baseline |")
    w("|---|---|---|---|---|")
    for label, m in proc_rows:
        w("| %s | %s | %s | %s | %.1f |" % (label, ms(m["wall"]), ms(m["cpu"]), mib(m["rss"]),
                                          m["cpu"] / max(base["cpu"], 1e-6)))
    w("")
    w("## `harmonid analyze` on every shipped model (whole process, numeric checks included)\n")
    w("| model | wall | CPU | peak memory |")
    w("|---|---|---|---|")
    for name, m in shipped_rows:
        w("| `%s` | %s | %s | %s |" % (name, ms(m["wall"]), ms(m["cpu"]), mib(m["rss"])))
    w("")
    w("## In-process stages (Google Benchmark, seed model)\n")
    w("| stage | real | CPU |")
    w("|---|---|---|")
    for name in sorted(inproc):
        if name.startswith(("BM_LoadModel/", "BM_AnalyzeModel/", "BM_PeerWorkModel/")):
            continue
        r, c = inproc[name]
        w("| `%s` | %s | %s |" % (name, ms(r), ms(c)))
    w("\n`BM_Analysis/0`: the whole symbolic analysis with A symbolic (normal form, blocks, rank,\n"
      "null space, conditions, invariance, minimum distinct values, Gramian); `/90` at A = 90 deg.\n"
      "`BM_Identifiability/1` includes the conditions on the constants. `BM_Design*`: Arg 0 an\n"
      "18-position free program, Arg 1 a 3 x 6 grid, on 360 x 360 candidates (1 deg).\n")

    w("## Design (whole process, seed at A = 90 deg, 1 deg candidates)\n")
    w("| design | wall | CPU | certified efficiency bound |")
    w("|---|---|---|---|")
    for label, m, b in design_rows:
        w("| %s | %s | %s | %s |" % (label, ms(m["wall"]), ms(m["cpu"]),
                                    "%.4f" % b if b is not None else "-"))
    w("")

    w("## Scaling family\n")
    w("| model | parameters | rank | blocks | `analyze` wall | CPU | peak memory | analysis in-process |")
    w("|---|---|---|---|---|---|---|---|")
    for name, k, n, m, ip, rank, nb in scale_rows:
        w("| %s | %d | %d | %d | %s | %s | %s | %s |" % (
            name, n, rank, nb, ms(m["wall"]), ms(m["cpu"]), mib(m["rss"]), ms(ip[1]) if ip else "-"))
    ks = [k for _, k, *_ in scale_rows if k]
    cpu = [r[3]["cpu"] for r in scale_rows if r[1]]
    ipc = [r[4][1] for r in scale_rows if r[1] and r[4]]
    w("")
    w("Growth against K (least-squares slope of log time on log K, K = %d..%d): whole `analyze`\n"
      "CPU time K^%.2f (start-up included), the analysis alone K^%.2f%s; between the two largest\n"
      "members the analysis grows K^%.2f.\n" % (
          ks[0], ks[-1], slope(ks, cpu), slope(ks[-len(ipc):], ipc) if len(ipc) > 1 else float("nan"),
          "" if len(ipc) > 1 else " (no in-process figures)",
          math.log(ipc[-1] / ipc[-2]) / math.log(ks[-1] / ks[-2]) if len(ipc) > 1 else float("nan")))

    w("## The largest model: 1000 parameters\n")
    w("`bench/large.py`: `harmonid analyze seed-x100.yaml --max-parameters 2000` (100 copies of the\n"
      "seed channel, 100 channels), whole process with every numeric check, median of %d runs.\n" % big["runs"])
    w("| model | parameters | exit status | rank | checks | failed | undecided | wall | CPU | peak memory |")
    w("|---|---|---|---|---|---|---|---|---|---|")
    w("| seed-x100 | %d | %d | %s | %d | %s | %s | %s | %s | %s |\n" % (
        big["parameters"], big["status"], big["rank"], big["checks"], ", ".join(big["failed"]) or "none",
        ", ".join(big["undecided"]) or "none", ms(big["wall"]), ms(big["cpu"]), mib(big["rss"])))

    w("## The sympy peer\n")
    w("| model | sympy peer | harmonid, same work | ratio | harmonid, whole analysis | ratio | harmonid process | peer process | ratio | results agree |")
    w("|---|---|---|---|---|---|---|---|---|---|")
    for name, pin, pwall, ip, hp, verdict, sw in peer_rows:
        if pin is None:
            w("| %s | - | %s | - | %s | - | - | - | - | %s |" % (
                name, ms(sw[1]) if sw else "-", ms(ip[1]) if ip else "-", verdict))
            continue
        w("| %s | %s | %s | %s | %s | %s | %s | %s | %.0fx | %s |" % (
            name, ms(pin), ms(sw[1]) if sw else "-", "%.0fx" % (pin / sw[1]) if sw else "-",
            ms(ip[1]) if ip else "-", "%.0fx" % (pin / ip[1]) if ip else "-",
            ms(hp["wall"]), ms(pwall), pwall / hp["wall"], verdict))
    w("\nCPU time of the work in the process. The peer does the harmonic normal form, the exact\n"
      "rank and the blocks, after its imports. \"harmonid, same work\" is exactly that work in\n"
      "harmonid (`BM_PeerWork*`: normal form, coefficient matrix, blocks, exact rank of every\n"
      "component by elimination over the field, without the modular rank bound); \"whole\n"
      "analysis\" is all of `symbolic::analyze`, which also finds the null space, the\n"
      "identifiable combinations, the conditions on the constants, invariance, minimum distinct\n"
      "values and the Gramian. The process columns compare whole runs (`harmonid analyze\n"
      "--no-checks` against `python3 peers/sympy_peer.py`, imports included).\n")
    # The targets, as measured in this run.
    def verdict(ok):
        return "met" if ok else "**missed**"
    seed_proc = [m for label, m in proc_rows if label == "`harmonid analyze %s`" % SEED][0]
    sym = inproc.get("BM_Analysis/0")
    strap = [r for r in scale_rows if r[0] == "strapdown"][0]
    k32 = [r for r in scale_rows if r[1] == 32]
    grid18 = [r for r in design_rows if r[0] == "3 x 6 grid, D"][0]
    free18 = [r for r in design_rows if r[0] == "18 free positions, D"][0]
    ratios = [(r[0], r[1] / r[3][1]) for r in peer_rows if r[1] is not None and r[3]]
    same_ratios = [(r[0], r[1] / r[6][1]) for r in peer_rows if r[1] is not None and r[6]]
    T = []
    T.append(("`analyze` on the seed, whole process <= 15 ms", "%s CPU, %s wall" % (
        ms(seed_proc["cpu"]), ms(seed_proc["wall"])), verdict(seed_proc["cpu"] <= 0.015)))
    if sym:
        T.append(("the analysis itself (A symbolic) <= 2 ms", "%s CPU" % ms(sym[1]), verdict(sym[1] <= 0.002)))
    if inproc.get("BM_Analysis/90"):
        c = inproc["BM_Analysis/90"][1]
        T.append(("the analysis itself at A = 90 <= 2 ms", "%s CPU" % ms(c), verdict(c <= 0.002)))
    if ratios:
        worst = min(ratios, key=lambda x: x[1])
        T.append((">= 100x the sympy peer on every model it finishes (whole analysis against the peer's part of it)",
                  "lowest %.0fx (%s)" % (worst[1], worst[0]), verdict(worst[1] >= 100)))
    if same_ratios:
        worst = min(same_ratios, key=lambda x: x[1])
        T.append((">= 100x the sympy peer on every model it finishes (the same work)",
                  "lowest %.0fx (%s)" % (worst[1], worst[0]), verdict(worst[1] >= 100)))
    T.append(("strapdown `analyze` <= 1 s, <= 300 MB", "%s CPU, %s" % (ms(strap[3]["cpu"]), mib(strap[3]["rss"])),
              verdict(strap[3]["cpu"] <= 1 and strap[3]["rss"] <= 300 * 1024)))
    if k32:
        T.append(("K = 32 seed copies <= 2 s", "%s CPU" % ms(k32[0][3]["cpu"]), verdict(k32[0][3]["cpu"] <= 2)))
    T.append(("1000 parameters (K = 100): whole `analyze` <= 10 s, every check agreeing",
              "%s CPU, exit %d, %d failed" % (ms(big["cpu"]), big["status"], len(big["failed"])),
              verdict(big["cpu"] <= 10 and big["status"] == 0 and not big["failed"])))
    T.append(("18-position design on a 1 deg grid <= 0.5 s", "3 x 6 grid D %s, free D %s CPU" % (
        ms(grid18[1]["cpu"]), ms(free18[1]["cpu"])), verdict(max(grid18[1]["cpu"], free18[1]["cpu"]) <= 0.5)))
    if free18[2] is not None:
        T.append(("free design: certified bound >= 0.99", "%.4f" % free18[2], verdict(free18[2] >= 0.99)))
    L.insert(L.index("## Whole process on the seed\n"), "\n".join(
        ["## Targets (CPU time, so that other jobs on the machine do not count)\n",
         "| target | measured | |", "|---|---|---|"] + ["| %s | %s | %s |" % t for t in T]) + "\n")
    # Text written by hand, kept with the figures: figures of whole commands taken by hand
    # (bench/by-hand.md) and the profile of where the time goes (bench/profile.md).
    for name in ("by-hand.md", "profile.md"):
        path = os.path.join(HERE, name)
        if os.path.exists(path):
            with open(path) as f:
                L.append(f.read())
    with open(a.readme, "w") as f:
        f.write("\n".join(L))
    log("wrote", a.readme)


if __name__ == "__main__":
    main()
