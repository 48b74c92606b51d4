#!/usr/bin/python3
"""Runs per second of a Monte Carlo study vs threads (-j 1, 2) and vs MPI ranks (mpirun -n 1, 2).

    bench/montecarlo_scaling.py [--fdyn build/fdyn] [--study data/studies/montecarlo_case5_hover_climb.yaml]
                                [--runs 40] [--update-docs]

Each configuration runs the same study (no figures) and reads the runs/s that fdyn montecarlo
prints; the speed-up is against -j 1. Prints a Markdown table; with --update-docs it replaces the
block between <!-- montecarlo-bench:begin --> and <!-- montecarlo-bench:end --> in docs/montecarlo.md.
"""
import argparse
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from docblock import replace_block  # noqa: E402
BEGIN, END = "<!-- montecarlo-bench:begin -->", "<!-- montecarlo-bench:end -->"


def measure(cmd):
    """(wall s, runs/s as fdyn reports them, CPU s of the processes)."""
    c0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    r = subprocess.run(cmd, capture_output=True, text=True)
    c1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (c1.ru_utime - c0.ru_utime) + (c1.ru_stime - c0.ru_stime)
    if r.returncode != 0:
        sys.exit("bench: %s failed:\n%s" % (" ".join(cmd), r.stderr))
    m = re.search(r"in ([0-9.e+-]+) s = ([0-9.e+-]+) runs/s", r.stderr)
    if not m:
        sys.exit("bench: no runs/s in the output of %s:\n%s" % (" ".join(cmd), r.stderr))
    return float(m.group(1)), float(m.group(2)), cpu


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--fdyn", default=os.path.join(ROOT, "build", "fdyn"))
    ap.add_argument("--study", default=os.path.join(ROOT, "data", "studies", "montecarlo_case5_hover_climb.yaml"))
    ap.add_argument("--runs", type=int, default=40)
    ap.add_argument("--update-docs", action="store_true")
    a = ap.parse_args()
    work = tempfile.mkdtemp(prefix="fdyn-mc-bench-")
    base = [a.fdyn, "montecarlo", a.study, "--runs", str(a.runs), "--no-figures"]
    configs = [("threads", "-j 1", base + ["-j", "1"]), ("threads", "-j 2", base + ["-j", "2"])]
    mpirun = shutil.which("mpirun")
    if mpirun:
        for n in (1, 2):
            configs.append(("MPI ranks", "mpirun -n %d" % n,
                            [mpirun, "--allow-run-as-root", "--oversubscribe", "-n", str(n)] + base))
    rows = []
    ref = None
    load0 = os.getloadavg()[0]
    try:
        for kind, label, cmd in configs:
            l0 = os.getloadavg()[0]
            wall, rps, cpu = measure(cmd + ["--out", os.path.join(work, re.sub(r"\W+", "_", label))])
            ref = ref or rps
            rows.append("| %s | `%s` | %d | %.2f | %.3f | %.2f× | %.1f | %.1f → %.1f |" %
                        (kind, label, a.runs, wall, rps, rps / ref, cpu, l0, os.getloadavg()[0]))
            print(rows[-1], flush=True)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    cpu = os.cpu_count()
    load = os.getloadavg()[0]
    t = ("Study `%s`, %d runs, %d cores shared with other work: 1-minute load average %.1f before, %.1f after "
         "(a load above the core count means the speed-ups understate what an idle machine gives).\n\n"
         "| split | command | runs | wall [s] | runs/s | speed-up vs -j 1 | CPU [s] | load average (start → end) |\n"
         "|---|---|---|---|---|---|---|---|\n" %
         (os.path.relpath(a.study, ROOT), a.runs, cpu, load0, load)) + "\n".join(rows)
    print(t)
    if a.update_docs:
        doc = os.path.join(ROOT, "docs", "montecarlo.md")
        replace_block(doc, BEGIN, END, t)
        print("updated " + doc)


if __name__ == "__main__":
    main()
