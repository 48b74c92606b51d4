#!/usr/bin/python3
"""A small Monte Carlo study gives byte-identical runs.csv and summary.json however its runs are
split: -j 1, -j 3 and, when given, `mpirun -n 2` (CTest: tests/scripts/montecarlo.cmake).

  check_montecarlo.py FDYN STUDY WORK_DIR [--mpirun MPIRUN]
"""
import argparse
import filecmp
import os
import shutil
import subprocess
import sys


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        fail("%s exited %d:\n%s%s" % (" ".join(cmd), r.returncode, r.stdout, r.stderr))
    return r


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("fdyn")
    ap.add_argument("study")
    ap.add_argument("work")
    ap.add_argument("--mpirun")
    a = ap.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    base = [a.fdyn, "montecarlo", a.study, "--no-figures"]
    outs = {"j1": os.path.join(a.work, "j1"), "j3": os.path.join(a.work, "j3")}
    run(base + ["-j", "1", "--out", outs["j1"]])
    run(base + ["-j", "3", "--out", outs["j3"]])
    if a.mpirun:
        outs["mpi2"] = os.path.join(a.work, "mpi2")
        r = run([a.mpirun, "--allow-run-as-root", "--oversubscribe", "-n", "2"] + base + ["--out", outs["mpi2"]])
        if "2 MPI ranks" not in r.stderr:
            fail("mpirun -n 2 did not run on 2 ranks (MPI not built in?): %s" % r.stderr)
    for name in ("runs.csv", "summary.json"):
        ref = os.path.join(outs["j1"], name)
        for k, d in outs.items():
            if not filecmp.cmp(ref, os.path.join(d, name), shallow=False):
                fail("%s of %s differs from -j 1" % (name, k))
    rows = open(os.path.join(outs["j1"], "runs.csv")).read().splitlines()
    if len(rows) < 3:
        fail("runs.csv has %d lines" % len(rows))
    print("OK: %s identical for %s (%d runs)" % ("runs.csv, summary.json", ", ".join(outs), len(rows) - 1))


if __name__ == "__main__":
    main()
