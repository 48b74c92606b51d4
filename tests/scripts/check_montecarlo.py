#!/usr/bin/python3
"""A small Monte Carlo study gives byte-identical runs.csv and summary.json however its runs are
split (CTest: tests/scripts/montecarlo.cmake):

  check_montecarlo.py FDYN STUDY WORK_DIR                  -j 1 against -j 3 (and the index page,
                                                           a bad path, a foreign output folder)
  check_montecarlo.py FDYN STUDY WORK_DIR --mpirun MPIRUN  -j 1 against `mpirun -n 2`

With --mpirun naming no program (CMake's MPIRUN-NOTFOUND), the test reports itself skipped
(exit 77) and says what to install.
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
    if a.mpirun is not None and not (os.path.isfile(a.mpirun) and os.access(a.mpirun, os.X_OK)):
        print("SKIPPED: mpirun not found (%s); install openmpi-bin and libopenmpi-dev (scripts/deps.sh) "
              "and reconfigure to compare the MPI split" % a.mpirun)
        sys.exit(77)
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    base = [a.fdyn, "montecarlo", a.study, "--no-figures"]
    outs = {"j1": os.path.join(a.work, "j1")}
    run(base + ["-j", "1", "--out", outs["j1"]])
    if a.mpirun is None:
        outs["j3"] = os.path.join(a.work, "j3")
        run(base + ["-j", "3", "--out", outs["j3"]])
        # a dispersion path naming no field: exit 2, the message names the study file and line,
        # the vehicle file and the path; nothing written
        bad = os.path.join(os.path.dirname(a.study), "bad_path.yaml")
        bad_out = os.path.join(a.work, "bad")
        r = subprocess.run([a.fdyn, "montecarlo", bad, "--out", bad_out], capture_output=True, text=True, timeout=60)
        if r.returncode != 2:
            fail("bad path: exit %d, expected 2: %s" % (r.returncode, r.stderr))
        for word in ("bad_path.yaml:10", "body.yaml", "mass_properties.mas"):
            if word not in r.stderr:
                fail("bad path: the message does not name %s: %s" % (word, r.stderr))
        if os.path.exists(bad_out):
            fail("bad path: %s was created" % bad_out)
        # `fdyn index` over the study folders links each study's report and runs.csv and shows its
        # pass rates
        r = subprocess.run([a.fdyn, "index", a.work], capture_output=True, text=True, timeout=60)
        if r.returncode != 0:
            fail("fdyn index exited %d: %s" % (r.returncode, r.stderr))
        html = open(os.path.join(a.work, "index.html"), encoding="utf-8").read()
        for needle in ('href="j1/report.html"', 'href="j1/runs.csv"', 'href="j3/summary.json"', "% of runs"):
            if needle not in html:
                fail("index.html lacks %r" % needle)
        # a foreign, non-empty output folder: refused (exit 2) before the runs, and left as it was
        foreign = os.path.join(a.work, "foreign")
        os.makedirs(foreign)
        with open(os.path.join(foreign, "notes.txt"), "w") as f:
            f.write("not fdyn's\n")
        r = subprocess.run(base + ["--runs", "1000000", "--out", foreign], capture_output=True, text=True, timeout=60)
        if r.returncode != 2 or "not an fdyn output folder" not in r.stderr:
            fail("foreign folder: exit %d, expected 2 naming the folder: %s" % (r.returncode, r.stderr))
        if sorted(os.listdir(foreign)) != ["notes.txt"]:
            fail("foreign folder: its contents changed: %s" % os.listdir(foreign))
    else:
        outs["mpi2"] = os.path.join(a.work, "mpi2")
        r = run([a.mpirun, "--allow-run-as-root", "--oversubscribe", "-n", "2"] + base + ["--out", outs["mpi2"]])
        if "2 MPI ranks" not in r.stderr:
            fail("mpirun -n 2 did not run on 2 ranks (fdyn built without MPI? CMake needs libopenmpi-dev): %s" % r.stderr)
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
